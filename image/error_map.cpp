#include "image/error_map.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

namespace hillray {
namespace {

struct Stop {
  double t;
  double r, g, b;
};
// Dark blue, purple, red, orange, pale yellow: rising in lightness, so the map also reads in
// grey; the first stop is well clear of black.
constexpr Stop kStops[] = {{0.0, 0.10, 0.10, 0.55},
                           {0.3, 0.50, 0.10, 0.65},
                           {0.55, 0.85, 0.15, 0.30},
                           {0.8, 1.00, 0.55, 0.05},
                           {1.0, 1.00, 1.00, 0.70}};

std::uint8_t byte(double v) { return static_cast<std::uint8_t>(std::lround(255.0 * v)); }

std::array<std::uint8_t, 3> colourAt(double t) {
  t = std::clamp(t, 0.0, 1.0);
  for (size_t i = 1; i < std::size(kStops); ++i) {
    const Stop& a = kStops[i - 1];
    const Stop& b = kStops[i];
    if (t > b.t) continue;
    const double f = (t - a.t) / (b.t - a.t);
    return {byte(a.r + f * (b.r - a.r)), byte(a.g + f * (b.g - a.g)), byte(a.b + f * (b.b - a.b))};
  }
  const Stop& last = kStops[std::size(kStops) - 1];
  return {byte(last.r), byte(last.g), byte(last.b)};
}

double clamp01(double v) { return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; }  // NaN maps to 0

}  // namespace

std::array<std::uint8_t, 3> errorMapColour(double steps) {
  if (!(steps > kErrorMapFloor)) return {0, 0, 0};
  return colourAt(std::log(steps / kErrorMapFloor) / std::log(kErrorMapFullScale / kErrorMapFloor));
}

Image8 errorMap(const Image& image, const Image& reference) {
  if (image.width != reference.width || image.height != reference.height) {
    throw std::invalid_argument("error map: the image and the reference differ in size");
  }
  Image8 map{image.width, image.height, 3, {}};
  map.values.reserve(image.pixels.size() * 3);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    double largest = 0.0;
    for (int c = 0; c < 3; ++c) {
      largest = std::max(largest,
                         255.0 * std::abs(clamp01(image.pixels[i][c]) - clamp01(reference.pixels[i][c])));
    }
    for (const std::uint8_t v : errorMapColour(largest)) map.values.push_back(v);
  }
  return map;
}

Image8 errorMapLegend(int width, int height) {
  Image8 legend{width, height, 3, {}};
  legend.values.reserve(static_cast<size_t>(width) * height * 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double t = width > 1 ? double(x) / (width - 1) : 1.0;
      for (const std::uint8_t v : colourAt(t)) legend.values.push_back(v);
    }
  }
  return legend;
}

}  // namespace hillray
