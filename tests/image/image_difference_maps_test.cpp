#include "image/image_difference_maps.hpp"

#include <gtest/gtest.h>

namespace hillray {
namespace {

Image8 flat(int width, int height, std::uint8_t value) {
  Image8 image;
  image.width = width;
  image.height = height;
  image.values.assign(static_cast<std::size_t>(width) * height * 3, value);
  return image;
}

void set(Image8& image, int x, int y, int channel, std::uint8_t value) {
  image.values[(static_cast<std::size_t>(y) * image.width + x) * 3 + channel] = value;
}

TEST(ImageDifferenceMaps, WorstPixelsLargestFirstThenInImageOrder) {
  const Image8 a = flat(4, 3, 100);
  Image8 b = a;
  set(b, 3, 0, 1, 101);  // 1
  set(b, 1, 2, 0, 90);   // 10
  set(b, 2, 1, 2, 95);   // 5
  set(b, 0, 1, 2, 110);  // 10, earlier in the image
  const std::vector<PixelDifference> worst = worstPixels(a, b, 3);
  ASSERT_EQ(worst.size(), 3u);
  EXPECT_EQ(worst[0].x, 0);
  EXPECT_EQ(worst[0].y, 1);
  EXPECT_EQ(worst[0].difference, 10);
  EXPECT_EQ(worst[0].b[2], 110);
  EXPECT_EQ(worst[0].a[2], 100);
  EXPECT_EQ(worst[1].x, 1);
  EXPECT_EQ(worst[1].y, 2);
  EXPECT_EQ(worst[2].difference, 5);
  EXPECT_EQ(worstPixels(a, b, 10).size(), 4u);  // only those that differ
  EXPECT_TRUE(worstPixels(a, a, 10).empty());
  EXPECT_THROW(worstPixels(a, flat(3, 3, 0), 1), std::invalid_argument);
}

TEST(ImageDifferenceMaps, HeatMapIsScaledToTheLargestDifference) {
  const Image8 a = flat(3, 1, 50);
  Image8 b = a;
  set(b, 1, 0, 0, 51);  // a single step: the largest difference, so the brightest colour
  Image8 map = heatMap(a, b);
  const auto top = heatMapColour(1.0);
  EXPECT_EQ(map.values[3], top[0]);
  EXPECT_EQ(map.values[4], top[1]);
  EXPECT_EQ(map.values[5], top[2]);
  EXPECT_EQ(map.values[0], 0);  // equal: black
  set(b, 2, 0, 1, 60);          // now 10 is the largest: the single step is the dimmest end
  map = heatMap(a, b);
  const auto low = heatMapColour(0.1);
  EXPECT_EQ(map.values[3], low[0]);
  EXPECT_EQ(map.values[8], top[2]);
  // Never black for a difference; brightness grows with t.
  for (double t : {1e-3, 0.2, 0.5, 0.9}) {
    const auto c = heatMapColour(t);
    EXPECT_GT(c[0] + c[1] + c[2], 100) << t;
    const auto brighter = heatMapColour(t + 0.05);
    EXPECT_GE(brighter[0] + brighter[1] + brighter[2], c[0] + c[1] + c[2]) << t;
  }
}

TEST(ImageDifferenceMaps, SideBySideWithGaps) {
  Image8 left = flat(2, 2, 10);
  Image8 right = flat(3, 2, 200);
  const Image8 images[] = {left, right};
  const Image8 joined = sideBySide(images, 1);
  EXPECT_EQ(joined.width, 6);
  EXPECT_EQ(joined.height, 2);
  EXPECT_EQ(joined.value(1, 1, 0), 10);
  EXPECT_EQ(joined.value(2, 0, 0), 128);  // the gap
  EXPECT_EQ(joined.value(3, 1, 2), 200);
  const Image8 taller[] = {left, flat(2, 3, 0)};
  EXPECT_THROW(sideBySide(taller), std::invalid_argument);
}

}  // namespace
}  // namespace hillray
