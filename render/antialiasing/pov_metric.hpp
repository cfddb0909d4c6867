#pragma once
// POV-Ray 3.7's antialiasing threshold metric (povray-reference.md 4.2): colours encoded with
// Antialias_Gamma 2.5 as max(c, 0)^(1/2.5) (no upper clamp), then |dr| + |dg| + |db| (+ the
// transmit difference, always 0 here), compared with >= threshold.

#include "image/color.hpp"

#include <algorithm>
#include <cmath>

namespace hillray::pov_aa {

inline constexpr double antialiasGamma = 2.5;

inline Color encodeForThreshold(const Color& c) {
  return Color(std::pow(std::max(c.r, 0.0), 1.0 / antialiasGamma),
               std::pow(std::max(c.g, 0.0), 1.0 / antialiasGamma),
               std::pow(std::max(c.b, 0.0), 1.0 / antialiasGamma));
}

// Distance between two already encoded colours.
inline double encodedDistance(const Color& a, const Color& b) {
  return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
}

}  // namespace hillray::pov_aa
