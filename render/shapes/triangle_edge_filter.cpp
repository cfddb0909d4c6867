#include "render/shapes/triangle_edge_filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <emmintrin.h>  // SSE2: part of every x86-64
#include <immintrin.h>  // AVX, for mayPassTwo (chosen at run time)

namespace hillray {
namespace {

constexpr double floatRoundoff = 0x1p-24;  // u

// A float no less than x, for x in float's normal range: the rounding of x (1 + 2^-20) loses
// at most a factor 1 - 2^-24.
float roundUp(double x) { return static_cast<float>(x * (1.0 + 0x1p-20)); }

__m128 absolute(__m128 x) { return _mm_andnot_ps(_mm_set1_ps(-0.0f), x); }

}  // namespace

void TriangleEdgeFilter::set(const double origin[3], const int axes[3], double sx, double sy,
                             double largestVertexCoordinate, double closingSlack) {
  const double r = std::max({std::abs(origin[0]), std::abs(origin[1]), std::abs(origin[2])}) +
                   largestVertexCoordinate;
  active_ = false;
  if (!(r >= 0x1p-30 && r <= 0x1p40) || !std::isfinite(sx) || !std::isfinite(sy)) return;
  active_ = true;
  for (int a = 0; a < 3; ++a) {
    axes_[a] = axes[a];
    origin_[a] = static_cast<float>(origin[axes[a]]);
  }
  sx_ = static_cast<float>(sx);
  sy_ = static_cast<float>(sy);
  errorOfQ_ = roundUp(7.0 * floatRoundoff * r);
  threshold_ = roundUp(0x1p-44 * r * r + 0x1p-100 + closingSlack);
}

void TriangleEdgeFilter::gather(const float* positions, const void* corners, unsigned stride,
                                unsigned count, Corners& out) {
  // Lane k's corner c as (x, y, z, 0), transposed into one register per axis. Unused lanes
  // repeat lane 0.
  const unsigned char* bytes = static_cast<const unsigned char*>(corners);
  __m128 corner[3][width];  // [corner][lane]
  for (unsigned lane = 0; lane < unsigned(width); ++lane) {
    std::uint32_t index[3];
    std::memcpy(index, bytes + std::size_t(lane < count ? lane : 0) * stride, sizeof index);
    for (int c = 0; c < 3; ++c) {
      const float* p = positions + 3 * std::size_t(index[c]);
      // x and y in one 8-byte load (__m128i may alias the floats), then z.
      const __m128 xy = _mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)));
      corner[c][lane] = _mm_movelh_ps(xy, _mm_load_ss(p + 2));
    }
  }
  for (int c = 0; c < 3; ++c) {
    __m128 axis[4] = {corner[c][0], corner[c][1], corner[c][2], corner[c][3]};
    _MM_TRANSPOSE4_PS(axis[0], axis[1], axis[2], axis[3]);
    for (int a = 0; a < 3; ++a) _mm_store_ps(out.coordinate[c][a], axis[a]);
  }
}

unsigned TriangleEdgeFilter::mayPass(const float* positions, const void* corners, unsigned stride,
                                     unsigned count) const {
  if (!active_) return (1u << count) - 1u;
  Corners gathered;
  gather(positions, corners, stride, count, gathered);
  return mayPass(gathered, count);
}

