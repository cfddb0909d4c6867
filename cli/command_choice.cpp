#include "cli/command_choice.hpp"

#include <algorithm>

namespace hillray::cli {

std::vector<std::string_view> commandsToBuild(const std::vector<std::string>& arguments) {
  if (!arguments.empty()) {
    const auto named = std::find(commandNames.begin(), commandNames.end(), arguments.front());
    if (named != commandNames.end()) return {*named};
  }
  return {commandNames.begin(), commandNames.end()};
}

}  // namespace hillray::cli
