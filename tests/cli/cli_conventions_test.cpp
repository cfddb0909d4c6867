// The command line's conventions: exit status for each kind of failure, -o's default, options
// that do not apply refused, warnings about the scene as a whole, colour, every error of a
// file, --warnings-as-errors, -q.
#include "tests/cli/cli_test_support.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace hillray::cli_test {
namespace {

class CliConventions : public CliTest {};

TEST_F(CliConventions, ExitStatusForEachKindOfFailure) {
  write("scene.sdl", tinyScene);
  write("bad.sdl", "teapot2\n");
  EXPECT_EQ(hillray("render scene.sdl --width 8 --height 6 -o ok.png").status, 0);
  EXPECT_EQ(hillray("check bad.sdl").status, 1);                   // a scene error
  // An output it cannot write (out.xyz) is 2 too: CliTest.UnknownImageFormatFailsBeforeRendering.
  // CLI11's own errors, 105 (a file that does not exist), 106 (a required option), 109 (an
  // unknown option) and a missing command, are usage errors.
  const CommandResult missingScene = hillray("render nowhere.sdl");
  EXPECT_EQ(missingScene.status, 2);
  EXPECT_NE(missingScene.err.find("nowhere.sdl"), std::string::npos) << missingScene.err;
  EXPECT_EQ(hillray("export-pov scene.sdl").status, 2);            // -o is required there
  const CommandResult unknown = hillray("render scene.sdl --bogus");
  EXPECT_EQ(unknown.status, 2);
  // Printed as hillray's own usage errors are (--aa none --samples 4 below).
  EXPECT_EQ(missingScene.err.rfind("hillray: error: ", 0), 0u) << missingScene.err;
  EXPECT_EQ(unknown.err.rfind("hillray: error: ", 0), 0u) << unknown.err;
  EXPECT_NE(unknown.err.find("--bogus"), std::string::npos) << unknown.err;
  EXPECT_EQ(hillray("render scene.sdl --aa none --samples 4").err.rfind("hillray: error: ", 0), 0u);
  EXPECT_EQ(hillray("").status, 2);
  EXPECT_EQ(hillray("render scene.sdl --width 0").status, 2);
  EXPECT_EQ(hillray("--help").status, 0);
  EXPECT_EQ(hillray("render --help").status, 0);
}

TEST_F(CliConventions, OutputDefaultsToTheScenesNameInTheCurrentDirectory) {
  write("scenes/room.sdl", tinyScene);
  const CommandResult run = hillray("render scenes/room.sdl --width 8 --height 6");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(fs::exists(directory_ / "room.png"));
  EXPECT_FALSE(fs::exists(directory_ / "scenes" / "room.png"));
  EXPECT_NE(run.err.find("hillray: wrote room.png"), std::string::npos) << run.err;
}

// watch too (it renders until Ctrl-C: `timeout` sends one after a few seconds).
TEST_F(CliConventions, WatchOutputDefaultsToTheScenesName) {
  write("scenes/room.sdl", tinyScene);
  const CommandResult run =
      hillray("watch scenes/room.sdl --width 8 --height 6", "timeout -s INT --preserve-status 8 ");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(fs::exists(directory_ / "room.png"));
  EXPECT_NE(run.err.find("hillray: wrote room.png"), std::string::npos) << run.err;
}

TEST_F(CliConventions, OptionsThatDoNotApplyAreRefused) {
  write("scene.sdl", tinyScene);
  const struct {
    const char* options;
    const char* message;
  } cases[] = {
      {"--aa none --samples 4", "--samples does not apply to --aa none (it applies to grid, jitter, random)"},
      {"--aa adaptive --depth 5", "--depth does not apply to --aa adaptive (it applies to pov1, pov2)"},
      {"--aa grid --threshold 0.1", "--threshold does not apply to --aa grid (it applies to pov1, pov2, adaptive)"},
      {"--aa pov2 --seed 3", "--seed does not apply to --aa pov2 (it applies to jitter, random)"},
      {"--bit-depth 16 -o x.jpg", "the '.jpg' format cannot hold 16 bits per channel"},
      {"--bit-depth 16 -o x.exr", "--bit-depth applies to formats of integer samples"},
      {"--bit-depth 8 -o x.exr", "--bit-depth applies to formats of integer samples"},
      {"--alpha -o x.ppm", "cannot hold an alpha channel"},
  };
  for (const auto& test : cases) {
    const CommandResult run = hillray(std::string("render scene.sdl --width 8 --height 6 ") + test.options);
    EXPECT_EQ(run.status, 2) << test.options;
    EXPECT_NE(run.err.find(test.message), std::string::npos) << test.options << "\n" << run.err;
    // watch refuses them before it starts watching (`timeout`: were it to start, it would not end).
    const CommandResult watch =
        hillray(std::string("watch scene.sdl --width 8 --height 6 ") + test.options, "timeout 20 ");
    EXPECT_EQ(watch.status, 2) << test.options << "\n" << watch.err;
    EXPECT_NE(watch.err.find(test.message), std::string::npos) << test.options << "\n" << watch.err;
  }
  // Those that do apply are taken; the method's default options need not be given.
  EXPECT_EQ(hillray("render scene.sdl --width 8 --height 6 --aa jitter --samples 2 --seed 4 -o j.png").status, 0);
  EXPECT_EQ(hillray("render scene.sdl --width 8 --height 6 --aa pov1 --threshold 0.2 --depth 2 -o p.png").status, 0);
  EXPECT_EQ(hillray("render scene.sdl --width 8 --height 6 --bit-depth 16 -o x.png").status, 0);
  EXPECT_FALSE(fs::exists(directory_ / "x.jpg"));
}

TEST_F(CliConventions, ASceneWithoutLightOrObjectIsWarnedAbout) {
  write("dark.sdl", "sphere\n");
  const CommandResult dark = hillray("check dark.sdl");
  EXPECT_EQ(dark.status, 0);
  EXPECT_NE(dark.err.find("dark.sdl: warning: the scene has no light"), std::string::npos) << dark.err;
  write("empty.sdl", "light 1 2 3 1 1 1\n");
  const CommandResult empty = hillray("check empty.sdl");
  EXPECT_NE(empty.err.find("empty.sdl: warning: the scene makes no object"), std::string::npos)
      << empty.err;
  EXPECT_EQ(empty.err.find("no light"), std::string::npos) << empty.err;
}

TEST_F(CliConventions, WarningsAsErrorsFailsAndWritesNothing) {
  write("scene.sdl", "light 1 2 3 1 1 1\nexponent 5\nsphere\n");
  const CommandResult lenient = hillray("render scene.sdl --width 8 --height 6 -o out.png");
  EXPECT_EQ(lenient.status, 0);
  EXPECT_NE(lenient.err.find("scene.sdl:2:1: warning:"), std::string::npos) << lenient.err;
  ASSERT_TRUE(fs::remove(directory_ / "out.png"));
  const CommandResult strict = hillray("render scene.sdl --width 8 --height 6 -o out.png --warnings-as-errors");
  EXPECT_EQ(strict.status, 1);
  EXPECT_NE(strict.err.find("scene.sdl:2:1: error: `exponent`"), std::string::npos) << strict.err;
  EXPECT_NE(strict.err.find("note: an error because of --warnings-as-errors"), std::string::npos);
  EXPECT_FALSE(fs::exists(directory_ / "out.png"));
}

TEST_F(CliConventions, QuietPrintsNothingButProblems) {
  write("scene.sdl", tinyScene);
  const CommandResult quiet = hillray("render scene.sdl --width 8 --height 6 -o out.png -q");
  EXPECT_EQ(quiet.status, 0);
  EXPECT_EQ(quiet.err, "");
  EXPECT_TRUE(fs::exists(directory_ / "out.png"));
  write("warned.sdl", "light 1 2 3 1 1 1\nexponent 5\nsphere\n");
  EXPECT_NE(hillray("render warned.sdl --width 8 --height 6 -o w.png --quiet").err.find("warning:"),
            std::string::npos);
}

TEST_F(CliConventions, ColourOnlyWhenAskedOrOnATerminal) {
  write("bad.sdl", "teapot2\n");
  const CommandResult plain = hillray("check bad.sdl");  // stderr is a file: no colour
  EXPECT_EQ(plain.err.find("\x1b["), std::string::npos) << plain.err;
  const CommandResult always = hillray("check bad.sdl --color always");
  EXPECT_NE(always.err.find("\x1b[1;31merror:\x1b[0m"), std::string::npos) << always.err;
  EXPECT_EQ(hillray("check bad.sdl --color never").err, plain.err);
  // Under a pseudo-terminal (util-linux's `script`) `auto` colours, unless NO_COLOR is set.
  if (testing_support::programInstalled("script")) {
    const auto onTerminal = [&](const std::string& environment) {
      testing_support::CommandOptions options(directory_);
      options.prefix = environment;
      const CommandResult run =
          testing_support::runCommand("script -qec \"" + testing_support::hillrayCommand() + "check bad.sdl\" /dev/null", options);
      EXPECT_EQ(run.status, 1) << run.err;  // check's status: the error
      return run.out;
    };
    EXPECT_NE(onTerminal("").find("\x1b[1;31merror:"), std::string::npos);
    const std::string noColour = onTerminal("NO_COLOR=1 ");
    EXPECT_EQ(noColour.find("\x1b["), std::string::npos) << noColour;
    EXPECT_NE(noColour.find("error: unknown statement"), std::string::npos) << noColour;
  }
}

TEST_F(CliConventions, EveryErrorOfAFileIsReported) {
  write("three.sdl",
        "light 1 2 3 1 1 1\n"
        "translate 1 2\n"
        "cube\n"
        "cubes\n"
        "sphere 3\n");
  const CommandResult run = hillray("check three.sdl");
  EXPECT_EQ(run.status, 1);
  for (const char* error : {"three.sdl:3:1: error: `translate` expects 3 numbers, found `cube`",
                            "three.sdl:4:1: error: unknown statement `cubes`",
                            "three.sdl:5:8: error: unexpected number `3`, expected a statement"}) {
    EXPECT_NE(run.err.find(error), std::string::npos) << error << "\n" << run.err;
  }
}

TEST_F(CliConventions, UseAndIncludeNotesLeadToTheError) {
  write("parts/legs.sdl", "def leg {\n  scale 1 0 1\n}\n");
  write("scene.sdl", "light 1 2 3 1 1 1\ninclude \"parts/legs.sdl\"\ndef table {\n  use leg\n}\nuse table\n");
  const CommandResult run = hillray("check scene.sdl");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("parts/legs.sdl:2:11: error: scale factor 0 flattens everything after it\n"
                         "  scale 1 0 1\n          ^\n"
                         "note: in `use leg` at scene.sdl:4:3\n"
                         "note: in `use table` at scene.sdl:6:1\n"),
            std::string::npos)
      << run.err;
  write("broken.sdl", "sphere 1\n");
  write("main.sdl", "cube\ninclude \"broken.sdl\"\n");
  const CommandResult included = hillray("check main.sdl");
  EXPECT_NE(included.err.find("note: included from main.sdl:2:1\n"), std::string::npos) << included.err;
}

}  // namespace
}  // namespace hillray::cli_test