unsigned TriangleEdgeFilter::mayPass(const Corners& corners, unsigned count) const {
  const unsigned all = (1u << count) - 1u;
  if (!active_) return all;
  // The corners permuted into the sheared frame's axes.
  const __m128 sx = _mm_set1_ps(sx_), sy = _mm_set1_ps(sy_);
  __m128 px[3], py[3];
  for (int c = 0; c < 3; ++c) {
    const float(&axis)[3][width] = corners.coordinate[c];
    const __m128 qx = _mm_sub_ps(_mm_load_ps(axis[axes_[0]]), _mm_set1_ps(origin_[0]));
    const __m128 qy = _mm_sub_ps(_mm_load_ps(axis[axes_[1]]), _mm_set1_ps(origin_[1]));
    const __m128 qz = _mm_sub_ps(_mm_load_ps(axis[axes_[2]]), _mm_set1_ps(origin_[2]));
    px[c] = _mm_add_ps(qx, _mm_mul_ps(sx, qz));
    py[c] = _mm_add_ps(qy, _mm_mul_ps(sy, qz));
  }
  auto edge = [&](int i, int j) {
    return _mm_sub_ps(_mm_mul_ps(px[i], py[j]), _mm_mul_ps(py[i], px[j]));
  };
  const __m128 e0 = edge(1, 2), e1 = edge(2, 0), e2 = edge(0, 1);

  // The bound C of the file comment, per lane.
  const __m128 x = _mm_max_ps(_mm_max_ps(absolute(px[0]), absolute(px[1])), absolute(px[2]));
  const __m128 y = _mm_max_ps(_mm_max_ps(absolute(py[0]), absolute(py[1])), absolute(py[2]));
  const __m128 twoU = _mm_set1_ps(float(2.0 * floatRoundoff));
  const __m128 errorOfQ = _mm_set1_ps(errorOfQ_);
  const __m128 epsX = _mm_add_ps(errorOfQ, _mm_mul_ps(twoU, x));
  const __m128 epsY = _mm_add_ps(errorOfQ, _mm_mul_ps(twoU, y));
  const __m128 cross = _mm_add_ps(_mm_add_ps(_mm_mul_ps(x, epsY), _mm_mul_ps(y, epsX)),
                                  _mm_mul_ps(epsX, epsY));
  const __m128 b = _mm_add_ps(_mm_mul_ps(_mm_mul_ps(twoU, x), y), _mm_add_ps(cross, cross));
  const __m128 c = _mm_mul_ps(_mm_add_ps(b, _mm_set1_ps(threshold_)),
                              _mm_set1_ps(float(1.0 + 0x1p-16)));
  const __m128 minusC = _mm_sub_ps(_mm_setzero_ps(), c);

  const __m128 negative = _mm_or_ps(_mm_or_ps(_mm_cmplt_ps(e0, minusC), _mm_cmplt_ps(e1, minusC)),
                                    _mm_cmplt_ps(e2, minusC));
  const __m128 positive = _mm_or_ps(_mm_or_ps(_mm_cmpgt_ps(e0, c), _mm_cmpgt_ps(e1, c)),
                                    _mm_cmpgt_ps(e2, c));
  const unsigned rejected = unsigned(_mm_movemask_ps(_mm_and_ps(negative, positive)));
  return all & ~rejected;
}

namespace {

// x's for ray a in the low half, y's for ray b in the high half.
__attribute__((target("avx"))) inline __m256 both(float low, float high) {
  return _mm256_setr_m128(_mm_set1_ps(low), _mm_set1_ps(high));
}
__attribute__((target("avx"))) inline __m256 both(const float* low, const float* high) {
  return _mm256_setr_m128(_mm_load_ps(low), _mm_load_ps(high));
}
__attribute__((target("avx"))) inline __m256 magnitude(__m256 v) {
  return _mm256_andnot_ps(_mm256_set1_ps(-0.0f), v);
}
__attribute__((target("avx"))) inline __m256 edge(__m256 pxi, __m256 pyi, __m256 pxj, __m256 pyj) {
  return _mm256_sub_ps(_mm256_mul_ps(pxi, pyj), _mm256_mul_ps(pyi, pxj));
}

}  // namespace

