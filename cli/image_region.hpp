#pragma once
// `--region x0:y0:x1:y1`: the part of the frame to render. Whole numbers are pixels counted
// from 0 at the top-left, the end exclusive (x0 <= x < x1, y0 <= y < y1); numbers written with
// a decimal point are fractions of the width and height from 0 to 1, as POV-Ray's
// +SC/+EC/+SR/+ER take them (0.5 = half-way), rounded to the nearest pixel edge.

#include "render/antialiasing/antialiaser.hpp"

#include <array>
#include <string>
#include <string_view>

namespace hillray::cli {

struct RegionSpec {
  std::array<double, 4> values{};  // x0, y0, x1, y1
  bool fractions = false;
};

// Throws std::invalid_argument, saying what is wrong with `text`.
RegionSpec parseRegion(std::string_view text);

// The pixels `region` names in a width x height frame; throws std::invalid_argument for a
// region that is empty or reaches outside the frame.
Tile resolveRegion(const RegionSpec& region, int width, int height);

// "x0:y0:x1:y1" in pixels.
std::string regionText(const Tile& region);

}  // namespace hillray::cli
