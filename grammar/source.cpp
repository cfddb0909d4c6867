#include "grammar/source.hpp"

namespace hillray {

std::string_view SourceFile::lineText(std::uint32_t line) const {
  if (line == 0) return {};
  std::string_view rest = text;
  for (std::uint32_t current = 1; current < line; ++current) {
    const auto newline = rest.find('\n');
    if (newline == std::string_view::npos) return {};
    rest.remove_prefix(newline + 1);
  }
  rest = rest.substr(0, rest.find('\n'));
  if (!rest.empty() && rest.back() == '\r') rest.remove_suffix(1);
  return rest;
}

}  // namespace hillray
