#include "render/accel/ray_box.hpp"

#include "render/lane_vectors.hpp"

#include <immintrin.h>

#include <bit>

namespace hillray {

namespace {

// The lowest and highest t = (plane - o) * r * scale for any o in [oLow, oHigh] and r in
// [rLow, rHigh] (r of one sign, nothing NaN): the corners', each rounded operation being
// monotone in each operand.
__attribute__((target("avx"))) inline void tRange(__m256d plane, __m256d oLow, __m256d oHigh, __m256d rLow,
                                                 __m256d rHigh, __m256d scale, __m256d& lowest,
                                                 __m256d& highest) {
  const __m256d xLow = _mm256_sub_pd(plane, oHigh);
  const __m256d xHigh = _mm256_sub_pd(plane, oLow);
  const __m256d ll = _mm256_mul_pd(xLow, rLow), lh = _mm256_mul_pd(xLow, rHigh);
  const __m256d hl = _mm256_mul_pd(xHigh, rLow), hh = _mm256_mul_pd(xHigh, rHigh);
  lowest = _mm256_mul_pd(_mm256_min_pd(_mm256_min_pd(ll, lh), _mm256_min_pd(hl, hh)), scale);
  highest = _mm256_mul_pd(_mm256_max_pd(_mm256_max_pd(ll, lh), _mm256_max_pd(hl, hh)), scale);
}

// The ranges kept for the whole packet's test from the lanes' origins' range and the
// reciprocals of their directions' two ends, rA and rB in either order (lanes x, y, z, z).
// Bounded when nothing is NaN, every origin is finite and both ends' reciprocals are finite
// and nonzero (the rays share their signs, so every lane's then is).
struct RangeStores {
  double* originLow;
  double* originHigh;
  double* reciprocalLow;
  double* reciprocalHigh;
};
__attribute__((target("avx"))) inline void keepRanges(__m256d oLow, __m256d oHigh, __m256d rA, __m256d rB,
                                                     bool someNaN, const RangeStores& to, bool& bounded) {
  const __m256d rLow = _mm256_min_pd(rA, rB), rHigh = _mm256_max_pd(rA, rB);
  const __m256d magnitude = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffff));
  const __m256d inf = _mm256_set1_pd(infinity);
  const __m256d rMost = _mm256_max_pd(_mm256_and_pd(rLow, magnitude), _mm256_and_pd(rHigh, magnitude));
  const __m256d rLeast = _mm256_min_pd(_mm256_and_pd(rLow, magnitude), _mm256_and_pd(rHigh, magnitude));
  const __m256d oMost = _mm256_max_pd(_mm256_and_pd(oLow, magnitude), _mm256_and_pd(oHigh, magnitude));
  const __m256d finite = _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(oMost, inf, _CMP_LT_OQ),
                                                     _mm256_cmp_pd(rMost, inf, _CMP_LT_OQ)),
                                       _mm256_cmp_pd(rLeast, _mm256_setzero_pd(), _CMP_GT_OQ));
  _mm256_store_pd(to.originLow, oLow);
  _mm256_store_pd(to.originHigh, oHigh);
  _mm256_store_pd(to.reciprocalLow, rLow);
  _mm256_store_pd(to.reciprocalHigh, rHigh);
  bounded = !someNaN && _mm256_movemask_pd(finite) == 15;
}

// RayBoxTest::reciprocals four lanes at a time: 1 / d, NaN where d is nonzero (or NaN) and
// that is not below infinity in magnitude; _CMP_NEQ_UQ and _CMP_NLT_UQ are SSE2's cmpneq and
// cmpnlt, so each lane has RayBoxTest's bits.
__attribute__((target("avx"))) inline __m256d reciprocalsFour(__m256d d) {
  const __m256d r = _mm256_div_pd(_mm256_set1_pd(1.0), d);
  const __m256d magnitude = _mm256_andnot_pd(_mm256_set1_pd(-0.0), r);
  const __m256d overflow = _mm256_and_pd(_mm256_cmp_pd(d, _mm256_setzero_pd(), _CMP_NEQ_UQ),
                                         _mm256_cmp_pd(magnitude, _mm256_set1_pd(infinity), _CMP_NLT_UQ));
  return _mm256_or_pd(_mm256_andnot_pd(overflow, r),
                      _mm256_and_pd(overflow, _mm256_set1_pd(std::numeric_limits<double>::quiet_NaN())));
}

