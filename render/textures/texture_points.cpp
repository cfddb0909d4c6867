#include "render/textures/texture_points.hpp"

#include <immintrin.h>

#include <cassert>
#include <cstdint>

#include "render/cpu_features.hpp"
#include "render/float_error.hpp"
#include "render/scene.hpp"

namespace hillray {

Point3 solidTexturePoint(const SurfaceInteraction& hit) {
  const Transform& worldFromObject = hit.object->worldFromObject;
  Vec3 objectError;
  const Point3 p =
      transformPointWithError(worldFromObject.inverse(), hit.point, hit.pointError, objectError);
  // The world normal is the inverse transpose of M applied to the object normal, so the object
  // normal is M^T applied to the world normal (up to length).
  const Vec3 outward =
      glm::normalize(glm::transpose(glm::dmat3(worldFromObject.matrix())) * hit.normal);
  return offsetRayOrigin(p, objectError, outward, -outward);
}

namespace {

// One coordinate of four hits' vectors, a hit to a lane.
__attribute__((target("avx"), always_inline)) inline __m256d lanes(const SurfaceInteraction* const* h,
                                                                   Vec3 SurfaceInteraction::*field, int axis) {
  return _mm256_set_pd(((*h[3]).*field)[axis], ((*h[2]).*field)[axis], ((*h[1]).*field)[axis],
                       ((*h[0]).*field)[axis]);
}

__attribute__((target("avx"), always_inline)) inline __m256d absolute(__m256d x) {
  return _mm256_andnot_pd(_mm256_set1_pd(-0.0), x);
}

// The bits of x plus `up` minus `down` (masks of all ones, that is -1, where set): x one ulp
// up or down in magnitude. AVX has no 256-bit integer arithmetic: in two halves.
__attribute__((target("avx"), always_inline)) inline __m256d stepBits(__m256d x, __m256d plusOne, __m256d minusOne) {
  const __m256i bits = _mm256_castpd_si256(x);
  const __m256i plus = _mm256_castpd_si256(plusOne), minus = _mm256_castpd_si256(minusOne);
  const __m128i low = _mm_add_epi64(_mm_sub_epi64(_mm256_castsi256_si128(bits), _mm256_castsi256_si128(plus)),
                                    _mm256_castsi256_si128(minus));
  const __m128i high = _mm_add_epi64(_mm_sub_epi64(_mm256_extractf128_si256(bits, 1), _mm256_extractf128_si256(plus, 1)),
                                     _mm256_extractf128_si256(minus, 1));
  return _mm256_castsi256_pd(_mm256_insertf128_si256(_mm256_castsi128_si256(low), high, 1));
}

// solidTexturePoint of four hits on one object, lane by lane; false (nothing written) where a
// pushed point's coordinate is zero, infinite or NaN, whose ulp steps nextUp and nextDown take
// apart.
__attribute__((target("avx"))) bool fourOnOneObject(const SurfaceInteraction* const* h, Point3* out) {
  const Transform& worldFromObject = h[0]->object->worldFromObject;
  const Mat4& m = worldFromObject.inverse();
  const Mat4& w = worldFromObject.matrix();
  const __m256d p[3] = {lanes(h, &SurfaceInteraction::point, 0), lanes(h, &SurfaceInteraction::point, 1),
                        lanes(h, &SurfaceInteraction::point, 2)};
  const __m256d e[3] = {lanes(h, &SurfaceInteraction::pointError, 0), lanes(h, &SurfaceInteraction::pointError, 1),
                        lanes(h, &SurfaceInteraction::pointError, 2)};
  const __m256d n[3] = {lanes(h, &SurfaceInteraction::normal, 0), lanes(h, &SurfaceInteraction::normal, 1),
                        lanes(h, &SurfaceInteraction::normal, 2)};
  // transformPointWithError: the point as glm's matrix times vector sums it,
  // (m0 x + m1 y) + (m2 z + m3 * 1), and its bound.
  __m256d q[3], error[3];
  for (int row = 0; row < 3; ++row) {
    const __m256d m0 = _mm256_set1_pd(m[0][row]), m1 = _mm256_set1_pd(m[1][row]);
    const __m256d m2 = _mm256_set1_pd(m[2][row]), m3 = _mm256_set1_pd(m[3][row]);
    const __m256d x = _mm256_mul_pd(m0, p[0]), y = _mm256_mul_pd(m1, p[1]), z = _mm256_mul_pd(m2, p[2]);
    q[row] = _mm256_add_pd(_mm256_add_pd(x, y), _mm256_add_pd(z, m3));
    const __m256d fromRounding =
        _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(absolute(x), absolute(y)), absolute(z)), absolute(m3));
    const __m256d fromInput = _mm256_add_pd(
        _mm256_add_pd(_mm256_mul_pd(absolute(m0), e[0]), _mm256_mul_pd(absolute(m1), e[1])),
        _mm256_mul_pd(absolute(m2), e[2]));
    error[row] = _mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(gamma(3)), fromRounding),
                               _mm256_mul_pd(_mm256_set1_pd(gamma(3) + 1.0), fromInput));
  }
  // The object normal, M^T n (row r: M[r][0] nx + M[r][1] ny + M[r][2] nz), normalised as glm
  // does: times 1 / sqrt of its dot product with itself, ((x x + y y) + z z).
  __m256d v[3];
  for (int row = 0; row < 3; ++row) {
    v[row] = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(w[row][0]), n[0]),
                                         _mm256_mul_pd(_mm256_set1_pd(w[row][1]), n[1])),
                           _mm256_mul_pd(_mm256_set1_pd(w[row][2]), n[2]));
  }
  const __m256d length2 =
      _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(v[0], v[0]), _mm256_mul_pd(v[1], v[1])), _mm256_mul_pd(v[2], v[2]));
  const __m256d scale = _mm256_div_pd(_mm256_set1_pd(1.0), _mm256_sqrt_pd(length2));
  __m256d outward[3];
  for (int row = 0; row < 3; ++row) outward[row] = _mm256_mul_pd(v[row], scale);
  // offsetRayOrigin(q, error, outward, -outward): the distance |n| . error, the offset
  // distance n, turned where (-n) . n < 0, added, and the sum stepped one ulp the offset's way.
  const __m256d distance = _mm256_add_pd(
      _mm256_add_pd(_mm256_mul_pd(absolute(outward[0]), error[0]), _mm256_mul_pd(absolute(outward[1]), error[1])),
      _mm256_mul_pd(absolute(outward[2]), error[2]));
  const __m256d minusZero = _mm256_set1_pd(-0.0);
  const __m256d towards = _mm256_add_pd(
      _mm256_add_pd(_mm256_mul_pd(_mm256_xor_pd(outward[0], minusZero), outward[0]),
                    _mm256_mul_pd(_mm256_xor_pd(outward[1], minusZero), outward[1])),
      _mm256_mul_pd(_mm256_xor_pd(outward[2], minusZero), outward[2]));
  const __m256d turn = _mm256_and_pd(_mm256_cmp_pd(towards, _mm256_setzero_pd(), _CMP_LT_OQ), minusZero);
  __m256d origin[3];
  __m256d special = _mm256_setzero_pd();  // lanes with a coordinate zero, infinite or NaN
  for (int axis = 0; axis < 3; ++axis) {
    const __m256d offset = _mm256_xor_pd(_mm256_mul_pd(distance, outward[axis]), turn);
    const __m256d sum = _mm256_add_pd(q[axis], offset);
    special = _mm256_or_pd(special, _mm256_or_pd(_mm256_cmp_pd(sum, _mm256_setzero_pd(), _CMP_EQ_OQ),
                                                 _mm256_cmp_pd(absolute(sum), _mm256_set1_pd(infinity), _CMP_NLT_UQ)));
    // For a finite nonzero sum, nextUp adds one to the bits of a positive one and takes one
    // from a negative one's; nextDown the other way.
    const __m256d up = _mm256_cmp_pd(offset, _mm256_setzero_pd(), _CMP_GT_OQ);
    const __m256d down = _mm256_cmp_pd(offset, _mm256_setzero_pd(), _CMP_LT_OQ);
    const __m256d positive = _mm256_cmp_pd(sum, _mm256_setzero_pd(), _CMP_GT_OQ);
    const __m256d plusOne = _mm256_or_pd(_mm256_and_pd(positive, up), _mm256_andnot_pd(positive, down));
    const __m256d minusOne = _mm256_or_pd(_mm256_and_pd(positive, down), _mm256_andnot_pd(positive, up));
    origin[axis] = stepBits(sum, plusOne, minusOne);
  }
  if (_mm256_movemask_pd(special) != 0) return false;
  alignas(32) double coordinates[3][4];
  for (int axis = 0; axis < 3; ++axis) _mm256_store_pd(coordinates[axis], origin[axis]);
  for (int lane = 0; lane < 4; ++lane) out[lane] = Point3(coordinates[0][lane], coordinates[1][lane], coordinates[2][lane]);
  return true;
}

}  // namespace

