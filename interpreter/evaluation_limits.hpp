#pragma once
// Bounds on what one scene may make the interpreter do, so that no input (a runaway loop, a
// recursion, a Boolean chain a million deep) can hang it, overflow its stack or exhaust the
// machine's memory. Each is far above what a real scene needs; exceeding one is an error at
// the statement that crossed it.

#include <cstddef>

namespace hillray::limits {

// Nested `use` (a cycle is caught at once by name; this stops runaway depth through
// parameterised definitions).
inline constexpr std::size_t maxUseDepth = 256;
// Nested `include`.
inline constexpr std::size_t maxIncludeDepth = 64;
// Statements executed, loop iterations included: about a few seconds of work.
inline constexpr std::size_t maxStatementsExecuted = 50'000'000;
// Objects in the scene graph: each costs a few hundred bytes, so this is about 1 GB.
inline constexpr std::size_t maxObjects = 2'000'000;
// Booleans nested in Booleans: the scene graph is walked recursively.
inline constexpr std::size_t maxBooleanDepth = 256;
// Transforms saved by `push` and not yet popped: each costs about 270 bytes, so this is about
// 27 MB (Hill's scenes push a few deep).
inline constexpr std::size_t maxPushDepth = 100'000;
// `include` statements executed in one scene, a file included again counted again.
inline constexpr std::size_t maxIncludes = 100'000;
// The text of the files included, each file counted once however often it is included (it is
// read and parsed once): what they keep alive while the scene exists is a few times this.
inline constexpr std::size_t maxIncludedBytes = std::size_t{256} << 20;

// Faces of one `polyhedron`: its corners are found by clipping a box by each face in turn,
// O(n^2) in the faces (render/shapes/half_space_intersection.hpp): 2000 faces take about
// 0.5 s, 5000 about 3 s.
inline constexpr std::size_t maxPolyhedronFaces = 5'000;

}  // namespace hillray::limits

namespace hillray {

// The limits one evaluation applies that a caller may lower: the ones above, or smaller ones
// where a caller must finish every input in milliseconds (the fuzz targets, fuzz/) or a test
// must reach one without writing 256 MB. The messages name the limit applied.
struct EvaluationLimits {
  std::size_t statementsExecuted = limits::maxStatementsExecuted;
  std::size_t objects = limits::maxObjects;
  std::size_t includedBytes = limits::maxIncludedBytes;
};

}  // namespace hillray