// The four lanes' masks (all ones where the lane is in), by the four bits.
alignas(32) constexpr std::uint64_t laneMasks[16][4] = {
    {0, 0, 0, 0}, {~0ull, 0, 0, 0}, {0, ~0ull, 0, 0}, {~0ull, ~0ull, 0, 0},
    {0, 0, ~0ull, 0}, {~0ull, 0, ~0ull, 0}, {0, ~0ull, ~0ull, 0}, {~0ull, ~0ull, ~0ull, 0},
    {0, 0, 0, ~0ull}, {~0ull, 0, 0, ~0ull}, {0, ~0ull, 0, ~0ull}, {~0ull, ~0ull, 0, ~0ull},
    {0, 0, ~0ull, ~0ull}, {~0ull, 0, ~0ull, ~0ull}, {0, ~0ull, ~0ull, ~0ull}, {~0ull, ~0ull, ~0ull, ~0ull}};

// The smallest and the largest of four lanes, in every lane.
__attribute__((target("avx"))) inline __m256d lowestOfFour(__m256d v) {
  const __m256d halves = _mm256_min_pd(v, _mm256_permute2f128_pd(v, v, 1));
  return _mm256_min_pd(halves, _mm256_permute_pd(halves, 0b0101));
}
__attribute__((target("avx"))) inline __m256d highestOfFour(__m256d v) {
  const __m256d halves = _mm256_max_pd(v, _mm256_permute2f128_pd(v, v, 1));
  return _mm256_max_pd(halves, _mm256_permute_pd(halves, 0b0101));
}

// in ? yes : no, lane by lane (in: all ones or all zeros).
__attribute__((target("avx"))) inline __m256d select(__m256d in, __m256d yes, __m256d no) {
  return _mm256_or_pd(_mm256_and_pd(in, yes), _mm256_andnot_pd(in, no));
}

// Lane 0 of v[0], lane 1 of v[1], lanes 2 and 3 of v[2]: an axis's values as x, y, z, z.
__attribute__((target("avx"))) inline __m256d xyzz(const __m256d (&v)[3]) {
  return _mm256_blend_pd(_mm256_blend_pd(v[0], v[1], 0b0010), v[2], 0b1100);
}

}  // namespace

// The ranges of the rays' origins and directions by axis, four doubles to a load (x, y, z and
// the next field, which takes part harmlessly: only lanes x, y, z are kept), and from them
// the ranges kept (keepRanges): the reciprocals' range is 1 / the directions' ends, the
// lanes' own values (IEEE division is monotone and correctly rounded).
__attribute__((target("avx"))) void RayPacketBoxTest::boundTheRays(const Ray* rays, int count) {
  __m256d oLow = _mm256_loadu_pd(&rays[0].origin.x), oHigh = oLow;
  __m256d dLow = _mm256_loadu_pd(&rays[0].direction.x), dHigh = dLow;
  __m256d unordered = _mm256_cmp_pd(oLow, dLow, _CMP_UNORD_Q);
  for (int i = 1; i < count; ++i) {
    const __m256d o = _mm256_loadu_pd(&rays[i].origin.x);
    const __m256d d = _mm256_loadu_pd(&rays[i].direction.x);
    oLow = _mm256_min_pd(oLow, o);
    oHigh = _mm256_max_pd(oHigh, o);
    dLow = _mm256_min_pd(dLow, d);
    dHigh = _mm256_max_pd(dHigh, d);
    unordered = _mm256_or_pd(unordered, _mm256_cmp_pd(o, d, _CMP_UNORD_Q));
  }
  // Lane 3 (the next field) dropped: x, y, z, z.
  const __m256d one = _mm256_set1_pd(1.0);
  keepRanges(_mm256_permute_pd(oLow, 0b0010), _mm256_permute_pd(oHigh, 0b0010),
             _mm256_div_pd(one, _mm256_permute_pd(dLow, 0b0010)), _mm256_div_pd(one, _mm256_permute_pd(dHigh, 0b0010)),
             (_mm256_movemask_pd(unordered) & 7) != 0,
             {originLow_, originHigh_, reciprocalLow_, reciprocalHigh_}, bounded_);
  for (int a = 0; a < 3; ++a) nearIsUpper_[a] = negative_[a] ? ~std::uint64_t(0) : 0;
  nearIsUpper_[3] = nearIsUpper_[2];
}

