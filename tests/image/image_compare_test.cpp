#include "image/image_compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace hillray {
namespace {

Image8 imageOf(int width, int height, std::vector<std::uint8_t> values) {
  Image8 image;
  image.width = width;
  image.height = height;
  image.channels = 3;
  image.values = std::move(values);
  return image;
}

TEST(ImageCompare, IdenticalImages) {
  const Image8 a = imageOf(2, 1, {0, 10, 20, 30, 40, 255});
  const ImageDifference d = compareImages(a, a);
  EXPECT_EQ(d.values, 6);
  EXPECT_EQ(d.equalValues, 6);
  EXPECT_DOUBLE_EQ(d.exactMatchPercent, 100.0);
  EXPECT_EQ(d.maxDifference, 0);
  EXPECT_DOUBLE_EQ(d.rmse, 0.0);
  EXPECT_TRUE(std::isinf(d.psnr) && d.psnr > 0);
  EXPECT_EQ(d.differenceImage.values, std::vector<std::uint8_t>(6, 0));
}

TEST(ImageCompare, KnownDifferences) {
  // Differences per value: 0, 1, 0, 2, 0, 20 (one of them negative).
  const Image8 a = imageOf(2, 1, {0, 10, 20, 30, 40, 255});
  const Image8 b = imageOf(2, 1, {0, 11, 20, 28, 40, 235});
  const ImageDifference d = compareImages(a, b);
  EXPECT_EQ(d.values, 6);
  EXPECT_EQ(d.equalValues, 3);
  EXPECT_DOUBLE_EQ(d.exactMatchPercent, 50.0);
  EXPECT_EQ(d.maxDifference, 20);
  const double rmse = std::sqrt((1.0 + 4.0 + 400.0) / 6.0);
  EXPECT_NEAR(d.rmse, rmse, 1e-12);
  EXPECT_NEAR(d.psnr, 20.0 * std::log10(255.0 / rmse), 1e-9);
  EXPECT_EQ(d.differenceImage.width, 2);
  EXPECT_EQ(d.differenceImage.height, 1);
  EXPECT_EQ(d.differenceImage.values,
            (std::vector<std::uint8_t>{0, 1 * kDifferenceAmplification, 0,
                                       2 * kDifferenceAmplification, 0, 255}));
}

TEST(ImageCompare, SizeMismatchThrows) {
  const Image8 a = imageOf(2, 1, {0, 0, 0, 0, 0, 0});
  const Image8 b = imageOf(1, 2, {0, 0, 0, 0, 0, 0});
  EXPECT_THROW(compareImages(a, b), std::invalid_argument);
}

}  // namespace
}  // namespace hillray
