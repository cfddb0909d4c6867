#pragma once
// The `parameters` of Hill's noise textures, wood (texture -2) and marble (texture -3): the
// pattern's scale (its period, in the object's own units, per axis) and the turbulence
// amount, read by count as the checkerboard's are (render/textures/checkerboard.hpp):
//
//   n = 0 (or no `parameters`): the texture's defaults
//   n = 1: s            the same scale on every axis
//   n = 2: s t          and the turbulence t
//   n = 3: sx sy sz     a scale per axis
//   n = 4: sx sy sz t
//
// A scale must be a positive finite number and t a finite number >= 0; parametersProblem says
// what is wrong with a list that is not of this form (the interpreter warns with it), and such
// a list gives the defaults.

#include <optional>
#include <string>
#include <vector>

#include "render/geometry.hpp"

namespace hillray {

struct NoisePatternParameters {
  Vec3 scale{1.0};
  double turbulence = 0.0;

  // `defaults` where `parameters` does not fit the form above.
  static NoisePatternParameters fromParameters(const std::vector<double>& parameters,
                                               const NoisePatternParameters& defaults);
  static std::optional<std::string> parametersProblem(const std::vector<double>& parameters);

  // The point in the pattern's own space: the object-space point divided by the scale (times
  // its reciprocal, inverseScale()).
  Point3 patternPoint(const Point3& objectPoint) const;
  Vec3 inverseScale() const;
};

}  // namespace hillray
