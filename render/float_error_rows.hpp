#pragma once
// float_error.hpp's transformPointWithError and objectRoundTripError with the matrix's rows
// two to an SSE2 register (rows 0 and 1, rows 2 and 3, a glm column being four contiguous
// doubles): each row's operations are those of the scalar functions, in their order (and
// glm's order for M p: (m0 x + m1 y) + (m2 z + m3 1)), each correctly rounded, so every bit
// is theirs (tests/render/float_error_rows_test.cpp holds them to it). Used where a world hit
// is finished (SceneIntersector::finish), where the scalar forms were the largest cost after
// the hit's normal.

#include "render/cpu_features.hpp"
#include "render/float_error.hpp"
#include "render/geometry.hpp"

#include <emmintrin.h>  // SSE2: part of every x86-64
#include <immintrin.h>  // AVX, in worldPointWithErrorFourRows only (chosen at run time)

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

// SceneIntersector::finish's world point and its whole bound with the four rows of a glm column
// to one AVX register (row 3, the w row, worked out and dropped): p' =
// transformPointWithErrorByRows(M, p, pError, e), and e + objectRoundTripErrorByRows(M, M^-1,
// p', p) in `error`, bit for bit (each row's operations theirs, in their order; the target
// attribute enables AVX for this function alone, not FMA, so nothing is contracted). Only
// for processors with AVX (worldPointWithError below chooses). Always inlined: callable only
// from functions compiled for AVX (worldPointWithErrorFourRows, or a packet's loop over its hits).
__attribute__((target("avx"), always_inline)) inline Point3 worldPointWithErrorFourRowsInline(
    const Mat4& worldFromObject, const Mat4& objectFromWorld, const Point3& p, const Vec3& pError, Vec3& error) {
  const __m256d sign = _mm256_set1_pd(-0.0);
  const auto* m = &worldFromObject[0][0];
  const auto* inverse = &objectFromWorld[0][0];
  const __m256d c0 = _mm256_loadu_pd(m), c1 = _mm256_loadu_pd(m + 4), c2 = _mm256_loadu_pd(m + 8),
                c3 = _mm256_loadu_pd(m + 12);
  const __m256d a0 = _mm256_andnot_pd(sign, c0), a1 = _mm256_andnot_pd(sign, c1), a2 = _mm256_andnot_pd(sign, c2);
  // transformPointWithError.
  // Broadcast from memory (AVX broadcasts a register's double only with AVX2).
  const __m256d t0 = _mm256_mul_pd(c0, _mm256_broadcast_sd(&p.x)), t1 = _mm256_mul_pd(c1, _mm256_broadcast_sd(&p.y)),
                t2 = _mm256_mul_pd(c2, _mm256_broadcast_sd(&p.z));
  const __m256d world = _mm256_add_pd(_mm256_add_pd(t0, t1), _mm256_add_pd(t2, c3));
  const __m256d fromRounding =
      _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(_mm256_andnot_pd(sign, t0), _mm256_andnot_pd(sign, t1)),
                                  _mm256_andnot_pd(sign, t2)),
                    _mm256_andnot_pd(sign, c3));
  const __m256d fromInput =
      _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(a0, _mm256_broadcast_sd(&pError.x)),
                                  _mm256_mul_pd(a1, _mm256_broadcast_sd(&pError.y))),
                    _mm256_mul_pd(a2, _mm256_broadcast_sd(&pError.z)));
  const __m256d transformedError = _mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(gamma(3)), fromRounding),
                                                 _mm256_mul_pd(_mm256_set1_pd(gamma(3) + 1.0), fromInput));
  // Coordinates 0, 1 and 2 of a register, each in all four lanes.
  const __m256d low = _mm256_permute2f128_pd(world, world, 0x00), high = _mm256_permute2f128_pd(world, world, 0x11);
  const __m256d x = _mm256_permute_pd(low, 0x0), y = _mm256_permute_pd(low, 0xf), z = _mm256_permute_pd(high, 0x0);
  // objectRoundTripError(M, M^-1, p', p).
  const __m256d pObject = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(&p.x)), _mm_load_sd(&p.z), 1);
  const __m256d i0 = _mm256_loadu_pd(inverse), i1 = _mm256_loadu_pd(inverse + 4), i2 = _mm256_loadu_pd(inverse + 8),
                i3 = _mm256_loadu_pd(inverse + 12);
  const __m256d u0 = _mm256_mul_pd(i0, x), u1 = _mm256_mul_pd(i1, y), u2 = _mm256_mul_pd(i2, z);
  const __m256d back = _mm256_add_pd(_mm256_add_pd(u0, u1), _mm256_add_pd(u2, i3));
  const __m256d rounding = _mm256_mul_pd(
      _mm256_set1_pd(gamma(4)),
      _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(_mm256_andnot_pd(sign, u0), _mm256_andnot_pd(sign, u1)),
                                  _mm256_andnot_pd(sign, u2)),
                    _mm256_andnot_pd(sign, i3)));
  const __m256d objectBound =
      _mm256_add_pd(_mm256_andnot_pd(sign, _mm256_sub_pd(back, pObject)),
                    _mm256_mul_pd(_mm256_set1_pd(3.0), rounding));
  const __m256d boundLow = _mm256_permute2f128_pd(objectBound, objectBound, 0x00);
  const __m256d boundHigh = _mm256_permute2f128_pd(objectBound, objectBound, 0x11);
  const __m256d bx = _mm256_permute_pd(boundLow, 0x0), by = _mm256_permute_pd(boundLow, 0xf),
                bz = _mm256_permute_pd(boundHigh, 0x0);
  const __m256d roundTrip = _mm256_mul_pd(
      _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(a0, bx), _mm256_mul_pd(a1, by)), _mm256_mul_pd(a2, bz)),
      _mm256_set1_pd(1.0 + gamma(4)));
  const __m256d total = _mm256_add_pd(transformedError, roundTrip);
  Point3 result;
  _mm_storeu_pd(&result.x, _mm256_castpd256_pd128(world));
  _mm_store_sd(&result.z, _mm256_extractf128_pd(world, 1));
  _mm_storeu_pd(&error.x, _mm256_castpd256_pd128(total));
  _mm_store_sd(&error.z, _mm256_extractf128_pd(total, 1));
  return result;
}

// worldPointWithErrorFourRowsInline as a function of its own, for callers not compiled for AVX.
__attribute__((target("avx"))) inline Point3 worldPointWithErrorFourRows(const Mat4& worldFromObject,
                                                                         const Mat4& objectFromWorld,
                                                                         const Point3& p, const Vec3& pError,
                                                                         Vec3& error) {
  return worldPointWithErrorFourRowsInline(worldFromObject, objectFromWorld, p, pError, error);
}

// SceneIntersector::finish's world point and its whole bound: four rows at a time where the
// processor has AVX (render/cpu_features.hpp), two otherwise; the same bits either way.
inline Point3 worldPointWithError(const Mat4& worldFromObject, const Mat4& objectFromWorld, const Point3& p,
                                  const Vec3& pError, Vec3& error) {
  if (processorHasAvx()) return worldPointWithErrorFourRows(worldFromObject, objectFromWorld, p, pError, error);
  const Point3 world = transformPointWithErrorByRows(worldFromObject, p, pError, error);
  error += objectRoundTripErrorByRows(worldFromObject, objectFromWorld, world, p);
  return world;
}

}  // namespace hillray
