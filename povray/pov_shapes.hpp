#pragma once
// Hill's generic shapes as POV-Ray 3.7 objects in the same object space (sdl.md's generic
// forms; povray-reference.md 6.2-6.4), so that the object's composed world matrix can follow
// unchanged as `matrix <...>`.
//
//   cube               box { <-1,-1,-1>, <1,1,1> }
//   sphere             sphere { <0,0,0>, 1 }
//   taperedCylinder s  cone { <0,0,0>, 1, <0,0,1>, s }    closed (POV's default): base and cap
//   cylinder           cylinder { <0,0,0>, <0,0,1>, 1 }   disks as Hill's; s = 0 ends in the apex
//   cone               cone { <0,0,0>, 1, <0,0,1>, 0 }
//   taperedTube s w    difference { cone { <0,0,0>, 1, <0,0,1>, s } cone { the hole, carried
//                      past both ends } } (cylinders for s = 1): the annuli cut exactly
//   square             polygon { 5, <-1,-1,0>, <1,-1,0>, <1,1,0>, <-1,1,0>, <-1,-1,0> }
//   plane              plane { <0,0,1>, 0 }              inside is z < 0, as Hill's half-space
//   torus              torus { 1, 0.2 }, whose axis is POV's y, turned by the exact rotation
//                      that takes y to z (folded into the matrix: `rotate x*90` would bring
//                      cos(90 degrees) = 6e-17 into it)
//   convex polyhedra   intersection { plane { n_i, d_i } ... bounded_by { box { lo, hi } } }
//                      (unit outward normals, offsets as ConvexPolyhedron::faces() holds them;
//                      bounded_by keeps the oblique planes from making it infinite)
//   meshes, teapot     a #declared mesh2 with the float32 data, instanced by `object { NAME }`
//   extrude            the same, with an inside_vector: a closed solid for POV-Ray's Booleans

#include "render/geometry.hpp"
#include "render/shapes/shape.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <map>
#include <string>

namespace hillray::pov {

// The name each mesh is #declared under (meshDeclaration), one per TriangleMesh instance.
using MeshNames = std::map<const TriangleMesh*, std::string>;

struct ShapeText {
  std::string opening;      // "box { ...\n": the object up to its modifiers (no closing brace)
  Mat4 objectFix{1.0};      // POV's object space to Hill's: right-multiplies the world matrix
};

// Every ShapeKind has its text (a switch the compiler checks). Throws std::invalid_argument
// for a mesh not in `meshes`. `indent` prefixes the lines inside the object (polyhedron planes).
ShapeText shapeText(const Shape& shape, const MeshNames& meshes, const std::string& indent);

// The shape as the triangle mesh it is (the teapot, a mesh file's), or null.
const TriangleMesh* meshOf(const Shape& shape);

// `#declare NAME = mesh2 { vertex_vectors ... normal_vectors ... face_indices ...
// normal_indices ... }` with every float32 value written exactly. A flat triangle (normal
// index -1) gets the same normal index at its three corners, which POV-Ray makes flat
// (povray-reference.md 6.4: equal normals give a flat triangle); with no normals at all the
// normal sections are left out.
std::string meshDeclaration(const TriangleMesh& mesh, const std::string& name);

}  // namespace hillray::pov
