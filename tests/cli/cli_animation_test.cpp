// Variables and animation from the command line: -D NAME=VALUE, --frames A:B with `clock`,
// options files (@FILE).
#include "tests/cli/cli_test_support.hpp"
#include "tests/support/png_header.hpp"

#include <gtest/gtest.h>

#include <string>

namespace hillray::cli_test {
namespace {

using testing_support::pngWidth;

class CliAnimation : public CliTest {};

// The x translation of the first object, from `check --json`.
double firstObjectX(const std::string& json) {
  const std::string key = "\"worldFromObject\": [[1, 0, 0, ";
  const std::size_t at = json.find(key);
  if (at == std::string::npos) return -1e300;
  return std::stod(json.substr(at + key.size()));
}

TEST_F(CliAnimation, DefineBindsANameBeforeTheScene) {
  write("scene.sdl", "light 1 2 3 1 1 1\nlet r = 1\ntranslate r 0 0 sphere\n");
  EXPECT_EQ(firstObjectX(hillray("check scene.sdl --json").out), 1.0);
  EXPECT_EQ(firstObjectX(hillray("check scene.sdl --json -D r=2.5").out), 2.5);
  // VALUE is an expression; each -D may use those before it; the last of a name counts.
  EXPECT_EQ(firstObjectX(hillray("check scene.sdl --json -D 'a=sqrt(9)' -D 'r=a*2 + 1'").out), 7.0);
  EXPECT_EQ(firstObjectX(hillray("check scene.sdl --json -D r=1 -D r=4").out), 4.0);
  write("uses.sdl", "light 1 2 3 1 1 1\ntranslate width 0 0 sphere\n");
  EXPECT_EQ(firstObjectX(hillray("check uses.sdl --json --define width=3").out), 3.0);
  const CommandResult unbound = hillray("check uses.sdl");
  EXPECT_EQ(unbound.status, 1);
  EXPECT_NE(unbound.err.find("`width` is not defined"), std::string::npos) << unbound.err;
  // A name that is not one, a keyword, no `=`, a bad value: usage errors.
  for (const char* bad : {"-D 2r=1", "-D cube=1", "-D r", "-D 'r=1 +'", "-D 'r=q'", "-D 'r=1/0'"}) {
    const CommandResult run = hillray(std::string("check scene.sdl ") + bad);
    EXPECT_EQ(run.status, 2) << bad << "\n" << run.err;
    EXPECT_NE(run.err.find("hillray: error: -D "), std::string::npos) << bad << "\n" << run.err;
  }
  EXPECT_NE(hillray("check scene.sdl -D 'r=q'").err.find("`q` is not defined"), std::string::npos);
}

TEST_F(CliAnimation, FramesRenderWithTheClockFromZeroToOne) {
  write("moving.sdl",
        "camera { eye 0 0 8 look 0 0 0 }\nlight 4 5 6 1 1 1\n"
        "translate (-2 + 4 * clock) 0 0 sphere\n");
  const std::string size = " --width 24 --height 16";
  const CommandResult run = hillray("render moving.sdl --frames 0:2 -o 'f%03d.png'" + size);
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string f0 = readFile(directory_ / "f000.png");
  const std::string f1 = readFile(directory_ / "f001.png");
  const std::string f2 = readFile(directory_ / "f002.png");
  ASSERT_EQ(pngWidth(f0), 24);
  EXPECT_NE(f0, f1);
  EXPECT_NE(f1, f2);
  EXPECT_NE(f0, f2);
  // The middle frame is clock 0.5; the first clock 0 (the scene without the command line's).
  ASSERT_EQ(hillray("render moving.sdl -D clock=0.5 -o half.png" + size).status, 0);
  EXPECT_EQ(readFile(directory_ / "half.png"), f1);
  ASSERT_EQ(hillray("render moving.sdl -o still.png" + size).status, 0);
  EXPECT_EQ(readFile(directory_ / "still.png"), f0);
  // Without a %d, the number goes before the extension, padded to the last frame's digits.
  ASSERT_EQ(hillray("render moving.sdl --frames 9:10 -o anim.png" + size).status, 0);
  EXPECT_EQ(readFile(directory_ / "anim09.png"), f0);
  EXPECT_EQ(readFile(directory_ / "anim10.png"), f2);
  // One frame has clock 0; the default output name is the scene's.
  ASSERT_EQ(hillray("render moving.sdl --frames 7:7" + size).status, 0);
  EXPECT_EQ(readFile(directory_ / "moving7.png"), f0);
}

TEST_F(CliAnimation, FrameOptionsThatCannotWorkAreUsageErrors) {
  write("moving.sdl", "light 4 5 6 1 1 1\ntranslate clock 0 0 sphere\n");
  for (const char* bad : {"--frames 3:1", "--frames 3", "--frames a:b", "-o 'x%d.png'",
                          "--frames 0:1 -o 'x%s.png'", "--frames 0:1 -o 'x%d%d.png'",
                          "--frames 0:2 -D clock=0.3"}) {
    const CommandResult run = hillray(std::string("render moving.sdl --width 8 --height 6 ") + bad);
    EXPECT_EQ(run.status, 2) << bad << "\n" << run.err;
  }
  EXPECT_EQ(hillray("render moving.sdl --width 8 --height 6 -o '100%%.png'").status, 0);
  EXPECT_TRUE(fs::exists(directory_ / "100%.png"));
}

// An animation stopped by Ctrl-C: the interrupted frame keeps its tiles, the later frames are
// not started; --continue skips the frames written whole, finishes the interrupted one and
// renders the rest, each as an uninterrupted run writes it.
TEST_F(CliAnimation, AnInterruptedAnimationContinuesWhereItStopped) {
  write("moving.sdl",
        "camera { eye 0 0 8 look 0 0 0 }\nlight 4 5 6 1 1 1\n"
        "translate (-2 + 4 * clock) 0 0 sphere\n");
  // 48 tiles, enough that the render is still under way when the interrupt is seen.
  const std::string options = " --frames 0:2 --width 256 --height 192 --aa grid --samples 2 --threads 1";
  ASSERT_EQ(hillray("render moving.sdl -o whole.png" + options).status, 0);
  const CommandResult stopped =
      hillray("render moving.sdl -o part.png" + options, "HILLRAY_TEST_INTERRUPT_AFTER_TILES=2 ");
  ASSERT_EQ(stopped.status, 130) << stopped.err;
  EXPECT_TRUE(fs::exists(directory_ / "part0.png.hillray-state"));
  EXPECT_FALSE(fs::exists(directory_ / "part1.png"));
  const CommandResult continued = hillray("render moving.sdl -o part.png --continue" + options);
  ASSERT_EQ(continued.status, 0) << continued.err;
  EXPECT_NE(continued.err.find("continuing part0.png"), std::string::npos) << continued.err;
  for (const char* frame : {"0", "1", "2"}) {
    EXPECT_EQ(readFile(directory_ / (std::string("part") + frame + ".png")),
              readFile(directory_ / (std::string("whole") + frame + ".png")))
        << frame;
  }
  EXPECT_FALSE(fs::exists(directory_ / "part0.png.hillray-state"));
  // A frame lost after the fact is rendered again; the frames written whole are left alone.
  ASSERT_TRUE(fs::remove(directory_ / "part2.png"));
  const CommandResult again = hillray("render moving.sdl -o part.png --continue" + options);
  ASSERT_EQ(again.status, 0) << again.err;
  // One line for all the frames skipped, not one per frame.
  EXPECT_NE(again.err.find("hillray: part.png: frames 0-1 already finished, skipped\n"), std::string::npos)
      << again.err;
  EXPECT_EQ(again.err.find("frame 0 "), std::string::npos) << again.err;
  EXPECT_EQ(readFile(directory_ / "part2.png"), readFile(directory_ / "whole2.png"));
  // Frames skipped on both sides of one rendered again; quiet with -q.
  ASSERT_TRUE(fs::remove(directory_ / "part1.png"));
  const CommandResult middle = hillray("render moving.sdl -o part.png --continue" + options);
  ASSERT_EQ(middle.status, 0) << middle.err;
  EXPECT_NE(middle.err.find("hillray: part.png: frames 0, 2 already finished, skipped\n"), std::string::npos)
      << middle.err;
  EXPECT_EQ(readFile(directory_ / "part1.png"), readFile(directory_ / "whole1.png"));
  const CommandResult quiet = hillray("render moving.sdl -o part.png --continue -q" + options);
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
}

// A render's -D values are part of what --continue checks: another value is another image.
TEST_F(CliAnimation, ContinueRefusesAnotherDefinedValue) {
  write("scene.sdl", "light 1 2 3 1 1 1\nlet r = 1\nscale r r r sphere\n");
  const std::string options = " --width 256 --height 192 --aa grid --samples 2 --threads 1 -o out.png";
  ASSERT_EQ(hillray("render scene.sdl -D r=0.5" + options, "HILLRAY_TEST_INTERRUPT_AFTER_TILES=1 ").status, 130);
  const CommandResult other = hillray("render scene.sdl -D r=0.75 --continue" + options);
  EXPECT_EQ(other.status, 1);
  EXPECT_NE(other.err.find("the render options differ (-Dr was 0.5, now 0.75)"), std::string::npos)
      << other.err;
  const CommandResult same = hillray("render scene.sdl -D r=0.5 --continue" + options);
  EXPECT_EQ(same.status, 0) << same.err;
  EXPECT_NE(same.err.find("continuing out.png"), std::string::npos) << same.err;
}

TEST_F(CliAnimation, OptionsFileHoldsOneOptionPerLine) {
  write("scene.sdl", "light 1 2 3 1 1 1\nlet r = 1\nscale r r r sphere\n");
  write("size.opts", "# the size\n--width 12\n\n   --height=10\n");
  write("preview.opts",
        "# a preview\n"
        "render\n"
        "scene.sdl\n"
        "@size.opts\n"
        "-o \"my frame.png\"\n"
        "-D r=0.5\n"
        "--aa grid\n"
        "-q\n");
  const CommandResult run = hillray("@preview.opts");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");  // -q came from the file
  EXPECT_EQ(pngWidth(readFile(directory_ / "my frame.png")), 12);
  // The same options on the command line give the same image; the command line may add more.
  ASSERT_EQ(hillray("render scene.sdl --width 12 --height 10 -D r=0.5 --aa grid -o direct.png").status, 0);
  EXPECT_EQ(readFile(directory_ / "direct.png"), readFile(directory_ / "my frame.png"));
  ASSERT_EQ(hillray("render @size.opts scene.sdl -o mixed.png --aa grid -D r=0.5").status, 0);
  EXPECT_EQ(readFile(directory_ / "mixed.png"), readFile(directory_ / "direct.png"));
  // A missing file and a file naming itself are usage errors.
  EXPECT_EQ(hillray("render @nowhere.opts").status, 2);
  write("loop.opts", "@loop.opts\n");
  const CommandResult loop = hillray("@loop.opts");
  EXPECT_EQ(loop.status, 2);
  EXPECT_NE(loop.err.find("nested more than 16 deep"), std::string::npos) << loop.err;
}

}  // namespace
}  // namespace hillray::cli_test
