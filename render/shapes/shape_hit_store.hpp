#pragma once
// A shape's answer written the way its reader reads it. The scene intersector copies a ShapeHit
// as soon as the shape returns (render/intersection.cpp), in 16-byte moves at the struct's
// 16-byte offsets. Written field by field (t, then each vector as 16 + 8 bytes), those moves
// straddled two stores each, and a load that straddles stores waits for them to reach the
// cache instead of taking their data (a failed store-to-load forward): perf put a fifth of
// the cube's and the intersector's time there. storeShapeHit writes the same values as seven
// stores at the offsets the copy reads: the same bits, only the shape of the writes differs.

#include "render/shapes/shape.hpp"

#include <emmintrin.h>  // SSE2: part of every x86-64

#include <cstddef>
#include <cstring>
#include <type_traits>

namespace hillray {

inline void storeShapeHit(ShapeHit& hit, double t, const Point3& point, const Vec3& pointError,
                          const Vec3& normal, const Vec3& geometricNormal) {
  static_assert(std::is_trivially_copyable_v<ShapeHit> && sizeof(ShapeHit) == 13 * sizeof(double) &&
                    offsetof(ShapeHit, t) == 0 && offsetof(ShapeHit, point) == 8 &&
                    offsetof(ShapeHit, pointError) == 32 && offsetof(ShapeHit, normal) == 56 &&
                    offsetof(ShapeHit, geometricNormal) == 80,
                "storeShapeHit writes ShapeHit as t and four vectors of three doubles, unpadded");
  const __m128d pairs[7] = {
      _mm_set_pd(point.x, t),
      _mm_set_pd(point.z, point.y),
      _mm_set_pd(pointError.y, pointError.x),
      _mm_set_pd(normal.x, pointError.z),
      _mm_set_pd(normal.z, normal.y),
      _mm_set_pd(geometricNormal.y, geometricNormal.x),
      _mm_set_sd(geometricNormal.z),
  };
  std::memcpy(static_cast<void*>(&hit), pairs, sizeof(ShapeHit));
}

}  // namespace hillray
