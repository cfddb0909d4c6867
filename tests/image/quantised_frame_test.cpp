// A frame of a file's integer samples filled a window at a time: the file it writes is, byte
// for byte, the file writeImage makes of the whole Image the windows came from (8 and 16 bits,
// alpha or not, PNG and PPM, windows of a larger frame's region with an origin offset); and
// its linear values quantise back to its samples.
#include "image/image.hpp"
#include "image/image_io.hpp"
#include "image/image_window.hpp"
#include "image/quantised_frame.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace hillray {
namespace {

using testing_support::readFile;

// Colours over and under [0, 1], NaN, -0 and values at the rounding's halfway points, and
// alpha between 0 and 1: every pixel different.
Image testImage(int width, int height) {
  Image image(width, height);
  image.alpha.resize(image.pixels.size());
  const double odd[] = {-0.25, -0.0, std::numeric_limits<double>::quiet_NaN(), 0.5 / 255.0, 1.5 / 255.0,
                        0.5 / 65535.0, 1.0, 1.25, 0.999};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const size_t i = static_cast<size_t>(y) * width + x;
      image.pixels[i] = Color(std::fmod(0.013 * x + 0.007 * y, 1.1), odd[i % 9], 0.37 * std::sin(0.1 * i) + 0.5);
      image.alpha[i] = (i % 7) / 6.0;
    }
  }
  return image;
}

// The windows [x, x + side) x [y, y + side) of `region` (cut at its edges), as a renderer's
// tiles come: the last column and row partial.
std::vector<ImageWindow> windowsOf(Image& image, int x0, int y0, int x1, int y1, int side) {
  std::vector<ImageWindow> windows;
  for (int y = y0; y < y1; y += side) {
    for (int x = x0; x < x1; x += side) {
      windows.push_back(ImageWindow(image).part(x, y, std::min(x + side, x1), std::min(y + side, y1)));
    }
  }
  return windows;
}

std::vector<double> alphaOf(const Image& image, const ImageWindow& window) {
  std::vector<double> alpha;
  for (int y = window.y0(); y < window.y1(); ++y) {
    for (int x = window.x0(); x < window.x1(); ++x) alpha.push_back(image.alpha[static_cast<size_t>(y) * image.width + x]);
  }
  return alpha;
}

struct FrameCase {
  int bits;
  bool alpha;
  const char* extension;
};

TEST(QuantisedFrameTest, WindowByWindowWritesTheWholeImagesFile) {
  const testing_support::ScratchDirectory directory("hillray-quantised-frame");
  Image source = testImage(45, 29);
  for (const FrameCase& c : {FrameCase{8, false, ".png"}, FrameCase{16, false, ".png"}, FrameCase{8, true, ".png"},
                             FrameCase{16, true, ".png"}, FrameCase{8, false, ".ppm"}, FrameCase{16, false, ".ppm"}}) {
    SCOPED_TRACE(std::to_string(c.bits) + " bits" + (c.alpha ? " alpha " : " ") + c.extension);
    const ImageWriteOptions options{c.bits, c.alpha};
    Image whole = source;
    if (!c.alpha) whole.alpha.clear();
    const auto expected = directory.path() / (std::string("whole") + c.extension);
    writeImage(expected, whole, options);

    QuantisedFrame frame(source.width, source.height, 0, 0, c.bits, c.alpha);
    // In an order of their own: each window's samples go to the window's place.
    std::vector<ImageWindow> windows = windowsOf(source, 0, 0, source.width, source.height, 16);
    std::reverse(windows.begin(), windows.end());
    for (const ImageWindow& window : windows) frame.store(window, c.alpha ? alphaOf(source, window) : std::vector<double>{});
    const auto written = directory.path() / (std::string("windows") + c.extension);
    writeImage(written, frame, options);
    EXPECT_EQ(readFile(written), readFile(expected));
  }
}