// The whole packet's answer from its lanes' ranges (ray_box.hpp, meets): C > D, no lane
// meets the box; B <= A, every lane with tMax[i] >= B does; a lane with tMax[i] < C (or NaN)
// does not; the rest are left to their own tests.
__attribute__((target("avx"))) RayPacketBoxTest::WholePacketVerdict RayPacketBoxTest::wholePacketVerdict(
    const Bounds3& box, const double* tMax, std::uint32_t active) const {
  if (!bounded_) return {0, active};
  // The box's planes in lanes x, y, z, z, the near ones picked by the packet's signs.
  const __m256d lower = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(&box.lower.x)),
                                             _mm_loaddup_pd(&box.lower.z), 1);
  const __m256d upper = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(&box.upper.x)),
                                             _mm_loaddup_pd(&box.upper.z), 1);
  const __m256d pickUpper = _mm256_load_pd(reinterpret_cast<const double*>(nearIsUpper_));
  const __m256d nearPlane = _mm256_or_pd(_mm256_and_pd(pickUpper, upper), _mm256_andnot_pd(pickUpper, lower));
  const __m256d farPlane = _mm256_or_pd(_mm256_and_pd(pickUpper, lower), _mm256_andnot_pd(pickUpper, upper));
  // A NaN plane (no box the scene makes) would make the ranges' ends NaN: lane by lane.
  if (_mm256_movemask_pd(_mm256_cmp_pd(lower, upper, _CMP_UNORD_Q)) != 0) return {0, active};
  const __m256d oLow = _mm256_load_pd(originLow_);
  const __m256d oHigh = _mm256_load_pd(originHigh_);
  const __m256d rLow = _mm256_load_pd(reciprocalLow_);
  const __m256d rHigh = _mm256_load_pd(reciprocalHigh_);
  __m256d nearLowest, nearHighest, farLowest, farHighest;
  tRange(nearPlane, oLow, oHigh, rLow, rHigh, _mm256_set1_pd(RayBoxTest::shrink), nearLowest, nearHighest);
  tRange(farPlane, oLow, oHigh, rLow, rHigh, _mm256_set1_pd(RayBoxTest::grow), farLowest, farHighest);
  // Over the axes (lanes x, y, z, z): C and B from the near planes, D and A from the far.
  const __m256d nearPairs = _mm256_max_pd(_mm256_unpacklo_pd(nearLowest, nearHighest),
                                          _mm256_unpackhi_pd(nearLowest, nearHighest));
  const __m128d cb = _mm_max_pd(_mm_max_pd(_mm256_castpd256_pd128(nearPairs), _mm256_extractf128_pd(nearPairs, 1)),
                                _mm_setzero_pd());
  const __m256d farPairs = _mm256_min_pd(_mm256_unpacklo_pd(farHighest, farLowest),
                                         _mm256_unpackhi_pd(farHighest, farLowest));
  const __m128d da = _mm_min_pd(_mm256_castpd256_pd128(farPairs), _mm256_extractf128_pd(farPairs, 1));
  const double lowestEntry = _mm_cvtsd_f64(cb), highestEntry = _mm_cvtsd_f64(_mm_unpackhi_pd(cb, cb));
  const double highestExit = _mm_cvtsd_f64(da), lowestExit = _mm_cvtsd_f64(_mm_unpackhi_pd(da, da));
  if (lowestEntry > highestExit) return {0, 0};  // C > D
  const __m256d lowerEnd = _mm256_set1_pd(lowestEntry);
  const __m256d upperEnd = _mm256_set1_pd(highestEntry);
  // Over all `capacity` entries of tMax (those past count are dropped by the masks).
  std::uint32_t reach = 0;   // lanes whose tMax is not below C (nor NaN)
  std::uint32_t beyond = 0;  // lanes whose tMax is not below B
  for (int i = 0; i < capacity; i += 4) {
    const __m256d limit = _mm256_loadu_pd(tMax + i);
    reach |= std::uint32_t(_mm256_movemask_pd(_mm256_cmp_pd(limit, lowerEnd, _CMP_GE_OQ))) << i;
    beyond |= std::uint32_t(_mm256_movemask_pd(_mm256_cmp_pd(limit, upperEnd, _CMP_GE_OQ))) << i;
  }
  const std::uint32_t lanes = (1u << count_) - 1u;
  const std::uint32_t met = highestEntry <= lowestExit ? active & beyond & lanes : 0;  // B <= A
  return {met, active & lanes & reach & ~met};
}

