#pragma once
// A UV sphere as a mesh, for the mesh tests: the closed sphere of radius 1 about the origin,
// `slices` round its axis (y) by `stacks` from pole to pole, the poles fans of slivers round
// one vertex each; with `smooth`, a normal per vertex (the radial one), else flat.

#include "render/shapes/triangle_mesh.hpp"

namespace hillray::testing_support {

MeshData uvSphere(int slices, int stacks, bool smooth = false);

}  // namespace hillray::testing_support
