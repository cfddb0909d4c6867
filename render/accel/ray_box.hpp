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

#include "render/cpu_features.hpp"
#include "render/float_error.hpp"
#include "render/geometry.hpp"

#include <emmintrin.h>  // SSE2: part of every x86-64

#include <cmath>
#include <cstdint>
#include <limits>

namespace hillray {

struct LaneVectors;  // render/lane_vectors.hpp

// A ray's reciprocal direction, computed once per ray.
class RayBoxTest {
 public:
  RayBoxTest() = default;  // to be assigned: a packet's array of them (RayPacketBoxTest)
  explicit RayBoxTest(const Ray& ray) : origin_(ray.origin) {
    for (int a = 0; a < 3; ++a) {
      const double d = ray.direction[a];
      double r = 1.0 / d;
      if (d != 0.0 && !std::isfinite(r)) r = std::numeric_limits<double>::quiet_NaN();
      setReciprocal(a, r);
    }
  }

  // The reciprocals of two direction components as the constructor makes each: 1 / d, and
  // NaN where d is nonzero and that is not finite. SSE2's division is IEEE's correctly
  // rounded one, so each has the constructor's bits (RayPacketBoxTest makes its lanes with
  // it: the three divisions a ray were a third of a shadow feeler's walk through a small
  // scene).
  static __m128d reciprocals(__m128d d) {
    const __m128d r = _mm_div_pd(_mm_set1_pd(1.0), d);
    // d != 0 (true for NaN) and r not below infinity in magnitude (infinite or NaN).
    const __m128d magnitude = _mm_andnot_pd(_mm_set1_pd(-0.0), r);
    const __m128d overflow = _mm_and_pd(_mm_cmpneq_pd(d, _mm_setzero_pd()),
                                        _mm_cmpnlt_pd(magnitude, _mm_set1_pd(infinity)));
    return _mm_or_pd(_mm_andnot_pd(overflow, r),
                     _mm_and_pd(overflow, _mm_set1_pd(std::numeric_limits<double>::quiet_NaN())));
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

  const Point3& origin() const { return origin_; }
  const Vec3& reciprocal() const { return reciprocal_; }

  static constexpr double grow = 1.0 + 2.0 * gamma(3);
  static constexpr double shrink = 1.0 - 2.0 * gamma(3);

 private:
  friend class RayPacketBoxTest;
  RayBoxTest(const Point3& origin, const Vec3& reciprocal) : origin_(origin) {
    for (int a = 0; a < 3; ++a) setReciprocal(a, reciprocal[a]);
  }

  void setReciprocal(int axis, double r) {
    reciprocal_[axis] = r;
    negative_[axis] = std::signbit(r);
  }

  Point3 origin_{0.0};
  Vec3 reciprocal_{0.0};
  bool negative_[3] = {};
};

// The same test for a packet of up to `capacity` rays at once, four rays to an AVX register
// where the processor has AVX (ray_box.cpp), two to an SSE2 register otherwise: for each ray,
// bit for bit the answer of its RayBoxTest::meets(box, 0, tMax) (the same operations in the
// same order on the same doubles; SSE2's and AVX's max and min return their second operand
// when either is NaN, which is the scalar test's "a NaN t keeps the bound"). The
// rays must agree on the sign of each reciprocal direction component (sameSigns), so one
// front-to-back order serves them all.
class RayPacketBoxTest {
 public:
  static constexpr int capacity = 16;

  // Straight from the rays (count in 1..capacity), their reciprocals worked out as
  // RayBoxTest's, two rays to a division, into the lanes (those past count copy ray 0): the
  // same lanes as from the rays' own tests, without making those. Whether the rays share
  // their signs is then sameSigns().
  RayPacketBoxTest(const Ray* rays, int count) : count_(count), fourWide_(fourWide()) {
    const int filled = (count + 3) & ~3;  // what meets() reads
    for (int i = 0; i < filled; i += 2) {
      const Ray& a = rays[i < count ? i : 0];
      const Ray& b = rays[i + 1 < count ? i + 1 : 0];
      for (int axis = 0; axis < 3; ++axis) {
        const __m128d d = _mm_set_pd(b.direction[axis], a.direction[axis]);
        _mm_store_pd(&reciprocal_[axis][i], RayBoxTest::reciprocals(d));
        origin_[axis][i] = a.origin[axis];
        origin_[axis][i + 1] = b.origin[axis];
      }
    }
    unsigned agree = 0;  // axes on which every ray's sign is ray 0's
    const unsigned all = (1u << filled) - 1u;
    for (int axis = 0; axis < 3; ++axis) {
      unsigned signs = 0;
      for (int i = 0; i < filled; i += 2)
        signs |= unsigned(_mm_movemask_pd(_mm_load_pd(&reciprocal_[axis][i]))) << i;
      negative_[axis] = (signs & 1u) != 0;
      agree += (signs == 0 || signs == all) ? 1u : 0u;
    }
    sameSigns_ = agree == 3;
    if (sameSigns_ && fourWide_) boundTheRays(rays, count);
  }