// RayPacketBoxTest::meets four rays to an AVX register: the SSE2 form's operations, in its
// order, on the same doubles (the target attribute enables AVX for this function only, not
// FMA, so nothing is contracted); _mm256_max_pd and _mm256_min_pd return their second operand
// when either is NaN, as _mm_max_pd and _mm_min_pd do, and _CMP_LE_OS is _mm_cmple_pd's
// ordered comparison. Called only where RayPacketBoxTest::fourWide() found AVX. A bounded
// packet is first tested whole (wholePacketVerdict), and only its undecided lanes ray by ray.
__attribute__((target("avx"))) std::uint32_t RayPacketBoxTest::meetsFourAtATime(
    const Bounds3& box, const double* tMax, std::uint32_t active) const {
  const WholePacketVerdict whole = wholePacketVerdict(box, tMax, active);
  const std::uint32_t ask = whole.undecided;
  if (ask == 0) return whole.met;
  needReciprocals(ask);
  __m256d nearPlanes[3], farPlanes[3];
  for (int a = 0; a < 3; ++a) {
    nearPlanes[a] = _mm256_set1_pd(negative_[a] ? box.upper[a] : box.lower[a]);
    farPlanes[a] = _mm256_set1_pd(negative_[a] ? box.lower[a] : box.upper[a]);
  }
  const __m256d shrink = _mm256_set1_pd(RayBoxTest::shrink);
  const __m256d grow = _mm256_set1_pd(RayBoxTest::grow);
  std::uint32_t met = 0;
  for (int i = 0; i < count_; i += 4) {
    if (((ask >> i) & 15u) == 0) continue;  // no ray of the four asks
    __m256d lo = _mm256_setzero_pd();
    __m256d hi = _mm256_loadu_pd(tMax + i);
    for (int a = 0; a < 3; ++a) {
      const __m256d o = _mm256_load_pd(&origin_[a][i]);
      const __m256d r = _mm256_load_pd(&reciprocal_[a][i]);
      const __m256d t0 = _mm256_mul_pd(_mm256_mul_pd(_mm256_sub_pd(nearPlanes[a], o), r), shrink);
      const __m256d t1 = _mm256_mul_pd(_mm256_mul_pd(_mm256_sub_pd(farPlanes[a], o), r), grow);
      lo = _mm256_max_pd(t0, lo);  // t0 > lo ? t0 : lo
      hi = _mm256_min_pd(t1, hi);  // t1 < hi ? t1 : hi
    }
    met |= std::uint32_t(_mm256_movemask_pd(_mm256_cmp_pd(lo, hi, _CMP_LE_OS))) << i;
  }
  return (met & ask) | whole.met;
}

void RayPacketBoxTest::agreeOnSigns(const unsigned (&signs)[3], std::uint32_t rays) {
  const int first = std::countr_zero(rays);
  unsigned agree = 0;  // axes on which every lane of `rays` has the first one's sign
  for (int axis = 0; axis < 3; ++axis) {
    const unsigned asked = signs[axis] & rays;
    negative_[axis] = ((asked >> first) & 1u) != 0;
    agree += (asked == 0 || asked == rays) ? 1u : 0u;
  }
  sameSigns_ = agree == 3;
}

RayPacketBoxTest::RayPacketBoxTest(const LaneVectors& origins, const LaneVectors& directions, int count,
                                   std::uint32_t rays)
    : count_(count), fourWide_(fourWide()) {
  if (fourWide_) {
    layLanesFourAtATime(origins, directions, rays);
    return;
  }
  const int filled = filledLanes(count);
  const double* const from[3] = {origins.x, origins.y, origins.z};
  const double* const along[3] = {directions.x, directions.y, directions.z};
  unsigned signs[3] = {};
  for (int axis = 0; axis < 3; ++axis) {
    for (int i = 0; i < filled; i += 2) {
      _mm_store_pd(&origin_[axis][i], _mm_load_pd(from[axis] + i));
      const __m128d r = RayBoxTest::reciprocals(_mm_load_pd(along[axis] + i));
      _mm_store_pd(&reciprocal_[axis][i], r);
      signs[axis] |= unsigned(_mm_movemask_pd(r)) << i;
    }
  }
  agreeOnSigns(signs, rays);
}

