#include "image/image_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace hillray {
namespace {

Image uniform(int w, int h, double v) {
  Image image(w, h);
  for (Color& c : image.pixels) c = Color(v);
  return image;
}

TEST(ImageError, IdenticalImagesHaveNoErrorAndInfinitePsnr) {
  Image a = uniform(3, 2, 0.5);
  a.at(1, 1) = Color(0.1, 0.9, 0.3);
  const ImageError e = measureError(a, a);
  EXPECT_EQ(e.all.pixels, 6);
  EXPECT_DOUBLE_EQ(e.all.rmse, 0.0);
  EXPECT_TRUE(std::isinf(e.all.psnr) && e.all.psnr > 0);
  EXPECT_DOUBLE_EQ(e.all.maxError, 0.0);
  EXPECT_DOUBLE_EQ(e.all.shareOff, 0.0);
}

TEST(ImageError, KnownDifferences) {
  // Four pixels; one has its red channel 10 steps too bright, one its green 1 step.
  const Image reference = uniform(2, 2, 0.5);
  Image image = reference;
  image.at(0, 0).r += 10.0 / 255.0;
  image.at(1, 1).g += 1.0 / 255.0;
  const ImageError e = measureError(image, reference);
  // 12 channel values: squares 100 and 1.
  EXPECT_NEAR(e.all.rmse, std::sqrt(101.0 / 12.0), 1e-9);
  EXPECT_NEAR(e.all.psnr, 20.0 * std::log10(255.0 / std::sqrt(101.0 / 12.0)), 1e-9);
  EXPECT_NEAR(e.all.maxError, 10.0, 1e-9);
  // Only the 10-step pixel is off by more than one step.
  EXPECT_DOUBLE_EQ(e.all.shareOff, 0.25);
}

TEST(ImageError, ValuesAreClampedToTheFileRange) {
  const Image reference = uniform(1, 1, 1.0);
  const Image brighter = uniform(1, 1, 3.0);
  EXPECT_DOUBLE_EQ(measureError(brighter, reference).all.rmse, 0.0);
}

TEST(ImageError, EdgeMaskOfAStepImage) {
  // Columns 0-2 black, 3-5 white: the edge pixels are columns 2 and 3 of every row.
  Image step = uniform(6, 3, 0.0);
  for (int y = 0; y < 3; ++y) {
    for (int x = 3; x < 6; ++x) step.at(x, y) = Color(1.0);
  }
  // A gentle gradient of 10 steps per pixel in the black half is not an edge.
  step.at(0, 0) = Color(10.0 / 255.0);
  const std::vector<bool> mask = edgeMask(step);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 6; ++x) {
      EXPECT_EQ(mask[y * 6 + x], x == 2 || x == 3) << x << "," << y;
    }
  }

  // An error on an edge pixel shows in `edges`; one off the edges only in `all`.
  Image image = step;
  image.at(2, 1) = Color(0.5);  // 127.5 steps on one of the six edge pixels
  image.at(5, 0) = Color(0.0);  // off the edges
  const ImageError e = measureError(image, step);
  EXPECT_EQ(e.edges.pixels, 6);
  EXPECT_NEAR(e.edges.maxError, 127.5, 1e-9);
  EXPECT_NEAR(e.edges.rmse, std::sqrt(3 * 127.5 * 127.5 / 18.0), 1e-9);
  EXPECT_DOUBLE_EQ(e.edges.shareOff, 1.0 / 6.0);
  EXPECT_NEAR(e.all.maxError, 255.0, 1e-9);
  EXPECT_DOUBLE_EQ(e.all.shareOff, 2.0 / 18.0);
}

TEST(ImageError, DifferentSizesAreRejected) {
  EXPECT_THROW(measureError(uniform(2, 2, 0), uniform(2, 3, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace hillray
