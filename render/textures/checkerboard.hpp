#pragma once
// Hill's checkerboard (texture -1): a 3D checkerboard in the object's own space
// (render/textures/solid_texture.hpp has what every solid texture shares):
//
//   cell(p) = (floor(p.x / sx + e), floor(p.y / sy + e), floor(p.z / sz + e))
//   value(p) = 1 where the sum of cell(p)'s three indices is even, k where it is odd
//
// so the odd cells show the material k times darker. It is POV-Ray 3.7's `checker` pattern,
// which it exports as (povray/pov_material.cpp), tolerance e included: POV-Ray adds
// e = 1e-10 (in cell units) to each coordinate before the floor, so a face lying on a cell
// boundary (the generic cube's faces at +-1, a cylinder's cap at z = 1, the plane z = 0 with
// cells of 1, 0.5, 0.25, ...) shows the cell on the boundary's upper side everywhere: the
// cell in front of a face whose outside is up an axis, the cell behind one whose outside is
// down it. Only points within rounding of a boundary minus e can fall either way.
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

// POV-Ray 3.7's checker adds this to each cell coordinate before taking its floor (measured
// with povray 3.7.0.10: a point 0.99e-10 below a boundary takes the upper cell, 1.01e-10 below
// the lower one).
inline constexpr double checkerBoundaryTolerance = 1e-10;

struct Checkerboard {
  Vec3 cellSize{1.0};
  double oddFactor = 0.5;

  static Checkerboard fromParameters(const std::vector<double>& parameters);
  static std::optional<std::string> parametersProblem(const std::vector<double>& parameters);
  double value(const Point3& objectPoint) const;
};

}  // namespace hillray
