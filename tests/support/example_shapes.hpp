#pragma once
// One shape of every kind, for the tests that must cover the whole family (the shape contract
// test, the POV-Ray export of every kind). The switch behind exampleShape names every
// ShapeKind, so a new kind does not build (-Werror=switch) until it has its example here.

#include "render/shapes/shape.hpp"

#include <memory>
#include <ostream>

namespace hillray {

// GoogleTest prints a kind by its name (test names, failed comparisons).
inline void PrintTo(ShapeKind kind, std::ostream* out) { *out << shapeKindName(kind); }

}  // namespace hillray

namespace hillray::testing_support {

// A shape of `kind` as a scene would have it: the generic shapes, the built-in solids and the
// teapot as the interpreter makes them; a tapered cylinder of small radius 0.4; an irregular
// convex polyhedron (a box with one corner cut off, and a redundant face); a closed smooth
// mesh (an icosphere of 320 triangles on the unit sphere, radial normals); a tapered tube of
// small radius 0.6 and thickness 0.15; an extruded arch (a strip that is not convex, wound
// clockwise, with a pointed end).
std::shared_ptr<const Shape> exampleShape(ShapeKind kind);

}  // namespace hillray::testing_support
