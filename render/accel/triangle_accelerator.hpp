#pragma once
// What finds the runs of a mesh's triangles a ray can meet: a closed list of two members with
// one interface (nearest, any, nearestPacket, anyPacket over the owner's exact tests, each
// giving the answer testing every triangle gives; groupCount, margin, memoryBytes):
// - TriangleRunList (triangle_run_list.hpp): every run's box tested in double, for meshes of
//   at most smallMeshRuns runs; Embree is never opened for them;
// - EmbreeTriangles (embree_triangles.hpp): Embree's BVH over the runs, for the rest.
// The owner holds a TriangleAccelerator and asks it through std::visit, so a member added to
// the variant without the interface is a build error.
//
// The line: a process pays about 8 ms of CPU and 300 fresh pages to open Embree, and a ray
// pays the run list's box tests, four runs to an AVX register, where Embree's traversal costs
// the float copy and a call into the library. Measured (docs/tracing-speed-meshes.md, "Small
// meshes without Embree"): per ray the two are level within the noise up to 64 runs (about 250
// triangles, one mask of runs), and the list falls behind past it (1.1-1.5 times Embree's time
// at 110-256 runs), while Embree's fixed cost is what a render of a small mesh cannot earn
// back. So up to 64 runs the list; a scene whose meshes are all that small never loads Embree.

#include "render/accel/embree_triangles.hpp"
#include "render/accel/triangle_run_list.hpp"

#include <cstdint>
#include <variant>
#include <vector>

namespace hillray {

using TriangleAccelerator = std::variant<TriangleRunList, EmbreeTriangles>;

// Which member a mesh takes: by its size (the line above), or one of them whatever the size
// (tests ask both of every mesh, whatever its size).
enum class TriangleAcceleratorChoice { bySize, runList, embree };

// (One 64-bit mask of runs met a ray: triangle_run_list.hpp.)
inline constexpr std::size_t smallMeshRuns = TriangleRunList::runsPerMask;

inline TriangleAccelerator makeTriangleAccelerator(const TriangleArrays& triangles, std::vector<std::uint32_t> starts,
                                                   TriangleAcceleratorChoice choice) {
  const std::size_t runs = starts.size() < 2 ? 0 : starts.size() - 1;
  const bool small = choice == TriangleAcceleratorChoice::runList ||
                     (choice == TriangleAcceleratorChoice::bySize && runs <= smallMeshRuns);
  if (small) return TriangleAccelerator(std::in_place_type<TriangleRunList>, triangles, std::move(starts));
  return TriangleAccelerator(std::in_place_type<EmbreeTriangles>, triangles, std::move(starts));
}

}  // namespace hillray
