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
struct Ray {
  Point3 origin{0.0};
  Vec3 direction{0.0, 0.0, 1.0};

  Point3 at(double t) const { return origin + t * direction; }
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
