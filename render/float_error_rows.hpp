#pragma once
// float_error.hpp's transformPointWithError and objectRoundTripError with the matrix's rows
// two to an SSE2 register (rows 0 and 1, rows 2 and 3, a glm column being four contiguous
// doubles): each row's operations are those of the scalar functions, in their order (and
// glm's order for M p: (m0 x + m1 y) + (m2 z + m3 1)), each correctly rounded, so every bit
// is theirs (tests/render/float_error_rows_test.cpp holds them to it). Used where a world hit
// is finished (SceneIntersector::finish), where the scalar forms were the largest cost after
// the hit's normal.

#include "render/float_error.hpp"
#include "render/geometry.hpp"

#include <emmintrin.h>  // SSE2: part of every x86-64

namespace hillray {
namespace float_error_rows {

inline __m128d absolute(__m128d v) { return _mm_andnot_pd(_mm_set1_pd(-0.0), v); }

// Rows 0-1 (half 0) or 2-3 (half 1) of column c of m.
inline __m128d column(const Mat4& m, int c, int half) { return _mm_loadu_pd(&m[c][2 * half]); }

inline Vec3 vec3Of(__m128d rows01, __m128d rows23) {
  alignas(16) double low[2], high[2];
  _mm_store_pd(low, rows01);
  _mm_store_pd(high, rows23);
  return Vec3(low[0], low[1], high[0]);
}

}  // namespace float_error_rows

// transformPointWithError(m, p, pError, transformedError), bit for bit.
inline Point3 transformPointWithErrorByRows(const Mat4& m, const Point3& p, const Vec3& pError,
                                            Vec3& transformedError) {
  using namespace float_error_rows;
  const __m128d x = _mm_set1_pd(p.x), y = _mm_set1_pd(p.y), z = _mm_set1_pd(p.z);
  const __m128d ex = _mm_set1_pd(pError.x), ey = _mm_set1_pd(pError.y), ez = _mm_set1_pd(pError.z);
  constexpr double g3 = gamma(3);
  constexpr double g3PlusOne = gamma(3) + 1.0;
  __m128d result[2], error[2];
  for (int half = 0; half < 2; ++half) {
    const __m128d c0 = column(m, 0, half), c1 = column(m, 1, half);
    const __m128d c2 = column(m, 2, half), c3 = column(m, 3, half);
    const __m128d t0 = _mm_mul_pd(c0, x), t1 = _mm_mul_pd(c1, y), t2 = _mm_mul_pd(c2, z);
    result[half] = _mm_add_pd(_mm_add_pd(t0, t1), _mm_add_pd(t2, c3));
    const __m128d fromRounding = _mm_add_pd(
        _mm_add_pd(_mm_add_pd(absolute(t0), absolute(t1)), absolute(t2)), absolute(c3));
    const __m128d fromInput = _mm_add_pd(
        _mm_add_pd(_mm_mul_pd(absolute(c0), ex), _mm_mul_pd(absolute(c1), ey)),
        _mm_mul_pd(absolute(c2), ez));
    error[half] = _mm_add_pd(_mm_mul_pd(_mm_set1_pd(g3), fromRounding),
                             _mm_mul_pd(_mm_set1_pd(g3PlusOne), fromInput));
  }
  transformedError = vec3Of(error[0], error[1]);
  return Point3(vec3Of(result[0], result[1]));
}

// objectRoundTripError(worldFromObject, objectFromWorld, pWorld, pObject), bit for bit.
inline Vec3 objectRoundTripErrorByRows(const Mat4& worldFromObject, const Mat4& objectFromWorld,
                                       const Point3& pWorld, const Point3& pObject) {
  using namespace float_error_rows;
  const __m128d x = _mm_set1_pd(pWorld.x), y = _mm_set1_pd(pWorld.y), z = _mm_set1_pd(pWorld.z);
  constexpr double g4 = gamma(4);
  const __m128d objectRows[2] = {_mm_set_pd(pObject.y, pObject.x), _mm_set_pd(0.0, pObject.z)};
  __m128d objectBound[2];
  for (int half = 0; half < 2; ++half) {
    const __m128d c0 = column(objectFromWorld, 0, half), c1 = column(objectFromWorld, 1, half);
    const __m128d c2 = column(objectFromWorld, 2, half), c3 = column(objectFromWorld, 3, half);
    const __m128d t0 = _mm_mul_pd(c0, x), t1 = _mm_mul_pd(c1, y), t2 = _mm_mul_pd(c2, z);
    const __m128d back = _mm_add_pd(_mm_add_pd(t0, t1), _mm_add_pd(t2, c3));
    const __m128d rounding = _mm_mul_pd(
        _mm_set1_pd(g4),
        _mm_add_pd(_mm_add_pd(_mm_add_pd(absolute(t0), absolute(t1)), absolute(t2)), absolute(c3)));
    objectBound[half] = _mm_add_pd(absolute(_mm_sub_pd(back, objectRows[half])),
                                   _mm_mul_pd(_mm_set1_pd(3.0), rounding));
  }
  const Vec3 bound = vec3Of(objectBound[0], objectBound[1]);
  const __m128d bx = _mm_set1_pd(bound.x), by = _mm_set1_pd(bound.y), bz = _mm_set1_pd(bound.z);
  __m128d world[2];
  for (int half = 0; half < 2; ++half) {
    const __m128d c0 = column(worldFromObject, 0, half), c1 = column(worldFromObject, 1, half);
    const __m128d c2 = column(worldFromObject, 2, half);
    world[half] = _mm_mul_pd(
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(absolute(c0), bx), _mm_mul_pd(absolute(c1), by)),
                   _mm_mul_pd(absolute(c2), bz)),
        _mm_set1_pd(1.0 + gamma(4)));
  }
  return vec3Of(world[0], world[1]);
}

}  // namespace hillray
