#pragma once
// Render statistics in the manner of POV-Ray's: rays by kind, intersection tests and hits by
// shape kind, ray cut-offs, and which effects were live.
//
// Counting is always on and costs one increment of a thread-local counter: each worker thread
// counts into its own ThreadCounters (no atomics, no sharing), and the renderer merges them
// when the threads are done. Code outside a render (a test calling SceneIntersector directly)
// counts into its own thread's counters, which nobody reads.
//
// The hook for the scene intersector (render/intersection.cpp):
//   at construction, per object:   entry.statsKind = shapeKindId(object.shape->kind());
//   per shape test, before it:     countIntersectionTest(entry.statsKind);
//   when shape->intersect is true: countIntersectionHit(entry.statsKind);

#include "render/effects.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hillray {

// A small integer per shape kind ("sphere", "cube", ...), for array-indexed counters.
using ShapeKindId = std::uint8_t;
inline constexpr int maxShapeKinds = 64;

// The id of a kind name, registering it on first use (thread-safe; meant for set-up time, not
// the hot loop). Id 0 is "other": what all kinds beyond maxShapeKinds - 1 share.
ShapeKindId shapeKindId(std::string_view kind);
std::string shapeKindName(ShapeKindId id);

enum class RayKind : int {
  primary,
  shadow,               // each feeler segment (a feeler crossing a transparent object is several)
  reflected,            // mirror rays where reflectivity > minReflectivity
  refracted,            // bent by Snell's law
  internallyReflected,  // total internal reflection: the mirror ray in place of a refracted one
  transmitted,          // straight on through an interface of equal indices (no level counted)
};
inline constexpr int rayKindCount = 6;

struct ThreadCounters {
  std::array<std::uint64_t, rayKindCount> rays{};
  std::array<std::uint64_t, maxShapeKinds> intersectionTests{};
  std::array<std::uint64_t, maxShapeKinds> intersectionHits{};
  std::uint64_t shadowRaysBlocked = 0;  // feelers stopped by an opaque surface
  std::uint64_t weightCutoffs = 0;      // secondary rays not traced: weight below 1/255
  std::uint64_t depthCutoffs = 0;       // secondary rays not spawned: maxRecursionDepth reached
  int maxLevel = 0;                     // deepest surface level reached (primary hit: 1)

  void count(RayKind kind) { ++rays[static_cast<int>(kind)]; }
  void merge(const ThreadCounters& other);
};

namespace detail {
inline constinit thread_local ThreadCounters threadCounters{};
}

inline ThreadCounters& threadCounters() { return detail::threadCounters; }

inline void countIntersectionTest(ShapeKindId kind) {
  ++detail::threadCounters.intersectionTests[kind];
}
inline void countIntersectionHit(ShapeKindId kind) {
  ++detail::threadCounters.intersectionHits[kind];
}

struct ShapeIntersectionCounts {
  std::string kind;
  std::uint64_t tests = 0;
  std::uint64_t hits = 0;
};

// One render's statistics, merged over its threads.
struct RenderStatistics {
  int width = 0;
  int height = 0;
  int samplesPerPixel = 1;  // per pixel where the method supersamples: nominalSamplesPerPixel
  Effects effects;
  int maxRecursionDepth = 0;  // in force (scene, or --max-depth)
  double seconds = 0.0;
  ThreadCounters counters;

  std::uint64_t rays(RayKind kind) const { return counters.rays[static_cast<int>(kind)]; }
  std::uint64_t totalRays() const;
  // The shape kinds with at least one test, in id order.
  std::vector<ShapeIntersectionCounts> intersectionsByShape() const;
};

// The statistics as a block of text laid out like POV-Ray's render statistics.
std::string formatStatistics(const RenderStatistics& statistics);

}  // namespace hillray
