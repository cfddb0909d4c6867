#pragma once
// Helpers for the generated hard-case suite (tests/hard_cases/): placements made of inexact
// rotations, one-object scenes, and the flat faces of every shape that has them. Each family
// of the suite is one file; each builds its cases from the closed list of shape kinds
// (allShapeKinds) rather than naming instances, so a new kind is covered when it is added.

#include "render/intersection.hpp"
#include "render/scene.hpp"
#include "render/shapes/convex_polyhedron.hpp"
#include "render/shapes/shape.hpp"
#include "render/shapes/tapered_cylinder.hpp"
#include "render/shapes/triangle_mesh.hpp"
#include "tests/support/example_shapes.hpp"
#include "tests/support/scene_objects.hpp"

#include <cmath>
#include <memory>
#include <vector>

namespace hillray::hard_cases {

inline Scene sceneOf(std::vector<SceneObject> objects) {
  Scene scene;
  scene.objects = std::move(objects);
  return scene;
}

// The shape under `worldFromObject`, with the default material.
inline SceneObject placed(std::shared_ptr<const Shape> shape, const Transform& worldFromObject) {
  return testing_support::object(std::move(shape), worldFromObject);
}

// The rotation taking unit vector `from` to unit vector `to` about their cross product, by
// Transform::rotate (degrees, rounded as the interpreter rounds a user's `rotate`).
inline Transform rotationTaking(const Vec3& from, const Vec3& to) {
  const Vec3 axis = glm::cross(from, to);
  const double cosine = glm::clamp(glm::dot(from, to), -1.0, 1.0);
  if (glm::dot(axis, axis) == 0.0) {
    if (cosine > 0.0) return Transform();
    // Opposite: half a turn about any axis perpendicular to `from`.
    const Vec3 other = std::abs(from.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    return Transform::rotate(180.0, glm::cross(from, other));
  }
  return Transform::rotate(std::acos(cosine) * (180.0 / M_PI), axis);
}

inline Vec3 worldAxis(int axis) {
  Vec3 e(0.0);
  e[axis] = 1.0;
  return e;
}

// A flat face of a shape in its object space: a point on it (its centroid), its outward unit
// normal, and points well inside it to aim rays at.
struct FlatFace {
  Point3 centre;
  Vec3 normal;
  std::vector<Point3> inside;
};

inline FlatFace faceThrough(const Vec3& normal, const std::vector<Point3>& corners) {
  Point3 centre(0.0);
  for (const Point3& corner : corners) centre += corner;
  centre /= double(corners.size());
  FlatFace face{centre, glm::normalize(normal), {centre}};
  for (const Point3& corner : corners) face.inside.push_back(centre + 0.7 * (corner - centre));
  return face;
}

inline FlatFace squareFace(const Point3& centre, const Vec3& normal, const Vec3& u, const Vec3& v,
                           double halfSize) {
  std::vector<Point3> corners;
  for (double a : {-1.0, 1.0})
    for (double b : {-1.0, 1.0}) corners.push_back(centre + halfSize * (a * u + b * v));
  return faceThrough(normal, corners);
}

// Every flat face of `shape` (for a mesh, every `meshStride`-th triangle); none for the shapes
// without flat faces (sphere, torus) and for those that need not be convex (the teapot, the
// tapered tube with its hole, an extrusion such as an arch), which may shade their own faces.
inline std::vector<FlatFace> flatFacesOf(const Shape& shape, int meshStride = 16) {
  std::vector<FlatFace> faces;
  const Vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  switch (shape.kind()) {
    case ShapeKind::cube:
      for (int axis = 0; axis < 3; ++axis) {
        for (double sign : {-1.0, 1.0}) {
          const Vec3 n = sign * worldAxis(axis);
          faces.push_back(squareFace(Point3(n), n, worldAxis((axis + 1) % 3), worldAxis((axis + 2) % 3), 1.0));
        }
      }
      break;
    case ShapeKind::square:
    case ShapeKind::plane: faces.push_back(squareFace(Point3(0.0), z, x, y, 1.0)); break;
    case ShapeKind::taperedCylinder:
    case ShapeKind::cylinder:
    case ShapeKind::cone: {
      const double s = static_cast<const TaperedCylinder&>(shape).smallRadius();
      faces.push_back(squareFace(Point3(0.0), -z, x, y, 0.6));  // the base disk
      if (s > 0.0) faces.push_back(squareFace(Point3(0, 0, 1), z, x, y, 0.6 * s));
      break;
    }
    case ShapeKind::tetrahedron:
    case ShapeKind::octahedron:
    case ShapeKind::dodecahedron:
    case ShapeKind::icosahedron:
    case ShapeKind::buckyball:
    case ShapeKind::diamond:
    case ShapeKind::polyhedron: {
      const auto& solid = static_cast<const ConvexPolyhedron&>(shape);
      for (const HalfSpace& plane : solid.faces()) {
        std::vector<Point3> corners;
        for (const Point3& vertex : solid.vertices()) {
          if (std::abs(glm::dot(plane.normal, vertex) - plane.offset) <= 1e-9) corners.push_back(vertex);
        }
        if (corners.size() >= 3) faces.push_back(faceThrough(plane.normal, corners));
      }
      break;
    }
    case ShapeKind::mesh: {
      const auto& mesh = static_cast<const TriangleMesh&>(shape);
      for (std::size_t i = 0; i < mesh.triangleCount(); i += std::size_t(meshStride)) {
        const MeshData::Triangle& triangle = mesh.triangles()[i];
        std::vector<Point3> corners;
        for (std::uint32_t vertex : triangle.vertex) corners.push_back(Point3(mesh.positions()[vertex]));
        faces.push_back(faceThrough(glm::cross(corners[1] - corners[0], corners[2] - corners[0]), corners));
      }
      break;
    }
    case ShapeKind::sphere:
    case ShapeKind::torus:
    case ShapeKind::teapot:
    case ShapeKind::taperedTube:
    case ShapeKind::extrude: break;
  }
  return faces;
}

// Inexact rotations that end by taking the direction `from` onto `to`: straight (Rodrigues about
// their cross product), through the neighbouring axis and a third of a turn about (1, 1, 1)
// (which carries x to y, y to z, z to x: the issue's `rotate 120 1 1 1`), and with a rotation
// and its undoing in front (`rotate 10 1 1 1 rotate -10 1 1 1`, and an odd axis).
inline std::vector<Transform> inexactRotationsTaking(const Vec3& from, int toAxis, double side) {
  const Vec3 to = side * worldAxis(toAxis);
  const Vec3 before = side * worldAxis((toAxis + 2) % 3);
  const Transform third = Transform::rotate(120.0, Vec3(1, 1, 1));
  const Vec3 odd(0.3, -0.7, 0.2);
  return {rotationTaking(from, to),
          third * rotationTaking(from, before),
          Transform::rotate(10, Vec3(1, 1, 1)) * Transform::rotate(-10, Vec3(1, 1, 1)) * rotationTaking(from, to),
          Transform::rotate(73, odd) * Transform::rotate(-73, odd) * third * rotationTaking(from, before)};
}

}  // namespace hillray::hard_cases