// mayPass's operations, in its order, on eight lanes: triangle k for ray a in lane k, for ray
// b in lane 4 + k. (The target attribute enables AVX for this function only, not FMA: nothing
// is contracted. _CMP_LT_OQ and _CMP_GT_OQ give what _mm_cmplt_ps and _mm_cmpgt_ps give, a
// NaN comparing false; _mm256_max_ps is _mm_max_ps lane by lane.)
__attribute__((target("avx"))) void TriangleEdgeFilter::mayPassTwo(const Corners& corners, unsigned count,
                                                                   const TriangleEdgeFilter& a,
                                                                   const TriangleEdgeFilter& b,
                                                                   unsigned& passA, unsigned& passB) {
  const __m256 sx = both(a.sx_, b.sx_), sy = both(a.sy_, b.sy_);
  const __m256 ox = both(a.origin_[0], b.origin_[0]), oy = both(a.origin_[1], b.origin_[1]),
               oz = both(a.origin_[2], b.origin_[2]);
  __m256 px[3], py[3];
  for (int c = 0; c < 3; ++c) {
    const float(&axis)[3][width] = corners.coordinate[c];
    // Each ray's own permutation of the corners' axes.
    const __m256 qx = _mm256_sub_ps(both(axis[a.axes_[0]], axis[b.axes_[0]]), ox);
    const __m256 qy = _mm256_sub_ps(both(axis[a.axes_[1]], axis[b.axes_[1]]), oy);
    const __m256 qz = _mm256_sub_ps(both(axis[a.axes_[2]], axis[b.axes_[2]]), oz);
    px[c] = _mm256_add_ps(qx, _mm256_mul_ps(sx, qz));
    py[c] = _mm256_add_ps(qy, _mm256_mul_ps(sy, qz));
  }
  const __m256 e0 = edge(px[1], py[1], px[2], py[2]), e1 = edge(px[2], py[2], px[0], py[0]),
               e2 = edge(px[0], py[0], px[1], py[1]);

  const __m256 x = _mm256_max_ps(_mm256_max_ps(magnitude(px[0]), magnitude(px[1])), magnitude(px[2]));
  const __m256 y = _mm256_max_ps(_mm256_max_ps(magnitude(py[0]), magnitude(py[1])), magnitude(py[2]));
  const __m256 twoU = _mm256_set1_ps(float(2.0 * floatRoundoff));
  const __m256 errorOfQ = both(a.errorOfQ_, b.errorOfQ_);
  const __m256 epsX = _mm256_add_ps(errorOfQ, _mm256_mul_ps(twoU, x));
  const __m256 epsY = _mm256_add_ps(errorOfQ, _mm256_mul_ps(twoU, y));
  const __m256 cross = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(x, epsY), _mm256_mul_ps(y, epsX)),
                                     _mm256_mul_ps(epsX, epsY));
  const __m256 bound = _mm256_add_ps(_mm256_mul_ps(_mm256_mul_ps(twoU, x), y), _mm256_add_ps(cross, cross));
  const __m256 c = _mm256_mul_ps(_mm256_add_ps(bound, both(a.threshold_, b.threshold_)),
                                 _mm256_set1_ps(float(1.0 + 0x1p-16)));
  const __m256 minusC = _mm256_sub_ps(_mm256_setzero_ps(), c);

  const __m256 negative = _mm256_or_ps(_mm256_or_ps(_mm256_cmp_ps(e0, minusC, _CMP_LT_OQ),
                                                    _mm256_cmp_ps(e1, minusC, _CMP_LT_OQ)),
                                       _mm256_cmp_ps(e2, minusC, _CMP_LT_OQ));
  const __m256 positive = _mm256_or_ps(_mm256_or_ps(_mm256_cmp_ps(e0, c, _CMP_GT_OQ),
                                                    _mm256_cmp_ps(e1, c, _CMP_GT_OQ)),
                                       _mm256_cmp_ps(e2, c, _CMP_GT_OQ));
  const unsigned rejected = unsigned(_mm256_movemask_ps(_mm256_and_ps(negative, positive)));
  const unsigned all = (1u << count) - 1u;
  passA = all & ~(rejected & 0xfu);
  passB = all & ~(rejected >> 4);
}

}  // namespace hillray