namespace texture_points {

void oneAtATime(std::span<const SurfaceInteraction* const> hits, std::span<Point3> points) {
  assert(hits.size() == points.size());
  for (std::size_t k = 0; k < hits.size(); ++k) points[k] = solidTexturePoint(*hits[k]);
}

// Fours of hits on one object in the lanes (a last, shorter run on one object padded with
// copies of its last hit); what is left hit by hit.
void fourAtATime(std::span<const SurfaceInteraction* const> hits, std::span<Point3> points) {
  assert(hits.size() == points.size());
  const std::size_t n = hits.size();
  std::size_t k = 0;
  while (k < n) {
    const std::size_t left = n - k;
    const SurfaceInteraction* four[4];
    bool one = left >= 2;
    for (std::size_t lane = 0; lane < 4; ++lane) {
      four[lane] = hits[k + (lane < left ? lane : left - 1)];
      one = one && four[lane]->object == four[0]->object;
    }
    Point3 made[4];
    if (one && fourOnOneObject(four, made)) {
      const std::size_t taken = left < 4 ? left : 4;
      for (std::size_t lane = 0; lane < taken; ++lane) points[k + lane] = made[lane];
      k += taken;
    } else {
      points[k] = solidTexturePoint(*hits[k]);
      ++k;
    }
  }
}

}  // namespace texture_points

void solidTexturePoints(std::span<const SurfaceInteraction* const> hits, std::span<Point3> points) {
  if (processorHasAvx()) {
    texture_points::fourAtATime(hits, points);
  } else {
    texture_points::oneAtATime(hits, points);
  }
}

}  // namespace hillray
