#pragma once
// The one ray-box test of the acceleration structures: the object BVH (object_bvh.hpp) and the
// Boolean tree's solid boxes (render/csg.cpp) ask it whether a ray can meet what a box holds.
// It is conservative: it never says no for a box the ray meets, so a structure that skips what
// it rejects finds exactly what testing everything finds.
//
// The rule, per axis a, for the slab lower[a] <= x <= upper[a]:
// - A direction component of 0 (either sign): the ray is parallel to the slab. It is inside
//   for every t when lower <= origin <= upper (compared exactly: an origin in a slab's plane
//   is inside, a closed box), outside for every t otherwise. Nothing is divided, so no
//   0 * infinity (an origin in the slab's plane) can make a NaN.
// - A component whose reciprocal overflows (|d| below about 5.6e-309): the slab does not
//   clip the ray. (The ray is nearly parallel; its true entry t may still be finite, as when
//   the origin lies a subnormal distance outside the slab, so it is not rejected either.)
// - Otherwise t = (plane - origin) * (1 / d) for both planes, ordered by the sign of d. Each
//   carries at most gamma(3) relative error (the subtraction, the rounded reciprocal, the
//   product), so the near t is lowered and the far t raised by 2 gamma(3) of their own
//   magnitude (more than gamma(3) / (1 - gamma(3)), and the widening's own rounding is far
//   below the difference). An infinite plane (a half-space's box) gives an infinite t, which
//   the widening, a multiplication, keeps.
// The ray meets the box when the interval [tMin, tMax] clipped by the three slabs is not empty:
// near <= far, closed at both ends, so a ray touching an edge or a corner meets the box, and a
// hit whose computed t is a rounding away from the current best (two triangles at one edge,
// tMax lowered to the first) is not cut off.

#include "render/float_error.hpp"
#include "render/geometry.hpp"

#include <cmath>
#include <cstdint>

namespace hillray {

// A ray's reciprocal direction and slab cases, computed once per ray.
class RayBoxTest {
 public:
  explicit RayBoxTest(const Ray& ray) : origin_(ray.origin) {
    for (int a = 0; a < 3; ++a) {
      const double d = ray.direction[a];
      reciprocal_[a] = 1.0 / d;
      negative_[a] = d < 0.0;
      if (d == 0.0) {
        kind_[a] = SlabKind::parallel;
      } else if (!std::isfinite(reciprocal_[a])) {
        kind_[a] = SlabKind::unclipped;
      } else {
        kind_[a] = SlabKind::crossing;
      }
    }
  }

  // Does the ray meet the box for some t in [tMin, tMax]?
  bool meets(const Bounds3& box, double tMin, double tMax) const { return clip(box, tMin, tMax); }

  // Narrows [tMin, tMax] to (a conservative cover of) the part of it inside the box; returns
  // whether anything is left.
  bool clip(const Bounds3& box, double& tMin, double& tMax) const {
    for (int a = 0; a < 3; ++a) {
      switch (kind_[a]) {
        case SlabKind::crossing: {
          const double nearPlane = negative_[a] ? box.upper[a] : box.lower[a];
          const double farPlane = negative_[a] ? box.lower[a] : box.upper[a];
          double t0 = (nearPlane - origin_[a]) * reciprocal_[a];
          double t1 = (farPlane - origin_[a]) * reciprocal_[a];
          t0 *= t0 > 0.0 ? shrink : grow;
          t1 *= t1 > 0.0 ? grow : shrink;
          if (t0 > tMin) tMin = t0;
          if (t1 < tMax) tMax = t1;
          break;
        }
        case SlabKind::parallel:
          if (!(box.lower[a] <= origin_[a] && origin_[a] <= box.upper[a])) return false;
          break;
        case SlabKind::unclipped: break;
      }
    }
    return tMin <= tMax;
  }

  // Whether the ray runs towards -infinity along the axis (front-to-back child order).
  bool negative(int axis) const { return negative_[axis]; }

 private:
  enum class SlabKind : std::uint8_t { crossing, parallel, unclipped };
  static constexpr double grow = 1.0 + 2.0 * gamma(3);
  static constexpr double shrink = 1.0 - 2.0 * gamma(3);

  Point3 origin_;
  Vec3 reciprocal_;
  bool negative_[3];
  SlabKind kind_[3];
};

}  // namespace hillray
