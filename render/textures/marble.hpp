#pragma once
// Hill's marble (texture -3), defined as POV-Ray 3.7's `marble` pattern (source/backend/
// pattern/pattern.cpp, marble_pattern, at tag v3.7.0.10) so that it exports as one:
//
//   bands across the x axis of the pattern space q (the object's space divided by the scale),
//   disturbed by turbulence: m(q) = qx + t turbulence(q), t the turbulence amount;
//   value = colourMapIndex(m): 0, 1, 0 ... across each unit of m (the triangle wave, POV-Ray's
//   default for marble; render/textures/waves.hpp).
//
// Defaults: a period of 0.5 (a unit sphere or cube shows four bands of veins across) and
// turbulence 0.5, which bends the bands into veins.

#include <vector>

#include "render/textures/noise_pattern_parameters.hpp"

namespace hillray {

inline constexpr int marbleTexture = -3;

struct Marble {
  NoisePatternParameters parameters;

  static NoisePatternParameters defaults();
  static Marble fromParameters(const std::vector<double>& parameters);
  // The raw pattern at a point of the pattern's own space (before the wave).
  static double bands(const Point3& patternPoint, double turbulence);
  // bands(patternPoint, turbulence) given turbulence(patternPoint) (render/textures/
  // turbulence.hpp), for a turbulence amount other than 0 (then bands takes no noise).
  static double bandsOfTurbulence(const Point3& patternPoint, double turbulence, double noise) {
    return patternPoint.x + turbulence * noise;
  }
  // The texture's value in [0, 1] at a point of the pattern's space: colourMapIndex of bands.
  static double valueInPatternSpace(const Point3& patternPoint, double turbulence);
  // The texture's value in [0, 1] at an object-space point.
  double value(const Point3& objectPoint) const;
};

}  // namespace hillray
