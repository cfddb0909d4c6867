#pragma once
// The one ray-box test of the acceleration structures: the object BVH (object_bvh.hpp) and the
// Boolean tree's solid boxes (render/csg.cpp) ask it whether a ray can meet what a box holds.
// It is conservative: it never says no for a box the ray meets, so a structure that skips what
// it rejects finds exactly what testing everything finds.
//
// The rule, per axis a, for the slab lower[a] <= x <= upper[a], with r = 1 / d[a]:
// - t = (plane - origin) * r for both planes, the near plane chosen by the sign of r (not of
//   d: 1 / -0 = -infinity, so a direction component of -0 is handled as the -infinity it
//   gives). Each carries at most gamma(3) relative error (the subtraction, the rounded
//   reciprocal, the product), so the near t is scaled by 1 - 2 gamma(3) and the far t by
//   1 + 2 gamma(3): more than gamma(3) / (1 - gamma(3)), and the scaling's own rounding is far
//   below the difference. (The scaling widens a positive near t down and a non-negative far t
//   up; a negative near t never clips, as tMin >= 0, and a negative far t is a box behind the
//   origin whatever its rounding, the sign of a product being exact.)
// - A direction component of 0 gives r = +-infinity: the ray is parallel to the slab. An
//   origin inside the slab gives -infinity and +infinity (no clipping), one outside it gives
//   two infinities of one sign (a near t of +infinity or a far t of -infinity: the interval
//   is empty, unless tMax is infinite and no other axis bounds it, a conservative yes), and
//   one exactly in a slab's plane gives
//   0 * infinity = NaN, which the comparisons below ignore: no clipping, so the closed box
//   holds a ray running in its face.
// - A nonzero component whose reciprocal overflows (|d| below about 5.6e-309) is given r = NaN:
//   the slab does not clip the ray at all. (The ray is nearly parallel; its true entry t may
//   still be finite, as when the origin lies a subnormal distance outside the slab, so an
//   infinity would wrongly reject it.)
// - An infinite plane (a half-space's box) gives an infinite t, which the scaling keeps.
// The interval [tMin, tMax] (tMin >= 0) is clipped by the three slabs with comparisons that
// keep the bound when t is NaN; the ray meets the box when near <= far, closed at both ends,
// so a ray touching an edge or a corner meets the box, and a hit whose computed t is a
// rounding away from the current best (two triangles at one edge, tMax lowered to the first)
// is not cut off.

#include "render/float_error.hpp"
#include "render/geometry.hpp"

#include <cmath>
#include <limits>

namespace hillray {

// A ray's reciprocal direction, computed once per ray.
class RayBoxTest {
 public:
  explicit RayBoxTest(const Ray& ray) : origin_(ray.origin) {
    for (int a = 0; a < 3; ++a) {
      const double d = ray.direction[a];
      double r = 1.0 / d;
      if (d != 0.0 && !std::isfinite(r)) r = std::numeric_limits<double>::quiet_NaN();
      reciprocal_[a] = r;
      negative_[a] = std::signbit(r);
    }
  }

  // Does the ray meet the box for some t in [tMin, tMax]? (tMin >= 0)
  bool meets(const Bounds3& box, double tMin, double tMax) const { return clip(box, tMin, tMax); }

  // Narrows [tMin, tMax] (tMin >= 0) to a conservative cover of the part of it inside the
  // box; returns whether anything is left.
  bool clip(const Bounds3& box, double& tMin, double& tMax) const {
    for (int a = 0; a < 3; ++a) {
      const double nearPlane = negative_[a] ? box.upper[a] : box.lower[a];
      const double farPlane = negative_[a] ? box.lower[a] : box.upper[a];
      const double t0 = (nearPlane - origin_[a]) * reciprocal_[a] * shrink;
      const double t1 = (farPlane - origin_[a]) * reciprocal_[a] * grow;
      tMin = t0 > tMin ? t0 : tMin;  // a NaN t keeps the bound
      tMax = t1 < tMax ? t1 : tMax;
    }
    return tMin <= tMax;
  }

  // Whether the ray runs towards -infinity along the axis (front-to-back child order).
  bool negative(int axis) const { return negative_[axis]; }

 private:
  static constexpr double grow = 1.0 + 2.0 * gamma(3);
  static constexpr double shrink = 1.0 - 2.0 * gamma(3);

  Point3 origin_;
  Vec3 reciprocal_;
  bool negative_[3];
};

}  // namespace hillray
