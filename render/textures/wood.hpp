#pragma once
// Hill's wood (texture -2), defined as POV-Ray 3.7's `wood` pattern (source/backend/pattern/
// pattern.cpp, wood_pattern, at tag v3.7.0.10) so that it exports as one:
//
//   rings around the z axis of the pattern space q (the object's space divided by the scale):
//   r(q) = |(qx + cycloidal((qx + Tx) t), qy + cycloidal((qy + Ty) t))|
//   with T = turbulenceVector(q) and t the turbulence amount (no displacement for t = 0);
//   value = colourMapIndex(r): 0 on the axis, 1 half a ring out, 0 a ring out, ... (the
//   triangle wave, POV-Ray's default for wood; render/textures/waves.hpp).
//
// Defaults: rings 0.25 apart (a unit sphere or cube shows four from its axis to its rim) and
// turbulence 0.05, which wavers the rings without breaking them up.

#include <vector>

#include "render/textures/noise_pattern_parameters.hpp"

namespace hillray {

inline constexpr int woodTexture = -2;

struct Wood {
  NoisePatternParameters parameters;

  static NoisePatternParameters defaults();
  static Wood fromParameters(const std::vector<double>& parameters);
  // The raw pattern at a point of the pattern's own space (before the wave).
  static double rings(const Point3& patternPoint, double turbulence);
  // rings(patternPoint, turbulence) given turbulenceVectorXY(patternPoint) (render/textures/
  // turbulence.hpp), for a turbulence amount other than 0 (then rings takes no noise).
  static double ringsOfDisplacement(const Point3& patternPoint, double turbulence,
                                    const glm::dvec2& displacement);
  // The texture's value in [0, 1] at a point of the pattern's space: colourMapIndex of rings.
  static double valueInPatternSpace(const Point3& patternPoint, double turbulence);
  // The texture's value in [0, 1] at an object-space point.
  double value(const Point3& objectPoint) const;
};

}  // namespace hillray
