// cli/command_choice.hpp: a command line that names a command builds that command alone; any
// other builds every command, so --help, --version and the refusals of a missing or unknown
// command are as before.
#include "cli/command_choice.hpp"

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

namespace hillray::cli {
namespace {

using Built = std::vector<std::string_view>;
const Built every(commandNames.begin(), commandNames.end());

TEST(CommandChoice, ACommandNamedFirstIsBuiltAlone) {
  for (const std::string_view name : commandNames) {
    EXPECT_EQ(commandsToBuild({std::string(name), "scene.sdl", "--width", "64"}), Built{name});
    EXPECT_EQ(commandsToBuild({std::string(name)}), Built{name});
    EXPECT_EQ(commandsToBuild({std::string(name), "--help"}), Built{name});
  }
  // A later argument that names another command is the first command's (a scene's name, say).
  EXPECT_EQ(commandsToBuild({"render", "check"}), Built{"render"});
}

TEST(CommandChoice, AnythingElseBuildsEveryCommand) {
  EXPECT_EQ(commandsToBuild({}), every);
  EXPECT_EQ(commandsToBuild({"--help"}), every);
  EXPECT_EQ(commandsToBuild({"--help-all"}), every);
  EXPECT_EQ(commandsToBuild({"--version", "render"}), every);
  EXPECT_EQ(commandsToBuild({"rende"}), every);
  EXPECT_EQ(commandsToBuild({"Render", "scene.sdl"}), every);
  EXPECT_EQ(commandsToBuild({"scene.sdl"}), every);
  EXPECT_EQ(every.size(), 7u);
}

}  // namespace
}  // namespace hillray::cli
