#pragma once
// Hill's checkerboard (texture -1): a 3D checkerboard in the object's own space
// (render/textures/solid_texture.hpp has what every solid texture shares):
//
//   cell(p) = (floor(p.x / sx), floor(p.y / sy), floor(p.z / sz))
//   value(p) = 1 where the sum of cell(p)'s three indices is even, k where it is odd
//
// so the odd cells show the material k times darker. It exports as a POV-Ray `checker`
// pigment (povray/pov_material.cpp).
//
// `parameters n p1 .. pn` sets it up, by count:
//   n = 0: the defaults, cubic cells of edge 1 and k = 0.5
//   n = 1: s            cubic cells of edge s
//   n = 2: s k          and the odd cells' factor k
//   n = 3: sx sy sz     cells of edges sx, sy, sz
//   n = 4: sx sy sz k
// An edge must be a positive finite number and k finite; parametersProblem says what is wrong
// with a list not of this form (the interpreter warns with it), and such a list gives the
// defaults. With the default edge 1 the generic cube shows 2 x 2 cells a face, the sphere 8
// octants.

#include <optional>
#include <string>
#include <vector>

#include "render/geometry.hpp"

namespace hillray {

inline constexpr int checkerboardTexture = -1;

struct Checkerboard {
  Vec3 cellSize{1.0};
  double oddFactor = 0.5;

  static Checkerboard fromParameters(const std::vector<double>& parameters);
  static std::optional<std::string> parametersProblem(const std::vector<double>& parameters);
  double value(const Point3& objectPoint) const;
};

}  // namespace hillray
