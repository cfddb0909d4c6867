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
//                                  (a top-level Boolean: shapeKindId(*object.operation))
//   per shape test, before it:     countIntersectionTest(entry.statsKind);
//   when shape->intersect is true: countIntersectionHit(entry.statsKind);

#include "render/effects.hpp"
#include "render/scene.hpp"
#include "render/shapes/shape.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hillray {

// What intersection tests are counted under, as a small integer for array-indexed counters:
// each shape kind (its ShapeKind's value), then each Boolean operation (a top-level Boolean
// is one test of the whole Boolean; its leaves count as their shapes as well).
using ShapeKindId = std::uint8_t;
inline constexpr int shapeKindIdCount = shapeKindCount + booleanOperationCount;

constexpr ShapeKindId shapeKindId(ShapeKind kind) { return static_cast<ShapeKindId>(kind); }
constexpr ShapeKindId shapeKindId(BooleanOperation operation) {
  return static_cast<ShapeKindId>(shapeKindCount + static_cast<int>(operation));
}
// "cube", ..., "mesh", "union", "intersection", "difference".
std::string_view shapeKindIdName(ShapeKindId id);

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
  std::array<std::uint64_t, shapeKindIdCount> intersectionTests{};
  std::array<std::uint64_t, shapeKindIdCount> intersectionHits{};
  std::uint64_t shadowRaysBlocked = 0;  // feelers stopped by an opaque surface
  std::uint64_t weightCutoffs = 0;      // secondary rays not traced: weight below 1/255
  std::uint64_t depthCutoffs = 0;       // secondary rays not spawned: maxRecursionDepth reached
  std::uint64_t budgetCutoffs = 0;      // secondary rays not traced: the camera ray's tree used
                                        // its budget (render/ray_tree_budget.hpp)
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
  double seconds = 0.0;     // wall-clock time of the render
  // CPU time of the threads that rendered, all together (CLOCK_THREAD_CPUTIME_ID of each over
  // its tiles), and how many there were: POV-Ray's "using N thread(s) with S CPU-seconds total".
  double cpuSeconds = 0.0;
  int threads = 0;
  ThreadCounters counters;

  std::uint64_t rays(RayKind kind) const { return counters.rays[static_cast<int>(kind)]; }
  std::uint64_t totalRays() const;
  // The shape kinds and Booleans with at least one test, in id order (ShapeKind's, then union,
  // intersection, difference): a fixed order, as POV-Ray's table of shapes.
  std::vector<ShapeIntersectionCounts> intersectionsByShape() const;
};

// The statistics as a block of text laid out like POV-Ray's render statistics.
std::string formatStatistics(const RenderStatistics& statistics);

}  // namespace hillray
