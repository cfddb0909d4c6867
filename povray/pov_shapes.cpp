#include "povray/pov_shapes.hpp"

#include "povray/pov_format.hpp"
#include "render/shapes/convex_polyhedron.hpp"
#include "render/shapes/tapered_cylinder.hpp"
#include "render/shapes/tapered_tube.hpp"
#include "render/shapes/torus.hpp"

#include <sstream>
#include <stdexcept>

namespace hillray::pov {
namespace {

// A float32 as the double it equals: POV-Ray reads the double and stores it as the same float.
std::string exact(float value) { return number(double(value)); }

// The direction of POV-Ray's inside test for closed meshes: an extrusion's faces are
// vertical or horizontal, so a ray this way runs along none of them.
constexpr const char* insideVector = "<0.2718281828, 0.3141592654, 0.9109471>";

std::string floatVector(const glm::vec3& v) {
  return "<" + exact(v.x) + ", " + exact(v.y) + ", " + exact(v.z) + ">";
}

// POV's torus lies in its xz plane around y; Hill's in z = 0 around z. The rotation about x by
// +90 degrees takes y to z and z to -y; its columns are the images of x, y, z.
Mat4 yAxisToZAxis() {
  Mat4 m(1.0);
  m[1] = glm::dvec4(0.0, 0.0, 1.0, 0.0);
  m[2] = glm::dvec4(0.0, -1.0, 0.0, 0.0);
  return m;
}

std::string polyhedronOpening(const ConvexPolyhedron& solid, const std::string& indent) {
  std::ostringstream out;
  out << "intersection {  // " << shapeKindName(solid.kind()) << ": " << solid.faces().size()
      << " half-spaces n.p <= d\n";
  for (const HalfSpace& face : solid.faces()) {
    out << indent << "plane { " << vector(face.normal) << ", " << number(face.offset) << " }\n";
  }
  const Bounds3 box = solid.objectBounds();
  out << indent << "bounded_by { box { " << vector(box.lower) << ", " << vector(box.upper)
      << " } }\n";
  return out.str();
}

// Closed, as POV-Ray's cone and cylinder are without `open`: the base disk at z = 0 and
// (s > 0) the cap disk at z = 1.
std::string taperedCylinderOpening(const TaperedCylinder& tapered) {
  const double s = tapered.smallRadius();
  const std::string name(shapeKindName(tapered.kind()));
  return s == 1.0 ? "cylinder { <0, 0, 0>, <0, 0, 1>, 1  // " + name + "\n"
                  : "cone { <0, 0, 0>, 1, <0, 0, 1>, " + number(s) + "  // " + name + "\n";
}

// The tube as the tapered cylinder minus its hole: the hole is the inner wall's cone carried on
// past both ends (by delta, as far as its radii stay at least half their end values), so that
// POV-Ray cuts the annuli out of the outer cone's base and cap disks exactly, with no
// coincident surfaces; its own end disks lie outside the outer cone and show nowhere.
std::string taperedTubeOpening(const TaperedTube& tube, const std::string& indent) {
  const double s = tube.smallRadius();
  double delta = 1.0;
  while (tube.innerRadius(-delta) < 0.5 * tube.innerRadius(0.0) ||
         tube.innerRadius(1.0 + delta) < 0.5 * tube.innerRadius(1.0)) {
    delta /= 2.0;
  }
  std::ostringstream out;
  out << "difference {  // taperedTube " << number(s) << " " << number(tube.thickness())
      << ": the tapered cylinder minus its hole\n";
  if (s == 1.0) {
    out << indent << "cylinder { <0, 0, 0>, <0, 0, 1>, 1 }\n"
        << indent << "cylinder { <0, 0, " << number(-delta) << ">, <0, 0, " << number(1.0 + delta)
        << ">, " << number(tube.innerRadius(0.0)) << " }\n";
  } else {
    out << indent << "cone { <0, 0, 0>, 1, <0, 0, 1>, " << number(s) << " }\n"
        << indent << "cone { <0, 0, " << number(-delta) << ">, " << number(tube.innerRadius(-delta))
        << ", <0, 0, " << number(1.0 + delta) << ">, " << number(tube.innerRadius(1.0 + delta))
        << " }\n";
  }
  return out.str();
}

std::string meshOpening(const TriangleMesh& mesh, const MeshNames& meshes) {
  const std::string name(shapeKindName(mesh.kind()));
  const auto found = meshes.find(&mesh);
  if (found == meshes.end()) {
    throw std::invalid_argument("POV-Ray export: a " + name + " mesh that was not declared");
  }
  return "object { " + found->second + "  // " + name + ", " +
         std::to_string(mesh.triangleCount()) + " triangles\n";
}

}  // namespace

const TriangleMesh* meshOf(const Shape& shape) {
  return isTriangleMesh(shape.kind()) ? &static_cast<const TriangleMesh&>(shape) : nullptr;
}

ShapeText shapeText(const Shape& shape, const MeshNames& meshes, const std::string& indent) {
  ShapeText text;
  // Each kind is made by one class (render/shapes/shape.hpp), so the casts below are exact.
  switch (shape.kind()) {
    case ShapeKind::cube:
      text.opening = "box { <-1, -1, -1>, <1, 1, 1>\n";  // Hill's generic cube
      break;
    case ShapeKind::sphere:
      text.opening = "sphere { <0, 0, 0>, 1\n";  // Hill's generic sphere
      break;
    case ShapeKind::taperedCylinder:
    case ShapeKind::cylinder:
    case ShapeKind::cone:
      text.opening = taperedCylinderOpening(static_cast<const TaperedCylinder&>(shape));
      break;
    case ShapeKind::taperedTube:
      text.opening = taperedTubeOpening(static_cast<const TaperedTube&>(shape), indent);
      break;
    case ShapeKind::square:
      // A patch in z = 0 (no inside), closed explicitly by repeating the first corner.
      text.opening = "polygon { 5, <-1, -1, 0>, <1, -1, 0>, <1, 1, 0>, <-1, 1, 0>, <-1, -1, 0>\n";
      break;
    case ShapeKind::plane:
      text.opening = "plane { <0, 0, 1>, 0  // inside: z < 0\n";
      break;
    case ShapeKind::torus:
      text.opening = "torus { " + number(Torus::majorRadius) + ", " + number(Torus::minorRadius) +
                     "  // POV's axis y turned to Hill's z in the matrix\n";
      text.objectFix = yAxisToZAxis();
      break;
    case ShapeKind::tetrahedron:
    case ShapeKind::octahedron:
    case ShapeKind::dodecahedron:
    case ShapeKind::icosahedron:
    case ShapeKind::buckyball:
    case ShapeKind::diamond:
    case ShapeKind::polyhedron:
      text.opening = polyhedronOpening(static_cast<const ConvexPolyhedron&>(shape), indent);
      break;
    case ShapeKind::teapot:
    case ShapeKind::mesh:
    case ShapeKind::extrude:
      text.opening = meshOpening(static_cast<const TriangleMesh&>(shape), meshes);
      break;
  }
  return text;
}

std::string meshDeclaration(const TriangleMesh& mesh, const std::string& name) {
  const auto& positions = mesh.positions();
  const auto& normals = mesh.normals();
  const auto& triangles = mesh.triangles();
  std::ostringstream out;
  out << "#declare " << name << " = mesh2 {  // " << shapeKindName(mesh.kind()) << ": "
      << positions.size()
      << " vertices, " << normals.size() << " normals, " << triangles.size()
      << " triangles (float32, exact)\n";
  out << "  vertex_vectors { " << positions.size();
  for (const glm::vec3& p : positions) out << ",\n    " << floatVector(p);
  out << "\n  }\n";
  const bool withNormals = !normals.empty();
  if (withNormals) {
    out << "  normal_vectors { " << normals.size();
    for (const glm::vec3& n : normals) out << ",\n    " << floatVector(n);
    out << "\n  }\n";
  }
  out << "  face_indices { " << triangles.size();
  for (const MeshData::Triangle& t : triangles) {
    out << ",\n    <" << t.vertex[0] << ", " << t.vertex[1] << ", " << t.vertex[2] << ">";
  }
  out << "\n  }\n";
  if (withNormals) {
    out << "  normal_indices { " << triangles.size();
    for (const MeshData::Triangle& t : triangles) {
      const bool flat = t.normal[0] < 0 || t.normal[1] < 0 || t.normal[2] < 0;
      if (flat) {
        out << ",\n    <0, 0, 0>";  // three equal normals: POV-Ray shades it flat
      } else {
        out << ",\n    <" << t.normal[0] << ", " << t.normal[1] << ", " << t.normal[2] << ">";
      }
    }
    out << "\n  }\n";
  }
  if (mesh.kind() == ShapeKind::extrude) {
    // Closed by construction: a solid for POV-Ray's Booleans, whose inside test counts the
    // crossings of a ray this way (one no face or edge of the prism lines up with).
    out << "  inside_vector " << insideVector << "\n";
  }
  out << "}\n\n";
  return out.str();
}

}  // namespace hillray::pov
