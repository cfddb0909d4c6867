// `hillray render --target-rmse E --verify`: the pilot's choice reaches the target against the
// converged reference, on scenes that need each dial; --time-budget chooses too. Tiny images.
#include "tests/support/command_runner.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

namespace hillray {
namespace {

namespace fs = std::filesystem;

using testing_support::CommandResult;

// Runs `hillray render` on `scene` with `arguments` in a fresh directory, removed at the end;
// its status, stdout and stderr are the run's.
struct GoalRun : CommandResult {
  GoalRun(const std::string& name, const std::string& scene, const std::string& arguments)
      : scratch("hillray-goal-" + name) {
    testing_support::writeFile(directory / "scene.sdl", scene);
    CommandResult::operator=(testing_support::runHillray(
        "render scene.sdl -o out.png --width 32 --height 24 " + arguments, testing_support::CommandOptions(directory)));
  }
  bool succeeded() const { return status == 0; }
  // The number after `label` in stdout; -1 when absent.
  double number(const std::string& label) const {
    std::smatch match;
    if (!std::regex_search(out, match, std::regex(label + " ([0-9.]+)"))) return -1;
    return std::stod(match[1]);
  }

  testing_support::ScratchDirectory scratch;
  const fs::path directory = scratch.path();
};

// The camera between facing mirrors (.9): depth matters as much as antialiasing.
constexpr const char* kMirrors =
    "camera { eye 2 1.5 .6  look -3 1 0  up 0 1 0  viewAngle 50 }\n"
    "background .3 .3 .35\nlight 0 6 2  .8 .8 .8\n"
    "ambient .2 .2 .2 diffuse .4 .45 .4\npush translate 0 -.5 0 scale 6 .5 6 cube pop\n"
    "defaultMaterials ambient .02 .02 .02 diffuse .05 .05 .08 reflectivity .9\n"
    "push translate -3 2 0 scale .1 3 4 cube pop\npush translate 3 2 0 scale .1 3 4 cube pop\n"
    "defaultMaterials ambient .2 .1 .02 diffuse .8 .4 .1\n"
    "push translate -.5 .8 0 scale .5 .5 .5 sphere pop\n";

constexpr const char* kTeapot =
    "camera { eye 0 1.2 3.2 look 0 .1 0 up 0 1 0 viewAngle 40 }\nbackground .1 .1 .2\n"
    "light 5 8 4 1 1 1\n"
    "ambient .3 .1 .1 diffuse .8 .2 .2 specular .6 .6 .6 specularExponent 40\n"
    "push rotate 20 0 1 0 teapot pop\n";

void expectReached(const GoalRun& run, double target) {
  ASSERT_TRUE(run.succeeded()) << run.err;
  EXPECT_TRUE(fs::exists(run.directory / "out.png"));
  EXPECT_NE(run.out.find("predicted to be met"), std::string::npos) << run.out;
  const double predicted = run.number("predicted: RMSE");
  const double achieved = run.number("verify: achieved RMSE");
  EXPECT_GE(predicted, 0) << run.out;
  EXPECT_LE(predicted, target) << run.out;
  EXPECT_GE(achieved, 0) << run.out;
  EXPECT_LE(achieved, target) << run.out;
  EXPECT_NE(run.out.find(": target reached"), std::string::npos) << run.out;
}

TEST(TargetRender, ReachesTheTargetBetweenFacingMirrors) {
  const GoalRun run("mirrors", kMirrors, "--target-rmse 1.5 --verify");
  expectReached(run, 1.5);
  // Hill's depth 3 leaves an error far above 1.5 here: the pilot must raise it.
  EXPECT_NE(run.out.find("chosen depth: depth "), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("chosen depth: depth 3 "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("chosen aa: "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("left as it is: tessellation: the scene has no teapot"), std::string::npos)
      << run.out;
}

TEST(TargetRender, ReachesTheTargetOnTheTeapot) {
  const GoalRun run("teapot", kTeapot, "--target-rmse 2 --verify");
  expectReached(run, 2.0);
  EXPECT_NE(run.out.find("chosen tessellation: tessellation "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("left as it is: depth: "), std::string::npos) << run.out;
}

TEST(TargetRender, ATimeBudgetChoosesTooAndExcludesATarget) {
  const GoalRun run("budget", kTeapot, "--time-budget 0.05");
  ASSERT_TRUE(run.succeeded()) << run.err;
  EXPECT_GE(run.number("predicted: RMSE"), 0) << run.out;
  EXPECT_NE(run.out.find("time budget 0.050 CPU s"), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(run.directory / "out.png"));
  const GoalRun both("both", kTeapot, "--time-budget 1 --target-rmse 1");
  EXPECT_FALSE(both.succeeded());
  EXPECT_NE(both.err.find("excludes"), std::string::npos) << both.err;
}

}  // namespace
}  // namespace hillray