  // Straight from rays laid out by coordinate (render/lane_vectors.hpp, a packet's shadow
  // feelers as its shading makes them): lane i is the ray from origins[i] along
  // directions[i], for i below count (in 1..capacity); the lanes below filledLanes(count)
  // must be set (to any values). The packet is asked about the lanes of `rays` alone (at
  // least one, bits below count): their reciprocals and origins are the ones the
  // constructor from Rays makes for them (the other lanes' are made too, and never asked
  // about), and sameSigns(), negative() and the whole packet's ranges are those of the lanes
  // of `rays` (negative(): the lowest one's), as from an array of just those rays. Four
  // lanes to an AVX register where the processor has AVX, two otherwise (ray_box.cpp).
  //
  // With AVX, a packet the whole test can bound (below, meets) leaves its lanes' reciprocals
  // to be divided where a lane's own test first needs them (a group of four lanes at a time,
  // from `directions`, which must then outlive the packet): the whole test decides nearly
  // every box of a packet of camera rays or of feelers towards one light, and needs only the
  // reciprocals of the directions' two ends per axis, so most packets divide 2 registers
  // instead of 12. The reciprocals made later are the ones made now would be, bit for bit.
  RayPacketBoxTest(const LaneVectors& origins, const LaneVectors& directions, int count, std::uint32_t rays);

  // From the rays' own tests (count in 1..capacity); lanes past count copy ray 0.
  RayPacketBoxTest(const RayBoxTest* rays, int count) : count_(count), fourWide_(fourWide()) {
    for (int i = 0; i < capacity; ++i) {
      const RayBoxTest& ray = rays[i < count ? i : 0];
      for (int a = 0; a < 3; ++a) {
        origin_[a][i] = ray.origin()[a];
        reciprocal_[a][i] = ray.reciprocal()[a];
      }
    }
    for (int a = 0; a < 3; ++a) negative_[a] = rays[0].negative(a);
  }

  // Whether every ray runs the same way along each axis as ray 0.
  static bool sameSigns(const RayBoxTest* rays, int count) {
    for (int i = 1; i < count; ++i)
      for (int a = 0; a < 3; ++a)
        if (rays[i].negative(a) != rays[0].negative(a)) return false;
    return true;
  }

  // The rays of `active` (bit i: ray i) that meet the box for some t in [0, tMax[i]];
  // tMax has `capacity` entries (those past count are ignored).
  //
  // With AVX, a packet made from rays whose origins and reciprocals are all finite (and the
  // reciprocals nonzero: no ray parallel to a slab or nearly so) is first tested as a whole,
  // from the ranges of its lanes' origins and reciprocals (boundTheRays, in the constructor):
  // every lane's t for a plane, (plane - o) * r * scale, lies between the values the ranges'
  // corners give, since
  // each rounded operation is monotone in each operand (the reciprocals of one sign, no NaN
  // anywhere). So C <= each lane's lower end <= B and each lane's upper end lies in
  // [min(tMax[i], A), D], with C, B the largest of 0 and the near planes' lowest and highest
  // t, A, D the smallest of the far planes' lowest and highest t. C > D: no lane meets the
  // box; B <= A: every lane with tMax[i] >= B meets it; tMax[i] < C (or NaN): that lane
  // misses it. Only the lanes left undecided are tested one by one, so each lane's answer is
  // still its own test's bit (a packet of camera rays from one eye or of feelers towards one
  // light mostly meets a node's box whole or misses it whole).
  std::uint32_t meets(const Bounds3& box, const double* tMax, std::uint32_t active) const {
    if (fourWide_) return meetsFourAtATime(box, tMax, active);
    std::uint32_t met = 0;
    __m128d nearPlanes[3], farPlanes[3];
    for (int a = 0; a < 3; ++a) {
      nearPlanes[a] = _mm_set1_pd(negative_[a] ? box.upper[a] : box.lower[a]);
      farPlanes[a] = _mm_set1_pd(negative_[a] ? box.lower[a] : box.upper[a]);
    }
    for (int i = 0; i < count_; i += 2) {
      if (((active >> i) & 3u) == 0) continue;  // neither ray asks
      __m128d lo = _mm_setzero_pd();
      __m128d hi = _mm_loadu_pd(tMax + i);
      for (int a = 0; a < 3; ++a) {
        const __m128d nearPlane = nearPlanes[a];
        const __m128d farPlane = farPlanes[a];
        const __m128d o = _mm_load_pd(&origin_[a][i]);
        const __m128d r = _mm_load_pd(&reciprocal_[a][i]);
        const __m128d t0 = _mm_mul_pd(_mm_mul_pd(_mm_sub_pd(nearPlane, o), r), _mm_set1_pd(RayBoxTest::shrink));
        const __m128d t1 = _mm_mul_pd(_mm_mul_pd(_mm_sub_pd(farPlane, o), r), _mm_set1_pd(RayBoxTest::grow));
        lo = _mm_max_pd(t0, lo);  // t0 > lo ? t0 : lo
        hi = _mm_min_pd(t1, hi);  // t1 < hi ? t1 : hi
      }
      met |= std::uint32_t(_mm_movemask_pd(_mm_cmple_pd(lo, hi))) << i;
    }
    return met & active;
  }

