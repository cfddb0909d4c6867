#include "cli/image_region.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace hillray::cli {
namespace {

std::invalid_argument badRegion(std::string_view text, const std::string& why) {
  return std::invalid_argument("--region " + std::string(text) + ": " + why);
}

int edge(double value, bool fraction, int size) {
  return fraction ? static_cast<int>(std::floor(value * size + 0.5)) : static_cast<int>(value);
}

}  // namespace

RegionSpec parseRegion(std::string_view text) {
  std::vector<std::string_view> parts;
  for (size_t start = 0;;) {
    const size_t colon = text.find(':', start);
    parts.push_back(text.substr(start, colon == std::string_view::npos ? std::string_view::npos : colon - start));
    if (colon == std::string_view::npos) break;
    start = colon + 1;
  }
  if (parts.size() != 4) throw badRegion(text, "expected x0:y0:x1:y1 (four numbers separated by colons)");
  RegionSpec region;
  region.fractions = text.find('.') != std::string_view::npos;
  for (size_t i = 0; i < 4; ++i) {
    const std::string_view part = parts[i];
    double value = 0.0;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || error != std::errc() || end != part.data() + part.size() || !std::isfinite(value)) {
      throw badRegion(text, "`" + std::string(part) + "` is not a number");
    }
    if (value < 0.0) throw badRegion(text, "`" + std::string(part) + "` is negative");
    if (region.fractions && value > 1.0) {
      throw badRegion(text, "with a decimal point the numbers are fractions of the frame, from 0 to 1; `" +
                                std::string(part) + "` is more");
    }
    if (!region.fractions && value > 1e6) throw badRegion(text, "`" + std::string(part) + "` is too large");
    region.values[i] = value;
  }
  return region;
}

Tile resolveRegion(const RegionSpec& region, int width, int height) {
  const Tile pixels{edge(region.values[0], region.fractions, width), edge(region.values[1], region.fractions, height),
                    edge(region.values[2], region.fractions, width), edge(region.values[3], region.fractions, height)};
  const std::string text = regionText(pixels);
  if (pixels.x1 <= pixels.x0 || pixels.y1 <= pixels.y0) {
    throw std::invalid_argument("--region " + text + " is empty (x0 < x1 and y0 < y1, the ends exclusive)");
  }
  if (pixels.x1 > width || pixels.y1 > height) {
    throw std::invalid_argument("--region " + text + " reaches outside the " + std::to_string(width) + "x" +
                                std::to_string(height) + " frame");
  }
  return pixels;
}

std::string regionText(const Tile& region) {
  return std::to_string(region.x0) + ":" + std::to_string(region.y0) + ":" + std::to_string(region.x1) + ":" +
         std::to_string(region.y1);
}

}  // namespace hillray::cli
