// `hillray compare`: the worst pixels, the heat map, the side-by-side image, antialiasing passed
// to both renderers, and --min-match's exit status. Needs POV-Ray (scripts/install-deps
// installs it); the images are tiny.
#include "tests/cli/cli_test_support.hpp"
#include "tests/support/png_header.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace hillray::cli_test {
namespace {

using testing_support::pngWidth;

class CliCompare : public CliTest {
 protected:
  void SetUp() override {
    if (!povrayInstalled()) GTEST_SKIP() << "povray is not installed (scripts/install-deps installs it)";
    CliTest::SetUp();
  }
};

double exactMatch(const std::string& out) {
  const std::size_t at = out.find("exact match: ");
  return at == std::string::npos ? -1.0 : std::stod(out.substr(at + 13));
}

// A sphere with a negative specular: hillray darkens its highlight, which POV-Ray cannot do
// (docs/povray.md: the export writes the channels as 0 and warns), so the images differ there.
const char* const darkHighlight =
    "camera { eye 3 4 5 look 0 0 0 }\nlight 10 10 10 1 1 1\n"
    "diffuse .8 .5 .2 specular -.6 -.6 -.6 specularExponent 20\nsphere\n";

TEST_F(CliCompare, NamesTheWorstPixelsAndWritesTheHeatMapAndSideBySide) {
  write("highlight.sdl", darkHighlight);
  const CommandResult run = hillray(
      "compare highlight.sdl --width 24 --height 16 --worst 2 --heat-map heat.png "
      "--side-by-side both.png --hillray-image ours.png --povray-image theirs.png");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_LT(exactMatch(run.out), 99.0) << run.out;
  // Two rows of "x y   hillray r g b   POV-Ray r g b   difference", largest first.
  const std::size_t header = run.out.find("worst pixels (x y from the top left: hillray, POV-Ray, "
                                          "largest channel difference):\n");
  ASSERT_NE(header, std::string::npos) << run.out;
  const std::string rows = run.out.substr(run.out.find('\n', header) + 1);
  int x = 0, y = 0, a[3], b[3], difference = 0, x2 = 0, y2 = 0, a2[3], b2[3], difference2 = 0;
  ASSERT_EQ(std::sscanf(rows.c_str(), " %d %d %d %d %d %d %d %d %d %d %d %d %d %d %d %d %d %d", &x,
                        &y, &a[0], &a[1], &a[2], &b[0], &b[1], &b[2], &difference, &x2, &y2,
                        &a2[0], &a2[1], &a2[2], &b2[0], &b2[1], &b2[2], &difference2),
            18)
      << rows;
  EXPECT_GE(difference, difference2);
  EXPECT_GT(difference2, 0);
  int largest = 0;
  for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(a[c] - b[c]));
  EXPECT_EQ(largest, difference);
  const std::size_t maxAt = run.out.find("max difference: ");
  EXPECT_EQ(std::stoi(run.out.substr(maxAt + 16)), difference);
  EXPECT_EQ(run.out.find("\n  ", run.out.find('\n', run.out.find('\n', header) + 1) + 1),
            std::string::npos)  // only two rows
      << run.out;
  // The heat map is the size of the renders; the side-by-side holds three with two gaps of 4.
  EXPECT_EQ(pngWidth(readFile(directory_ / "heat.png")), 24);
  EXPECT_EQ(pngWidth(readFile(directory_ / "both.png")), 3 * 24 + 2 * 4);
  EXPECT_NE(readFile(directory_ / "ours.png"), readFile(directory_ / "theirs.png"));
}

TEST_F(CliCompare, MinMatchSetsTheExitStatus) {
  write("highlight.sdl", darkHighlight);
  const std::string compare = "compare highlight.sdl --width 16 --height 12 --worst 0";
  const CommandResult below = hillray(compare + " --min-match 99.5");
  EXPECT_EQ(below.status, 3);
  EXPECT_NE(below.err.find("is below --min-match 99.5 %"), std::string::npos) << below.err;
  EXPECT_NE(below.out.find("exact match: "), std::string::npos);  // the report is still printed
  EXPECT_EQ(below.out.find("worst pixels"), std::string::npos);
  EXPECT_EQ(hillray(compare + " --min-match 10").status, 0);
  EXPECT_EQ(hillray(compare + " --min-match 101").status, 2);
}

TEST_F(CliCompare, AntialiasingReachesBothRenderers) {
  write("scene.sdl", tinyScene);
  const std::string size = " --width 32 --height 24";
  const CommandResult plain = hillray("compare scene.sdl --hillray-image plain.png" + size);
  ASSERT_EQ(plain.status, 0) << plain.err;
  const CommandResult pov1 =
      hillray("compare scene.sdl --aa pov1 --threshold 0.1 --depth 2 --hillray-image aa.png" + size);
  ASSERT_EQ(pov1.status, 0) << pov1.err;
  // hillray antialiased (its image changed) and POV-Ray did the same (they still agree).
  EXPECT_NE(readFile(directory_ / "aa.png"), readFile(directory_ / "plain.png"));
  EXPECT_GE(exactMatch(plain.out), 99.9) << plain.out;
  EXPECT_GE(exactMatch(pov1.out), 99.9) << pov1.out;
  // Methods POV-Ray does not have, and options the method does not use, are usage errors.
  EXPECT_EQ(hillray("compare scene.sdl --aa adaptive" + size).status, 2);
  EXPECT_EQ(hillray("compare scene.sdl --aa pov2 --samples 3" + size).status, 2);
}

}  // namespace
}  // namespace hillray::cli_test