  bool negative(int axis) const { return negative_[axis]; }
  int count() const { return count_; }
  // Made from rays: whether they agree on the sign of each reciprocal component (as the
  // static sameSigns of their tests).
  bool sameSigns() const { return sameSigns_; }
  // Ray i's own test, as RayBoxTest(ray i) makes it.
  RayBoxTest lane(int i) const {
    needReciprocals(1u << i);
    return RayBoxTest(Point3(origin_[0][i], origin_[1][i], origin_[2][i]),
                      Vec3(reciprocal_[0][i], reciprocal_[1][i], reciprocal_[2][i]));
  }

  // What the test of the whole packet decides (meets): the lanes of `active` known to meet
  // the box, and those left to their own tests; the other lanes of `active` miss it. Without
  // bounds (no AVX, or a lane not finite) nothing is decided: {0, active}. For tests, and
  // meetsFourAtATime's first step.
  struct WholePacketVerdict {
    std::uint32_t met;
    std::uint32_t undecided;
  };
  WholePacketVerdict wholePacketVerdict(const Bounds3& box, const double* tMax, std::uint32_t active) const;

  // Whether this processor runs AVX, with which meets() tests four rays to a register
  // (ray_box.cpp: the same operations in the same order, AVX's maximum, minimum and ordered
  // comparison treating NaN as SSE2's do; no fused multiply-add). Checked once.
  static bool fourWide() { return processorHasAvx(); }
  // meets() as if fourWide() were false: for tests.
  std::uint32_t meetsTwoAtATime(const Bounds3& box, const double* tMax, std::uint32_t active) const {
    needReciprocals(~0u);
    RayPacketBoxTest narrow = *this;
    narrow.fourWide_ = false;
    return narrow.meets(box, tMax, active);
  }

 private:
  std::uint32_t meetsFourAtATime(const Bounds3& box, const double* tMax, std::uint32_t active) const;
  // Sets the ranges below and bounded_ from the rays (AVX, straight from their origins and
  // directions: a lane's reciprocal is the correctly rounded 1 / d, monotone in d on either
  // side of 0, so the reciprocals' range is that of the directions' ends). The rays agree on
  // their signs.
  void boundTheRays(const Ray* rays, int count);
  // The lanes constructor's work where fourWide_: the origins, the signs, the ranges of the
  // lanes of `rays` by axis, and the reciprocals (left to needReciprocals where the ranges
  // bound the packet; four to a division now otherwise).
  void layLanesFourAtATime(const LaneVectors& origins, const LaneVectors& directions, std::uint32_t rays);
  // Makes the reciprocals of the groups of four lanes that hold a lane of `lanes`, where they
  // are not made yet (the lanes constructor's bounded packets leave them, layLanesFourAtATime).
  // A const packet changes here: one packet is one thread's (made on its stack by the walk
  // that asks it), never shared.
  void needReciprocals(std::uint32_t lanes) const {
    std::uint32_t groups = lanes | (lanes >> 1);
    groups |= groups >> 2;
    groups = (groups & 0x11111111u) * 15u;  // every lane of a group that holds one of `lanes`
    if ((groups & ~reciprocalsMade_) != 0) makeReciprocals(groups & ~reciprocalsMade_);
  }
  // The reciprocals of the groups of four lanes of `groups` (whole groups, below
  // filledLanes(count_)) from directionRows_, as layLanesFourAtATime would have made them.
  void makeReciprocals(std::uint32_t groups) const;
  // Sets sameSigns_ and negative_ from the sign bits of the reciprocals (bit i of signs[axis]:
  // lane i's), as seen by the lanes of `rays`.
  void agreeOnSigns(const unsigned (&signs)[3], std::uint32_t rays);
  int count_;
  bool fourWide_;
  bool sameSigns_ = true;
  // The ranges of the lanes' origins and reciprocals per axis, lanes x, y, z, z (one AVX
  // register), and which plane is the near one (all ones: the upper), set where bounded_: no
  // lane NaN, every origin finite, every reciprocal finite and nonzero (meets).
  bool bounded_ = false;
  alignas(32) std::uint64_t nearIsUpper_[4];
  alignas(32) double originLow_[4];
  alignas(32) double originHigh_[4];
  alignas(32) double reciprocalLow_[4];
  alignas(32) double reciprocalHigh_[4];
  alignas(32) double origin_[3][capacity];
  // Set for the lanes of reciprocalsMade_ (a bit per lane, whole groups of four) alone.
  alignas(32) mutable double reciprocal_[3][capacity];
  mutable std::uint32_t reciprocalsMade_ = ~0u;
  // Where a bounded packet from lanes reads its directions for the reciprocals it makes
  // later (the caller's rows); null otherwise.
  const double* directionRows_[3] = {};
  bool negative_[3];
};

}  // namespace hillray
