#pragma once
// POV-Ray 3.7's solid noise: the lattice noise its `wood` and `marble` patterns (through
// render/textures/turbulence.hpp) are built from, computed as POV-Ray 3.7.0.10 computes it
// (source/backend/texture/texture.cpp, Noise and DNoise), operation for operation in double
// precision, so that the values are bit-identical to POV-Ray's on the same machine.
//
// The space is cut into unit cells at the integers. Each lattice point L carries, from the
// tables of render/textures/noise_lattice.hpp picked by a hash of its coordinates, an offset
// a_L and a gradient g_L, and contributes the linear function a_L/2 + g_L.(p - L); the eight
// corners of p's cell are blended with the smooth weights w(t) = 3t^2 - 2t^3 of p's offsets in
// the cell (trilinear blending along w). Lattice coordinates repeat every 4096 cells.
//
// * latticeNoise(p): that blend, mapped from its range (measured by POV-Ray's authors as
//   [-1.05242, 0.988997]) onto [0, 1] and clamped: POV-Ray's `noise_generator 2`
//   ("range-corrected"), the default of a `#version 3.7` scene.
// * latticeNoiseVector(p): POV-Ray's vector noise (DNoise): three such blends, with the next
//   two gradients of each corner's table slot, not range-corrected (each component roughly
//   in [-1, 1]). It is the same for every noise_generator.
//
// The corners are summed in POV-Ray's order (which differs between the two), and
// render/CMakeLists.txt compiles this file without fused multiply-adds, as Debian's POV-Ray
// is compiled (plain x86-64), so that every rounding happens where POV-Ray's does.

#include "render/geometry.hpp"

namespace hillray {

double latticeNoise(const Point3& p);
Vec3 latticeNoiseVector(const Point3& p);

}  // namespace hillray
