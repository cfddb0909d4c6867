#pragma once
// Hill's solid textures (sdl.md: `texture n`, negative n a solid texture). hillray implements
// the checkerboard, texture -1; other texture numbers leave the material untextured.
//
// THE CHECKERBOARD (texture -1). A 3D checkerboard in the object's own (generic) space, so it
// moves, turns and scales with the object:
//
//   cell(p) = (floor(p.x / sx), floor(p.y / sy), floor(p.z / sz))
//   value(p) = 1 where the sum of cell(p)'s three indices is even, k where it is odd
//
// The value is Hill's texture modulation: it scales the material's ambient and diffuse
// colours (not emissive, not specular), so the odd cells show the material k times darker.
// (One scalar on both keeps the checkerboard expressible as a POV-Ray `checker` pigment under
// the exporter's single-layer recipe, whose ambient follows the pigment: povray/pov_material.)
//
// `parameters n p1 .. pn` sets it up, by count:
//   n = 1: s            cubic cells of edge s            (default s = 1, k = 0.5)
//   n = 2: s k          and the odd cells' factor k
//   n = 3: sx sy sz     cells of edges sx, sy, sz
//   n = 4: sx sy sz k
// Any other count, and any edge that is not a positive finite number, is ignored (defaults).
// With the default edge 1 the generic cube shows 2 x 2 cells a face, the sphere 8 octants.
//
// The point p is the surface point pushed into the solid past its rounding-error bound, so a
// face lying exactly on a cell boundary (the cube's faces at +-1, the plane z = 0) takes the
// colour of the cell behind it everywhere, instead of flickering with the last bit of p.

#include "render/geometry.hpp"
#include "render/material.hpp"

#include <vector>

namespace hillray {

inline constexpr int checkerboardTexture = -1;

struct Checkerboard {
  Vec3 cellSize{1.0};
  double oddFactor = 0.5;

  static Checkerboard fromParameters(const std::vector<double>& parameters);
  double value(const Point3& objectPoint) const;
};

// The factor the material's texture applies to its ambient and diffuse colours at the
// object-space point (1 for no texture or one hillray does not implement).
double solidTextureValue(const Material& material, const Point3& objectPoint);

}  // namespace hillray
