// The antialiasing options' flags and help text (cli/antialiasing_options.hpp), built from the
// method table: each option's help names exactly the methods it applies to.
#include "cli/antialiasing_options.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

namespace hillray::cli {
namespace {

// The method names of an option's help: the part before ": " of each "; "-separated group,
// split at ", ".
std::set<std::string> methodsNamedIn(const std::string& help) {
  std::set<std::string> names;
  size_t group = 0;
  while (group < help.size()) {
    const size_t end = std::min(help.find("; ", group), help.size());
    const std::string methods = help.substr(group, help.find(": ", group) - group);
    for (size_t at = 0; at <= methods.size();) {
      const size_t comma = std::min(methods.find(", ", at), methods.size());
      names.insert(methods.substr(at, comma - at));
      at = comma + 2;
    }
    group = end + 2;
  }
  return names;
}

TEST(AntialiasingOptionsTest, EachOptionsHelpNamesExactlyTheMethodsItAppliesTo) {
  for (size_t o = 0; o < size_t(AntialiasingOption::count); ++o) {
    const auto option = static_cast<AntialiasingOption>(o);
    const std::string help = antialiasingOptionHelp(option);
    std::set<std::string> users;
    for (const AntialiasingMethodInfo& method : antialiasingMethods()) {
      if (method.uses(option)) users.emplace(method.name);
    }
    EXPECT_FALSE(users.empty()) << antialiasingFlag(option) << " applies to no method";
    EXPECT_EQ(methodsNamedIn(help), users) << antialiasingFlag(option) << ": " << help;
  }
}

TEST(AntialiasingOptionsTest, HelpTextGroupsMethodsByMeaning) {
  EXPECT_EQ(antialiasingOptionHelp(AntialiasingOption::samples),
            "grid, jitter: samples per axis (n x n per pixel); random: samples per pixel");
  EXPECT_EQ(antialiasingOptionHelp(AntialiasingOption::seed),
            "jitter, random: seed of the sample positions");
  const std::string threshold = antialiasingOptionHelp(AntialiasingOption::threshold);
  EXPECT_EQ(threshold.find("pov1, pov2: "), 0u) << threshold;
  EXPECT_NE(threshold.find("+A (default 0.3); adaptive: "), std::string::npos) << threshold;
  EXPECT_NE(threshold.find("(default 0.05)"), std::string::npos) << threshold;
  EXPECT_EQ(antialiasingOptionHelp(AntialiasingOption::filter),
            "grid, jitter, random: reconstruction filter box|tent|gaussian|mitchell[:RADIUS] "
            "(default radii 0.5, 1, 1.5, 2 pixels)");
}

TEST(AntialiasingOptionsTest, MethodHelpAndNamesFollowTheTable) {
  const std::string help = antialiasingMethodHelp();
  const std::vector<std::string> names = antialiasingMethodNames();
  ASSERT_EQ(names.size(), antialiasingMethods().size());
  for (size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(names[i], antialiasingMethods()[i].name);
    EXPECT_NE(help.find(names[i] + " (" + std::string(antialiasingMethods()[i].summary) + ")"),
              std::string::npos)
        << names[i];
  }
  EXPECT_EQ(antialiasingFlag(AntialiasingOption::samples), "--samples");
  EXPECT_EQ(antialiasingFlag(AntialiasingOption::filter), "--filter");
}

}  // namespace
}  // namespace hillray::cli
