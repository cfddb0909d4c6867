#pragma once
// Rounding-error bounds for hit points, and spawning rays off a surface without a fixed
// epsilon (pbrt-v4's construction, chapter 6.8 of "Physically Based Rendering"): each hit
// point carries a conservative bound on the error of its coordinates, and a secondary ray
// starts just outside that error box on the side it leaves towards, so it can neither hit
// the surface it left nor skip a surface a little further on. Scale-free: the offset is
// relative to the magnitude of the coordinates, so a scene at 1e-4 or 1e6 behaves the same.

#include "render/geometry.hpp"

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>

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

// What taking a point near the world hit point pWorld back into object space (the origin of a
// ray spawned off it, through Transform::applyInverseToRay) may add, as a world-space error box
// to widen the hit's bound by, so that spawnRay's offset clears the round trip too and the
// object-space origin stays on the side of the surface it was spawned to. Two parts, both in
// object space and taken to the world by |M| (M = worldFromObject):
//  - the round trip as it comes out at the hit: fl(M^-1 pWorld) - pObject. It holds the
//    rounding of M p and of M^-1, and the stored inverse's own disagreement with M: a rotation's
//    inverse is its transpose, exact only for an exactly orthogonal matrix, and a few ulps of
//    that are multiplied by the scale ratio under an anisotropic scale (1e-14 of the point at
//    ratios of 1000 with a tilt);
//  - three times the rounding of applying M^-1 to a point there,
//    gamma(4) (|M^-1| |pWorld| + |M^-1's translation|): once for the exact M^-1 pWorld against
//    the computed one, once for applying M^-1 to the nearby origin, and once for the origin's
//    own error bound (Ray::originError, Transform::applyInverseToRay), within which flat faces
//    count a point as on them (render/geometry.hpp): the origin must be clear of that too.
// Why |M| suffices: the origin is moved past the world box along the world normal
// n_w = M^-T n / |M^-T n|, which moves it along the object normal n by the box's extent there
// times |M^-T n|, and |M^-T n| . |M| b >= |M^T M^-T n| . b = |n| . b.
inline Vec3 objectRoundTripError(const Mat4& worldFromObject, const Mat4& objectFromWorld,
                                 const Point3& pWorld, const Point3& pObject) {
  const Point3 back(objectFromWorld * glm::dvec4(pWorld, 1.0));
  Vec3 objectBound;
  for (int row = 0; row < 3; ++row) {
    const double rounding = gamma(4) * (std::abs(objectFromWorld[0][row] * pWorld.x) +
                                        std::abs(objectFromWorld[1][row] * pWorld.y) +
                                        std::abs(objectFromWorld[2][row] * pWorld.z) +
                                        std::abs(objectFromWorld[3][row]));
    objectBound[row] = std::abs(back[row] - pObject[row]) + 3.0 * rounding;
  }
  Vec3 worldBound;
  for (int row = 0; row < 3; ++row) {
    worldBound[row] = std::abs(worldFromObject[0][row]) * objectBound.x +
                      std::abs(worldFromObject[1][row]) * objectBound.y +
                      std::abs(worldFromObject[2][row]) * objectBound.z;
  }
  return worldBound * (1.0 + gamma(4));  // the sums and products above, rounded up
}

// std::nextafter(x, infinity) and std::nextafter(x, -infinity), the same values (NaN stays
// NaN, an infinity towards itself stays, either zero steps to the smallest subnormal), inline:
// the library's call was one in a hundred of a render's cycles, three per spawned ray.
inline double nextUp(double x) {
  if (!(x < infinity)) return x;  // NaN, +infinity
  if (x == 0.0) return std::numeric_limits<double>::denorm_min();
  const auto bits = std::bit_cast<std::uint64_t>(x);
  return std::bit_cast<double>(x > 0.0 ? bits + 1 : bits - 1);
}
inline double nextDown(double x) { return -nextUp(-x); }

// The origin for a ray leaving the surface point p (error bound pError, unit normal n) in
// direction w: p pushed along n just past the error box, to the side w points into, then
// rounded one more ulp away from p so the addition itself cannot fall back inside.
inline Point3 offsetRayOrigin(const Point3& p, const Vec3& pError, const Vec3& n, const Vec3& w) {
  const double distance = glm::dot(glm::abs(n), pError);
  Vec3 offset = distance * n;
  if (glm::dot(w, n) < 0.0) offset = -offset;
  Point3 origin = p + offset;
  for (int axis = 0; axis < 3; ++axis) {
    if (offset[axis] > 0.0) origin[axis] = nextUp(origin[axis]);
    else if (offset[axis] < 0.0) origin[axis] = nextDown(origin[axis]);
  }
  return origin;
}

}  // namespace hillray
