#pragma once
// Four object-space rays of a packet side by side, one AVX register per coordinate, for the
// shapes whose packet entries test four rays at once (the cube). A packet's
// rays come as an array of Rays (AoS) with a mask of the lanes to test; the lanes asked for
// are taken four at a time in order (FourLaneGroups), and each four's coordinates are read
// and paired into registers (gather).
//
// Bit for bit: a shape's four-wide test does its scalar test's operations, in its order, on
// the same doubles, so every lane's answer is the scalar one. AVX is enabled for the
// functions marked AVX_LANES alone, not FMA, so nothing is contracted; comparisons are the
// ordered ones scalar C++ makes (false for a NaN, `!=` aside), and the helpers below spell
// out the ternaries they stand for. These functions are only called where fourWide() found
// AVX (elsewhere a shape's packet entry is its ray-by-ray loop).

#include "render/cpu_features.hpp"
#include "render/geometry.hpp"
#include "render/shapes/shape_hit_store.hpp"

#include <immintrin.h>

#include <bit>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#define HILLRAY_AVX_LANES __attribute__((target("avx"), always_inline)) inline

namespace hillray::avxLanes {

// Whether this processor runs AVX (render/cpu_features.hpp).
inline bool fourWide() { return processorHasAvx(); }

// Up to four lanes of a packet: index[k] is the packet lane of register lane k, for k < count;
// the lanes past count repeat index[0] (a real ray, so nothing unset is read) and their
// answers are dropped.
struct FourLanes {
  int count = 0;
  int index[4] = {0, 0, 0, 0};

  // Bit k of a register mask as bit index[k] of a packet mask, for k < count.
  std::uint32_t toPacket(unsigned registerMask) const {
    std::uint32_t packet = 0;
    for (int k = 0; k < count; ++k)
      if ((registerMask >> k) & 1u) packet |= 1u << index[k];
    return packet;
  }
};

// The lanes of a mask (bit i: lane i), four at a time in increasing order (the last group
// may hold fewer): for (FourLanes group; groups.next(group);) ... (a loop rather than a
// callback, so that its body is the AVX function's own code, not a lambda's without AVX).
class FourLaneGroups {
 public:
  explicit FourLaneGroups(std::uint32_t lanes) : left_(lanes) {}

  bool next(FourLanes& group) {
    if (left_ == 0) return false;
    group.count = 0;
    while (left_ != 0 && group.count < 4) {
      group.index[group.count++] = std::countr_zero(left_);
      left_ &= left_ - 1;
    }
    for (int k = group.count; k < 4; ++k) group.index[k] = group.index[0];
    return true;
  }

 private:
  std::uint32_t left_;
};

// Ternaries on four lanes at once, as scalar C++ writes them.
// condition ? yes : no, lane by lane (condition: all ones or all zeros). As masks rather than
// _mm256_blendv_pd, which GCC 12 rewrites as a comparison of 64-bit integers, and for AVX
// without AVX2 (no such comparison on 256 bits) takes apart lane by lane through the integer
// registers: that made the four-wide cube slower than the scalar one.
HILLRAY_AVX_LANES __m256d select(__m256d condition, __m256d yes, __m256d no) {
  return _mm256_or_pd(_mm256_and_pd(condition, yes), _mm256_andnot_pd(condition, no));
}
// |x| as std::abs: the sign bit cleared.
HILLRAY_AVX_LANES __m256d absolute(__m256d x) {
  return _mm256_andnot_pd(_mm256_set1_pd(-0.0), x);
}
// std::clamp(x, lo, hi) for lo <= hi, which libstdc++ writes std::min(std::max(x, lo), hi):
// std::max(x, lo) is x < lo ? lo : x, _mm256_max_pd(lo, x) (lo > x ? lo : x; x for a NaN);
// std::min(y, hi) is hi < y ? hi : y, _mm256_min_pd(hi, y).
HILLRAY_AVX_LANES __m256d clamp(__m256d x, __m256d lo, __m256d hi) {
  return _mm256_min_pd(hi, _mm256_max_pd(lo, x));
}
HILLRAY_AVX_LANES __m256d less(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
HILLRAY_AVX_LANES __m256d greater(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
HILLRAY_AVX_LANES __m256d greaterOrEqual(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
HILLRAY_AVX_LANES __m256d equal(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_EQ_OQ); }

// Four rays' coordinates, lane k holding rays[index[k]]'s.
struct RayLanes {
  __m256d origin[3];
  __m256d direction[3];
  __m256d originError[3];
  __m256d directionError[3];
};

// A Ray is twelve doubles in a row: origin, direction, originError, directionError.
static_assert(std::is_standard_layout_v<Ray> && sizeof(Ray) == 12 * sizeof(double) &&
                  offsetof(Ray, origin) == 0 && offsetof(Ray, direction) == 24 &&
                  offsetof(Ray, originError) == 48 && offsetof(Ray, directionError) == 72,
              "RayLanes reads a Ray as twelve consecutive doubles");

namespace detail {
// Coordinates x and y of one of a Ray's vectors (its doubles at `offset`, `offset` + 1) for
// the four rays: rays 0 and 2 to one register, 1 and 3 to another, 16 bytes at a time, then
// x and y paired out.
HILLRAY_AVX_LANES void gatherXy(const double* const rays[4], int offset, __m256d& x, __m256d& y) {
  const __m256d evenRays =
      _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(rays[0] + offset)), _mm_loadu_pd(rays[2] + offset), 1);
  const __m256d oddRays =
      _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(rays[1] + offset)), _mm_loadu_pd(rays[3] + offset), 1);
  x = _mm256_unpacklo_pd(evenRays, oddRays);
  y = _mm256_unpackhi_pd(evenRays, oddRays);
}
// Coordinate z of one of a Ray's vectors (its double at `offset`) for the four rays.
HILLRAY_AVX_LANES __m256d gatherZ(const double* const rays[4], int offset) {
  return _mm256_set_pd(rays[3][offset], rays[2][offset], rays[1][offset], rays[0][offset]);
}
}  // namespace detail

