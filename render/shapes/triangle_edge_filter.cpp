#include "render/shapes/triangle_edge_filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <emmintrin.h>  // SSE2: part of every x86-64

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

}  // namespace hillray
