// The parts of the command line that need no process: frame ranges and their output names,
// options files, antialiasing options that do not apply.
#include "cli/antialiasing_options.hpp"
#include "cli/exit_status.hpp"
#include "cli/frames.hpp"
#include "cli/options_file.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

namespace hillray::cli {
namespace {

TEST(FrameRange, ParsesAndRefuses) {
  const FrameRange range = parseFrameRange("3:7");
  EXPECT_EQ(range.first, 3);
  EXPECT_EQ(range.last, 7);
  for (const char* bad : {"", "3", "7:3", "-1:2", "1:x", "1:2:3", "1.5:2", " 1:2"}) {
    EXPECT_THROW(parseFrameRange(bad), UsageError) << bad;
  }
}

TEST(FrameRange, ClockGoesFromZeroToOne) {
  const FrameRange range{10, 14};
  EXPECT_EQ(clockAt(range, 10), 0.0);
  EXPECT_EQ(clockAt(range, 11), 0.25);
  EXPECT_EQ(clockAt(range, 14), 1.0);
  EXPECT_EQ(clockAt(FrameRange{5, 5}, 5), 0.0);
}

TEST(FrameRange, OutputNames) {
  const FrameRange range{1, 120};
  EXPECT_EQ(frameOutputPath("out/anim.png", 7, range), "out/anim007.png");
  EXPECT_EQ(frameOutputPath("anim.png", 7, FrameRange{0, 9}), "anim7.png");
  EXPECT_EQ(frameOutputPath("f%04d.tif", 7, range), "f0007.tif");
  EXPECT_EQ(frameOutputPath("f%d-x.png", 17, range), "f17-x.png");
  EXPECT_EQ(frameOutputPath("100%%-%02d.png", 3, range), "100%-03.png");
  EXPECT_EQ(frameOutputPath("100%%.png", 3, range), "100%003.png");
  EXPECT_TRUE(hasFrameNumber("a%03d.png"));
  EXPECT_FALSE(hasFrameNumber("a%%d.png"));
  EXPECT_FALSE(hasFrameNumber("a.png"));
  for (const char* bad : {"a%s.png", "a%.png", "a%d%d.png", "a%10d.png", "a%"}) {
    EXPECT_THROW(hasFrameNumber(bad), UsageError) << bad;
  }
  EXPECT_EQ(withoutFramePattern("50%%.png"), "50%.png");
}

TEST(FrameRange, SkippedFramesAreNamedAsRanges) {
  EXPECT_EQ(frameRangesText({}), "");
  EXPECT_EQ(frameRangesText({4}), "4");
  EXPECT_EQ(frameRangesText({1, 2}), "1-2");
  EXPECT_EQ(frameRangesText({1, 2, 3, 7, 9, 10}), "1-3, 7, 9-10");
  EXPECT_EQ(frameRangesText({0, 2, 4}), "0, 2, 4");
  EXPECT_EQ(skippedFramesMessage({4}), "frame 4 already finished, skipped");
  EXPECT_EQ(skippedFramesMessage({1, 2, 3, 40}), "frames 1-3, 40 already finished, skipped");
}

TEST(OptionsFiles, OneOptionPerLine) {
  testing_support::ScratchDirectory directory("hillray-options-test");
  const std::string inner = (directory.path() / "inner.opts").string();
  const std::string outer = (directory.path() / "outer.opts").string();
  std::ofstream(inner) << "--height=10\n";
  std::ofstream(outer) << "# comment\n  render  \n\n--width   320  \n-o \"a b.png\"\n"
                          "-o  c # d.png\n   # indented comment\n@" + inner + "\n-q\n";
  EXPECT_EQ(expandOptionsFiles({"@" + outer, "scene.sdl", "@"}),
            (std::vector<std::string>{"render", "--width", "320", "-o", "a b.png", "-o", "c # d.png",
                                      "--height=10", "-q", "scene.sdl", "@"}));
  EXPECT_THROW(expandOptionsFiles({"@" + (directory.path() / "none").string()}), UsageError);
}

TEST(AntialiasingOptionsApply, FromTheMethodTable) {
  using O = AntialiasingOption;
  EXPECT_NO_THROW(checkAntialiasingOptionsApply(AntialiasingMethod::jitter, {O::samples, O::seed, O::filter}));
  EXPECT_NO_THROW(checkAntialiasingOptionsApply(AntialiasingMethod::none, {}));
  // Every option a method's row leaves empty is refused, every other taken.
  for (const AntialiasingMethodInfo& method : antialiasingMethods()) {
    for (std::size_t i = 0; i < std::size_t(O::count); ++i) {
      const auto option = O(i);
      if (method.uses(option)) {
        EXPECT_NO_THROW(checkAntialiasingOptionsApply(method.method, {option}));
      } else {
        EXPECT_THROW(checkAntialiasingOptionsApply(method.method, {option}), UsageError)
            << method.name << " " << antialiasingFlag(option);
      }
    }
  }
  try {
    checkAntialiasingOptionsApply(AntialiasingMethod::none, {O::samples});
  } catch (const UsageError& error) {
    EXPECT_STREQ(error.what(), "--samples does not apply to --aa none (it applies to grid, jitter, random)");
  }
}

}  // namespace
}  // namespace hillray::cli
