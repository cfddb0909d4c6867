#pragma once
// Up to 16 vectors laid out by coordinate (three rows), the layout in which a packet's shading
// works out its vectors four to a register (render/shading_lanes.hpp) and from which its shadow
// feelers go through the scene (SceneIntersector::occludedLanes).

#include "render/geometry.hpp"

#include <emmintrin.h>  // SSE2: part of every x86-64

namespace hillray {

// Up to `capacity` vectors as three rows, the layout the lanes read: vector k is
// (x[k], y[k], z[k]).
struct LaneVectors {
  static constexpr int capacity = 16;
  alignas(32) double x[capacity];
  alignas(32) double y[capacity];
  alignas(32) double z[capacity];

  void set(int k, const Vec3& v) {
    x[k] = v.x;
    y[k] = v.y;
    z[k] = v.z;
  }
  // Vectors k and k + 1 (k even), a and b: each read as x and y together and z alone, and
  // written as pairs (SSE2).
  void setTwo(int k, const Vec3& a, const Vec3& b) {
    const __m128d aXy = _mm_loadu_pd(&a.x), bXy = _mm_loadu_pd(&b.x);
    _mm_store_pd(x + k, _mm_unpacklo_pd(aXy, bXy));
    _mm_store_pd(y + k, _mm_unpackhi_pd(aXy, bXy));
    _mm_store_pd(z + k, _mm_loadh_pd(_mm_load_sd(&a.z), &b.z));
  }
  Vec3 operator[](int k) const { return Vec3(x[k], y[k], z[k]); }
};

// The lanes that the functions working on `count` vectors read and write (those of
// render/shading_lanes.hpp, SceneIntersector::occludedLanes): count rounded up to a whole AVX
// register. The rows' entries from count up to that must be set (to any values;
// copies of a vector are the usual filling).
constexpr int filledLanes(int count) { return (count + 3) & ~3; }

}  // namespace hillray
