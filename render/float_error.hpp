#pragma once
// Rounding-error bounds for hit points, and spawning rays off a surface without a fixed
// epsilon (pbrt-v4's construction, chapter 6.8 of "Physically Based Rendering"): each hit
// point carries a conservative bound on the error of its coordinates, and a secondary ray
// starts just outside that error box on the side it leaves towards, so it can neither hit
// the surface it left nor skip a surface a little further on. Scale-free: the offset is
// relative to the magnitude of the coordinates, so a scene at 1e-4 or 1e6 behaves the same.

#include "render/geometry.hpp"

#include <cfloat>
#include <cmath>

namespace hillray {

// gamma(n) = n u / (1 - n u), u the unit roundoff: bounds the relative error of n chained
// floating-point operations (Higham).
constexpr double gamma(int n) {
  constexpr double unitRoundoff = DBL_EPSILON * 0.5;
  return (n * unitRoundoff) / (1.0 - n * unitRoundoff);
}

// p' = M p for an affine M, with the error bound of p' given the error bound of p.
inline Point3 transformPointWithError(const Mat4& m, const Point3& p, const Vec3& pError,
                                      Vec3& transformedError) {
  const Point3 result(m * glm::dvec4(p, 1.0));
  for (int row = 0; row < 3; ++row) {
    const double fromRounding = std::abs(m[0][row] * p.x) + std::abs(m[1][row] * p.y) +
                                std::abs(m[2][row] * p.z) + std::abs(m[3][row]);
    const double fromInput = std::abs(m[0][row]) * pError.x + std::abs(m[1][row]) * pError.y +
                             std::abs(m[2][row]) * pError.z;
    transformedError[row] = gamma(3) * fromRounding + (gamma(3) + 1.0) * fromInput;
  }
  return result;
}

// The origin for a ray leaving the surface point p (error bound pError, unit normal n) in
// direction w: p pushed along n just past the error box, to the side w points into, then
// rounded one more ulp away from p so the addition itself cannot fall back inside.
inline Point3 offsetRayOrigin(const Point3& p, const Vec3& pError, const Vec3& n, const Vec3& w) {
  const double distance = glm::dot(glm::abs(n), pError);
  Vec3 offset = distance * n;
  if (glm::dot(w, n) < 0.0) offset = -offset;
  Point3 origin = p + offset;
  for (int axis = 0; axis < 3; ++axis) {
    if (offset[axis] > 0.0) origin[axis] = std::nextafter(origin[axis], infinity);
    else if (offset[axis] < 0.0) origin[axis] = std::nextafter(origin[axis], -infinity);
  }
  return origin;
}

}  // namespace hillray