// The four rays' origins, directions and their error bounds.
//
// Read as Transform::applyInverseToRay writes a ray, which the scene intersector has just
// made: each vector's x and y as one 16-byte store and its z as an 8-byte one. A load that
// straddles stores waits for them to reach the cache (store-to-load forwarding fails): the
// ray's three 32-byte blocks, loaded whole and transposed, made the packet entries slower than
// the scalar tests. Each load here lies within one store.
HILLRAY_AVX_LANES void gather(const Ray* rays, const FourLanes& group, RayLanes& out) {
  const double* const rows[4] = {
      reinterpret_cast<const double*>(&rays[std::size_t(group.index[0])]),
      reinterpret_cast<const double*>(&rays[std::size_t(group.index[1])]),
      reinterpret_cast<const double*>(&rays[std::size_t(group.index[2])]),
      reinterpret_cast<const double*>(&rays[std::size_t(group.index[3])]),
  };
  detail::gatherXy(rows, 0, out.origin[0], out.origin[1]);
  out.origin[2] = detail::gatherZ(rows, 2);
  detail::gatherXy(rows, 3, out.direction[0], out.direction[1]);
  out.direction[2] = detail::gatherZ(rows, 5);
  detail::gatherXy(rows, 6, out.originError[0], out.originError[1]);
  out.originError[2] = detail::gatherZ(rows, 8);
  detail::gatherXy(rows, 9, out.directionError[0], out.directionError[1]);
  out.directionError[2] = detail::gatherZ(rows, 11);
}

// The four rays' limits, lane k holding tMax[index[k]].
HILLRAY_AVX_LANES __m256d gatherLimits(const double* tMax, const FourLanes& group) {
  return _mm256_set_pd(tMax[group.index[3]], tMax[group.index[2]], tMax[group.index[1]],
                       tMax[group.index[0]]);
}

// The lanes of a mask register (bit k: lane k) that are among the group's count.
HILLRAY_AVX_LANES unsigned maskBits(__m256d mask, const FourLanes& group) {
  return unsigned(_mm256_movemask_pd(mask)) & ((1u << group.count) - 1u);
}

// Four lanes' ShapeHits, for the lanes of `found` (bit k: register lane k, k < count) into
// hits[index[k]], as storeShapeHit writes one: the same seven stores at the same offsets (the
// reader's 16-byte copies take each from one store), made here by pairing the registers'
// lanes (unpack, then the 128-bit halves) instead of reading them back from memory (a 32-byte
// store read back 8 bytes at a time waits for it: store-to-load forwarding fails).
HILLRAY_AVX_LANES void storeHits(const FourLanes& group, unsigned found, __m256d t, const __m256d point[3],
                                 const __m256d pointError[3], const __m256d normal[3],
                                 const __m256d geometricNormal[3], ShapeHit* hits) {
  const __m256d pairs[6][2] = {
      {t, point[0]},
      {point[1], point[2]},
      {pointError[0], pointError[1]},
      {pointError[2], normal[0]},
      {normal[1], normal[2]},
      {geometricNormal[0], geometricNormal[1]},
  };
  __m128d rows[4][6];  // rows[k][j]: pair j of register lane k
  for (int j = 0; j < 6; ++j) {
    const __m256d even = _mm256_unpacklo_pd(pairs[j][0], pairs[j][1]);  // lanes 0 and 2
    const __m256d odd = _mm256_unpackhi_pd(pairs[j][0], pairs[j][1]);   // lanes 1 and 3
    rows[0][j] = _mm256_castpd256_pd128(even);
    rows[1][j] = _mm256_castpd256_pd128(odd);
    rows[2][j] = _mm256_extractf128_pd(even, 1);
    rows[3][j] = _mm256_extractf128_pd(odd, 1);
  }
  const __m128d lastLow = _mm256_castpd256_pd128(geometricNormal[2]);
  const __m128d lastHigh = _mm256_extractf128_pd(geometricNormal[2], 1);
  const __m128d last[4] = {lastLow, _mm_unpackhi_pd(lastLow, lastLow), lastHigh,
                           _mm_unpackhi_pd(lastHigh, lastHigh)};
  for (unsigned left = found; left != 0; left &= left - 1) {
    const int k = std::countr_zero(left);
    double* const out = reinterpret_cast<double*>(&hits[group.index[k]]);
    for (int j = 0; j < 6; ++j) _mm_storeu_pd(out + 2 * j, rows[k][j]);
    _mm_store_sd(out + 12, last[k]);
  }
}

}  // namespace hillray::avxLanes
