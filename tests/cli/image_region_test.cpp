// --region: pixels or fractions, checked against the frame.
#include "cli/image_region.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hillray::cli {
namespace {

void expectTile(const Tile& tile, int x0, int y0, int x1, int y1) {
  EXPECT_EQ(tile.x0, x0);
  EXPECT_EQ(tile.y0, y0);
  EXPECT_EQ(tile.x1, x1);
  EXPECT_EQ(tile.y1, y1);
}

TEST(ImageRegionTest, WholeNumbersArePixelsWithExclusiveEnds) {
  const RegionSpec region = parseRegion("10:20:30:40");
  EXPECT_FALSE(region.fractions);
  expectTile(resolveRegion(region, 64, 48), 10, 20, 30, 40);
  expectTile(resolveRegion(parseRegion("0:0:1:1"), 64, 48), 0, 0, 1, 1);  // one pixel, not the frame
}

TEST(ImageRegionTest, ADecimalPointMakesFractionsOfTheFrame) {
  const RegionSpec region = parseRegion("0.5:0:1.0:0.25");
  EXPECT_TRUE(region.fractions);
  expectTile(resolveRegion(region, 640, 480), 320, 0, 640, 120);
  expectTile(resolveRegion(parseRegion("0.0:0.0:1.0:1.0"), 75, 41), 0, 0, 75, 41);
  expectTile(resolveRegion(parseRegion("0.125:0:0.375:1."), 75, 41), 9, 0, 28, 41);  // 9.375, 28.125
}

TEST(ImageRegionTest, MalformedRegionsAreRefusedWithTheReason) {
  auto messageOf = [](const char* text) {
    try {
      parseRegion(text);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(messageOf("1:2:3").find("x0:y0:x1:y1"), std::string::npos);
  EXPECT_NE(messageOf("1:2:x:4").find("`x` is not a number"), std::string::npos);
  EXPECT_NE(messageOf("1:-2:3:4").find("negative"), std::string::npos);
  EXPECT_NE(messageOf("0.5:0:1.5:1").find("fractions"), std::string::npos);
  EXPECT_NE(messageOf("1::3:4").find("is not a number"), std::string::npos);
}

TEST(ImageRegionTest, EmptyOrOutsideRegionsAreRefused) {
  EXPECT_THROW(resolveRegion(parseRegion("10:10:10:20"), 64, 48), std::invalid_argument);
  EXPECT_THROW(resolveRegion(parseRegion("20:10:10:20"), 64, 48), std::invalid_argument);
  try {
    resolveRegion(parseRegion("0:0:65:48"), 64, 48);
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("outside the 64x48 frame"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace hillray::cli
