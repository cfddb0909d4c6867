#include "cli/antialiasing_options.hpp"

#include "cli/exit_status.hpp"

#include <iterator>
#include <sstream>

namespace hillray::cli {
namespace {

struct OptionFlag {
  AntialiasingOption option;
  std::string_view flag;
};

constexpr OptionFlag flags[] = {
    {AntialiasingOption::samples, "--samples"}, {AntialiasingOption::threshold, "--threshold"},
    {AntialiasingOption::depth, "--depth"},     {AntialiasingOption::seed, "--seed"},
    {AntialiasingOption::filter, "--filter"},
};

constexpr bool flagsInOptionOrder() {
  for (size_t i = 0; i < std::size(flags); ++i) {
    if (size_t(flags[i].option) != i || flags[i].flag.empty()) return false;
  }
  return true;
}
static_assert(std::size(flags) == size_t(AntialiasingOption::count), "every option needs its flag");
static_assert(flagsInOptionOrder(), "flags are in AntialiasingOption order");

// " box|tent|gaussian|mitchell[:RADIUS] (default radii 0.5, 1, 1.5, 2 pixels)"
std::string filtersHelp() {
  std::ostringstream names, radii;
  const char* separator = "";
  for (const FilterKindInfo& kind : filterKinds()) {
    names << (*separator ? "|" : "") << kind.name;
    radii << separator << kind.defaultRadius;
    separator = ", ";
  }
  return " " + names.str() + "[:RADIUS] (default radii " + radii.str() + " pixels)";
}

}  // namespace

std::string antialiasingFlag(AntialiasingOption option) {
  return std::string(flags[size_t(option)].flag);
}

std::vector<std::string> antialiasingMethodNames() {
  std::vector<std::string> names;
  for (const AntialiasingMethodInfo& method : antialiasingMethods()) names.emplace_back(method.name);
  return names;
}

std::string antialiasingMethodHelp() {
  std::string help = "antialiasing method: ";
  const char* separator = "";
  for (const AntialiasingMethodInfo& method : antialiasingMethods()) {
    help += separator + std::string(method.name) + " (" + std::string(method.summary) + ")";
    separator = ", ";
  }
  return help;
}

std::string antialiasingOptionHelp(AntialiasingOption option) {
  // Groups of methods the option means the same to (and, for the threshold, with one default).
  struct Group {
    std::string methods;
    std::string_view meaning;
    double defaultThreshold;
  };
  std::vector<Group> groups;
  for (const AntialiasingMethodInfo& method : antialiasingMethods()) {
    if (!method.uses(option)) continue;
    const double threshold = option == AntialiasingOption::threshold ? method.defaultThreshold : 0.0;
    bool joined = false;
    for (Group& group : groups) {
      if (group.meaning == method.options[option] && group.defaultThreshold == threshold) {
        group.methods += ", " + std::string(method.name);
        joined = true;
        break;
      }
    }
    if (!joined) groups.push_back({std::string(method.name), method.options[option], threshold});
  }
  std::ostringstream help;
  const char* separator = "";
  for (const Group& group : groups) {
    help << separator << group.methods << ": " << group.meaning;
    if (option == AntialiasingOption::threshold) help << " (default " << group.defaultThreshold << ")";
    separator = "; ";
  }
  if (option == AntialiasingOption::filter) help << filtersHelp();
  return help.str();
}

void checkAntialiasingOptionsApply(AntialiasingMethod method,
                                   const std::vector<AntialiasingOption>& given) {
  const AntialiasingMethodInfo& info = antialiasingMethod(method);
  for (const AntialiasingOption option : given) {
    if (info.uses(option)) continue;
    std::string methods;
    for (const AntialiasingMethodInfo& other : antialiasingMethods()) {
      if (!other.uses(option)) continue;
      methods += (methods.empty() ? "" : ", ") + std::string(other.name);
    }
    throw UsageError(antialiasingFlag(option) + " does not apply to --aa " + std::string(info.name) +
                     " (it applies to " + methods + ")");
  }
}

}  // namespace hillray::cli
