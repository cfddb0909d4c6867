#include "image/image_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace hillray {
namespace {

constexpr double kSteps = 255.0;

double clamp01(double v) { return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; }  // NaN maps to 0

int channel8(const Color& c, int channel) { return quantise8(c[channel]); }

// Sums over the pixels one measure set covers.
struct Accumulator {
  long long pixels = 0;
  long long pixelsOff = 0;
  double squaredSum = 0;
  double maxError = 0;

  void add(const Color& a, const Color& b) {
    ++pixels;
    bool off = false;
    for (int c = 0; c < 3; ++c) {
      const double difference = kSteps * std::abs(clamp01(a[c]) - clamp01(b[c]));
      squaredSum += difference * difference;
      maxError = std::max(maxError, difference);
      if (std::abs(channel8(a, c) - channel8(b, c)) > 1) off = true;
    }
    if (off) ++pixelsOff;
  }

  ErrorMeasures measures() const {
    ErrorMeasures m;
    m.pixels = pixels;
    if (pixels == 0) return m;
    m.rmse = std::sqrt(squaredSum / (3.0 * static_cast<double>(pixels)));
    m.psnr = m.rmse > 0 ? 20.0 * std::log10(kSteps / m.rmse)
                        : std::numeric_limits<double>::infinity();
    m.maxError = maxError;
    m.shareOff = static_cast<double>(pixelsOff) / static_cast<double>(pixels);
    return m;
  }
};

}  // namespace

std::vector<bool> edgeMask(const Image& reference, int threshold8) {
  const int w = reference.width;
  const int h = reference.height;
  std::vector<bool> mask(static_cast<size_t>(w) * h, false);
  auto differs = [&](int x0, int y0, int x1, int y1) {
    for (int c = 0; c < 3; ++c) {
      if (std::abs(channel8(reference.at(x0, y0), c) - channel8(reference.at(x1, y1), c)) >
          threshold8) {
        return true;
      }
    }
    return false;
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      // Each neighbouring pair is tested once and marks both its pixels.
      if (x + 1 < w && differs(x, y, x + 1, y)) {
        mask[static_cast<size_t>(y) * w + x] = true;
        mask[static_cast<size_t>(y) * w + x + 1] = true;
      }
      if (y + 1 < h && differs(x, y, x, y + 1)) {
        mask[static_cast<size_t>(y) * w + x] = true;
        mask[static_cast<size_t>(y + 1) * w + x] = true;
      }
    }
  }
  return mask;
}

ImageError measureError(const Image& image, const Image& reference, int edgeThreshold8) {
  if (image.width != reference.width || image.height != reference.height ||
      image.pixels.size() != reference.pixels.size()) {
    throw std::invalid_argument(
        "cannot measure the error between images of different sizes: " +
        std::to_string(image.width) + "x" + std::to_string(image.height) + " and " +
        std::to_string(reference.width) + "x" + std::to_string(reference.height));
  }
  const std::vector<bool> edges = edgeMask(reference, edgeThreshold8);
  Accumulator all;
  Accumulator onEdges;
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    all.add(image.pixels[i], reference.pixels[i]);
    if (edges[i]) onEdges.add(image.pixels[i], reference.pixels[i]);
  }
  return ImageError{all.measures(), onEdges.measures()};
}

}  // namespace hillray