// A frame of a region (origin 7, 5): the windows' pixels land at their place less the origin,
// as the region cut out of the whole image is written.
TEST(QuantisedFrameTest, AFrameOfARegionHoldsTheRegionsPixels) {
  const testing_support::ScratchDirectory directory("hillray-quantised-frame");
  Image source = testImage(45, 29);
  const int x0 = 7, y0 = 5, x1 = 40, y1 = 26;
  Image region(x1 - x0, y1 - y0);
  region.alpha.resize(region.pixels.size());
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      region.at(x - x0, y - y0) = source.at(x, y);
      region.alpha[static_cast<size_t>(y - y0) * region.width + (x - x0)] = source.alpha[static_cast<size_t>(y) * source.width + x];
    }
  }
  const ImageWriteOptions options{16, true};
  writeImage(directory.path() / "region.png", region, options);
  QuantisedFrame frame(x1 - x0, y1 - y0, x0, y0, 16, true);
  for (const ImageWindow& window : windowsOf(source, x0, y0, x1, y1, 8)) frame.store(window, alphaOf(source, window));
  writeImage(directory.path() / "windows.png", frame, options);
  EXPECT_EQ(readFile(directory.path() / "windows.png"), readFile(directory.path() / "region.png"));
  // Its linear values are in the larger frame's coordinates.
  EXPECT_EQ(quantise16(frame.linearColour(x0, y0).g), quantise16(source.at(x0, y0).g));
  EXPECT_EQ(quantise16(frame.linearAlpha(x1 - 1, y1 - 1)),
            quantise16(source.alpha[static_cast<size_t>(y1 - 1) * source.width + (x1 - 1)]));
}

// Pixels no window covered stay black, alpha 0: what an interrupted render writes for tiles
// not rendered.
TEST(QuantisedFrameTest, PixelsNeverStoredAreBlackAndTransparent) {
  Image source = testImage(20, 20);
  QuantisedFrame frame(20, 20, 0, 0, 8, true);
  frame.store(ImageWindow(source).part(0, 0, 10, 10), std::vector<double>(100, 1.0));
  EXPECT_EQ(frame.linearColour(15, 15), Color(0.0));
  EXPECT_EQ(frame.linearAlpha(15, 15), 0.0);
  EXPECT_EQ(frame.linearAlpha(9, 9), 1.0);
}

// sample / 255 and sample / 65535 quantise back to the sample, for every sample: so a state
// file written from a quantised frame continues to the same bytes.
TEST(QuantisedFrameTest, LinearValuesQuantiseBackToTheirSamples) {
  for (int q = 0; q <= 255; ++q) ASSERT_EQ(quantise8(q / 255.0), q);
  for (int q = 0; q <= 65535; ++q) ASSERT_EQ(quantise16(q / 65535.0), q);
  Image source = testImage(9, 3);
  for (const int bits : {8, 16}) {
    QuantisedFrame frame(9, 3, 0, 0, bits, true);
    frame.store(ImageWindow(source), source.alpha);
    for (int y = 0; y < 3; ++y) {
      for (int x = 0; x < 9; ++x) {
        const Color a = frame.linearColour(x, y), b = source.at(x, y);
        for (int c = 0; c < 3; ++c) {
          if (bits == 8) EXPECT_EQ(quantise8(a[c]), quantise8(b[c]));
          else EXPECT_EQ(quantise16(a[c]), quantise16(b[c]));
        }
      }
    }
  }
}

TEST(QuantisedFrameTest, RefusesWhatItCannotHold) {
  EXPECT_THROW(QuantisedFrame(4, 4, 0, 0, 12, false), std::invalid_argument);
  EXPECT_THROW(QuantisedFrame(0, 4, 0, 0, 8, false), std::invalid_argument);
  const testing_support::ScratchDirectory directory("hillray-quantised-frame");
  const QuantisedFrame frame(4, 4, 0, 0, 8, false);
  EXPECT_THROW(writeImage(directory.path() / "a.png", frame, ImageWriteOptions{16, false}), std::invalid_argument);
  EXPECT_THROW(writeImage(directory.path() / "a.png", frame, ImageWriteOptions{8, true}), std::invalid_argument);
}

}  // namespace
}  // namespace hillray
