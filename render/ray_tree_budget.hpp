#pragma once
// The bound on a camera ray's tree of reflected and refracted rays. Hill's (and POV-Ray's)
// weight cut-off, 1/255, ends a path whose weight (the product of the reflectivities and
// transparencies along it) has fallen below it; but a material that both reflects and refracts
// with weights near 1 keeps every path above it, and the tree doubles at each level: at
// maxRecursionDepth 64, 2^64 rays for one pixel. So each camera ray has a budget of rays its
// tree may trace, shared at each surface between the mirror and the refracted ray in
// proportion to their weights: a scene within the budget renders exactly as before, and one
// beyond it is finite, its smallest-weight branches cut first, each cut counted
// ("budget" in --stats). The interpreter warns when a material can outgrow the budget
// (docs/language.md).

#include <cstdint>

namespace hillray {

// Rays one camera ray's tree may trace (itself included): 2^16, so a tree of full weight is
// still 16 levels deep, and 257 times what a two-branch tree whose weights halve at each level
// (r = t = 0.5: 255 rays above 1/255) reaches at any depth.
inline constexpr std::int64_t maxRaysPerCameraRay = 65536;

// How many rays a tree spawned at surfaces of this one material could hold, down to
// maxRecursionDepth levels, counting only the rays whose weight stays at or above the cut-off
// (reflectivity r and transparency t are the weights of the two children; either is 0 when
// the material does not trace that ray). Saturates at 2^62.
std::int64_t rayTreeSize(double reflectivity, double transparency, int maxRecursionDepth);

}  // namespace hillray
