#pragma once
// Basic geometric vocabulary shared by the whole tracer: points, vectors, rays, bounds.
// Double precision throughout: POV-Ray traces in double, and scenes span 1e-4 to 1e6.

#include <glm/glm.hpp>

#include <algorithm>
#include <limits>

namespace hillray {

using Vec3 = glm::dvec3;
using Point3 = glm::dvec3;
using Mat4 = glm::dmat4;

inline constexpr double infinity = std::numeric_limits<double>::infinity();

// A ray origin + t * direction. The direction need not be unit length: object-space rays keep
// the world ray's parameter t, so their directions are scaled by the inverse transform.
//
// originError and directionError bound the rounding error of each coordinate of origin and
// direction that the ray's own meaning does not include: zero for a world ray (a camera or a
// spawned ray is exactly the ray it is); for an object-space ray, what taking the world ray
// through the stored inverse transform rounded (Transform::applyInverseToRay). A point at t >= 0
// is then known to within errorAt(t) per coordinate. Flat faces treat points within that bound
// of their plane or edge as on it, so that two solids sharing a face, each seeing the world ray
// through its own transform, overlap by their bounds instead of leaving a gap a ray running
// along the seam can slip through (docs/robustness.md).
struct Ray {
  Point3 origin{0.0};
  Vec3 direction{0.0, 0.0, 1.0};
  Vec3 originError{0.0};
  Vec3 directionError{0.0};

  Point3 at(double t) const { return origin + t * direction; }
  Vec3 errorAt(double t) const { return originError + t * directionError; }
};

// An axis-aligned box; empty when lower > upper on any axis.
struct Bounds3 {
  Point3 lower{infinity};
  Point3 upper{-infinity};

  bool empty() const { return lower.x > upper.x || lower.y > upper.y || lower.z > upper.z; }
  void include(const Point3& p) {
    lower = glm::min(lower, p);
    upper = glm::max(upper, p);
  }
  void include(const Bounds3& b) {
    lower = glm::min(lower, b.lower);
    upper = glm::max(upper, b.upper);
  }
  Point3 centre() const { return 0.5 * (lower + upper); }
};

}  // namespace hillray
