#include "image/image_difference_maps.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace hillray {
namespace {

void checkComparable(const Image8& a, const Image8& b) {
  if (a.width != b.width || a.height != b.height || a.channels != 3 || b.channels != 3 ||
      a.values.size() != b.values.size()) {
    throw std::invalid_argument("difference maps need two RGB images of one size, not " +
                                std::to_string(a.width) + "x" + std::to_string(a.height) + "x" +
                                std::to_string(a.channels) + " and " + std::to_string(b.width) +
                                "x" + std::to_string(b.height) + "x" + std::to_string(b.channels));
  }
}

int pixelDifference(const Image8& a, const Image8& b, std::size_t pixel) {
  int largest = 0;
  for (int c = 0; c < 3; ++c) {
    largest = std::max(largest, std::abs(int(a.values[pixel * 3 + c]) - int(b.values[pixel * 3 + c])));
  }
  return largest;
}

// The ramp's stops: t and colour.
struct Stop {
  double t;
  std::array<double, 3> colour;
};
constexpr Stop kRamp[] = {
    {0.0, {50, 40, 200}},    // blue
    {0.35, {200, 40, 130}},  // magenta
    {0.7, {255, 140, 0}},    // orange
    {1.0, {255, 255, 170}},  // pale yellow
};

constexpr std::uint8_t kGapGrey = 128;

}  // namespace

std::vector<PixelDifference> worstPixels(const Image8& a, const Image8& b, std::size_t count) {
  checkComparable(a, b);
  std::vector<PixelDifference> differing;
  const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
  for (std::size_t p = 0; p < pixels; ++p) {
    const int difference = pixelDifference(a, b, p);
    if (difference == 0) continue;
    PixelDifference entry;
    entry.x = static_cast<int>(p % a.width);
    entry.y = static_cast<int>(p / a.width);
    for (int c = 0; c < 3; ++c) {
      entry.a[c] = a.values[p * 3 + c];
      entry.b[c] = b.values[p * 3 + c];
    }
    entry.difference = difference;
    differing.push_back(entry);
  }
  // Largest first; equal differences in the image's order (top to bottom, left to right).
  const std::size_t kept = std::min(count, differing.size());
  std::partial_sort(differing.begin(), differing.begin() + kept, differing.end(),
                    [](const PixelDifference& l, const PixelDifference& r) {
                      if (l.difference != r.difference) return l.difference > r.difference;
                      return l.y != r.y ? l.y < r.y : l.x < r.x;
                    });
  differing.resize(kept);
  return differing;
}

std::array<std::uint8_t, 3> heatMapColour(double t) {
  t = std::clamp(t, 0.0, 1.0);
  std::size_t upper = 1;
  while (upper + 1 < std::size(kRamp) && t > kRamp[upper].t) ++upper;
  const Stop& low = kRamp[upper - 1];
  const Stop& high = kRamp[upper];
  const double f = (t - low.t) / (high.t - low.t);
  std::array<std::uint8_t, 3> colour{};
  for (int c = 0; c < 3; ++c) {
    colour[c] = static_cast<std::uint8_t>(std::lround(low.colour[c] + f * (high.colour[c] - low.colour[c])));
  }
  return colour;
}

Image8 heatMap(const Image8& a, const Image8& b) {
  checkComparable(a, b);
  Image8 map;
  map.width = a.width;
  map.height = a.height;
  map.channels = 3;
  map.values.assign(a.values.size(), 0);
  const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
  int largest = 0;
  for (std::size_t p = 0; p < pixels; ++p) largest = std::max(largest, pixelDifference(a, b, p));
  if (largest == 0) return map;
  for (std::size_t p = 0; p < pixels; ++p) {
    const int difference = pixelDifference(a, b, p);
    if (difference == 0) continue;
    const auto colour = heatMapColour(double(difference) / double(largest));
    for (int c = 0; c < 3; ++c) map.values[p * 3 + c] = colour[c];
  }
  return map;
}

Image8 sideBySide(std::span<const Image8> images, int gap) {
  if (images.empty()) throw std::invalid_argument("side by side needs at least one image");
  int width = 0;
  for (const Image8& image : images) {
    if (image.channels != 3 || image.height != images.front().height) {
      throw std::invalid_argument("side by side needs RGB images of one height");
    }
    width += image.width;
  }
  width += gap * static_cast<int>(images.size() - 1);
  Image8 joined;
  joined.width = width;
  joined.height = images.front().height;
  joined.channels = 3;
  joined.values.assign(static_cast<std::size_t>(width) * joined.height * 3, kGapGrey);
  int left = 0;
  for (const Image8& image : images) {
    for (int y = 0; y < image.height; ++y) {
      const auto* row = image.values.data() + static_cast<std::size_t>(y) * image.width * 3;
      std::copy(row, row + static_cast<std::size_t>(image.width) * 3,
                joined.values.begin() + (static_cast<std::size_t>(y) * width + left) * 3);
    }
    left += image.width + gap;
  }
  return joined;
}

}  // namespace hillray