// The lanes by axis, four to a register, in one pass: the origins copied, the signs of the
// directions, and the ranges of the origins and directions of the lanes of `rays` (the
// others' entries replaced by infinities of the side that leaves a range as it is); then the
// reciprocals of the directions' ends, keepRanges' as in boundTheRays.
//
// Where that bounds the packet (the lanes of `rays` share the directions' signs, nothing is
// NaN, every origin finite and both ends' reciprocals finite and nonzero), every lane of
// `rays` has a finite nonzero direction whose reciprocal is not made NaN, so the reciprocal's
// sign is the direction's (sameSigns() and negative() as from the reciprocals), and each
// lane's reciprocal, the correctly rounded 1 / d, lies between the ends' (monotone in d on
// either side of 0), which are lanes' own reciprocals: the ranges are those of the lanes'
// reciprocals. The lanes' reciprocals are then left to needReciprocals.
//
// Otherwise the packet is not bounded either way (a lane's reciprocal made NaN for an
// overflow is an end's infinite reciprocal here; directions whose signs part have reciprocals
// whose signs part, but where a reciprocal is made NaN, which leaves the packet unbounded
// anyway): every reciprocal is divided now, and the signs are taken from them.
__attribute__((target("avx"))) void RayPacketBoxTest::layLanesFourAtATime(const LaneVectors& origins,
                                                                          const LaneVectors& directions,
                                                                          std::uint32_t rays) {
  const int filled = filledLanes(count_);
  const double* const from[3] = {origins.x, origins.y, origins.z};
  const double* const along[3] = {directions.x, directions.y, directions.z};
  const __m256d inf = _mm256_set1_pd(infinity), minusInf = _mm256_set1_pd(-infinity);
  unsigned signs[3] = {};
  __m256d oLow[3], oHigh[3], dLow[3], dHigh[3];
  __m256d unordered = _mm256_setzero_pd();
  for (int axis = 0; axis < 3; ++axis) {
    __m256d lowestO = inf, highestO = minusInf, lowestD = inf, highestD = minusInf;
    for (int i = 0; i < filled; i += 4) {
      const __m256d o = _mm256_load_pd(from[axis] + i);
      const __m256d d = _mm256_load_pd(along[axis] + i);
      _mm256_store_pd(&origin_[axis][i], o);
      signs[axis] |= unsigned(_mm256_movemask_pd(d)) << i;
      const __m256d in = _mm256_load_pd(reinterpret_cast<const double*>(laneMasks[(rays >> i) & 15u]));
      lowestO = _mm256_min_pd(lowestO, select(in, o, inf));
      highestO = _mm256_max_pd(highestO, select(in, o, minusInf));
      lowestD = _mm256_min_pd(lowestD, select(in, d, inf));
      highestD = _mm256_max_pd(highestD, select(in, d, minusInf));
      unordered = _mm256_or_pd(unordered, _mm256_and_pd(in, _mm256_cmp_pd(o, d, _CMP_UNORD_Q)));
    }
    // The axis's ends in every lane.
    oLow[axis] = lowestOfFour(lowestO);
    oHigh[axis] = highestOfFour(highestO);
    dLow[axis] = lowestOfFour(lowestD);
    dHigh[axis] = highestOfFour(highestD);
  }
  agreeOnSigns(signs, rays);
  if (sameSigns_) {
    const __m256d one = _mm256_set1_pd(1.0);
    keepRanges(xyzz(oLow), xyzz(oHigh), _mm256_div_pd(one, xyzz(dLow)), _mm256_div_pd(one, xyzz(dHigh)),
               _mm256_movemask_pd(unordered) != 0, {originLow_, originHigh_, reciprocalLow_, reciprocalHigh_},
               bounded_);
  }
  if (bounded_) {
    for (int a = 0; a < 3; ++a) {
      directionRows_[a] = along[a];
      nearIsUpper_[a] = negative_[a] ? ~std::uint64_t(0) : 0;
    }
    nearIsUpper_[3] = nearIsUpper_[2];
    reciprocalsMade_ = 0;
    return;
  }
  unsigned reciprocalSigns[3] = {};
  for (int axis = 0; axis < 3; ++axis) {
    for (int i = 0; i < filled; i += 4) {
      const __m256d r = reciprocalsFour(_mm256_load_pd(along[axis] + i));
      _mm256_store_pd(&reciprocal_[axis][i], r);
      reciprocalSigns[axis] |= unsigned(_mm256_movemask_pd(r)) << i;
    }
  }
  agreeOnSigns(reciprocalSigns, rays);
}

__attribute__((target("avx"))) void RayPacketBoxTest::makeReciprocals(std::uint32_t groups) const {
  for (int i = 0; i < filledLanes(count_); i += 4) {
    if (((groups >> i) & 1u) == 0) continue;
    for (int axis = 0; axis < 3; ++axis)
      _mm256_store_pd(&reciprocal_[axis][i], reciprocalsFour(_mm256_load_pd(directionRows_[axis] + i)));
  }
  reciprocalsMade_ |= groups;
}

}  // namespace hillray
