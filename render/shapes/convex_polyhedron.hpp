#pragma once
// A convex polyhedron given as the intersection of half-spaces, hit by Cyrus-Beck clipping
// against its face planes: the lecture's loop over N planes, of which the cube is the
// six-plane case. Hill loaded such solids from .3vn files; hillray builds the named ones in
// (render/shapes/platonic_solids.hpp) and the `polyhedron { face ... }` statement makes others.

#include "render/shapes/shape.hpp"

#include <vector>

namespace hillray {

// The closed half-space dot(normal, p) <= offset; `normal` points out of the solid and may
// have any length > 0.
struct HalfSpace {
  Vec3 normal{0.0};
  double offset = 0.0;
};

class ConvexPolyhedron final : public Shape {
 public:
  // Throws std::invalid_argument (with a message fit to show the user) for fewer than four
  // faces, a zero or non-finite normal, a non-finite offset, or half-spaces whose intersection
  // is empty, encloses no volume, or is unbounded; and for a kind that is not a polyhedron's
  // (tetrahedron ... diamond, polyhedron).
  ConvexPolyhedron(ShapeKind kind, std::vector<HalfSpace> faces);

  bool intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const override;
  // The box of the vertices, widened by their computation's tolerance.
  Bounds3 objectBounds() const override { return bounds_; }

  // The faces as given, rescaled to unit normals (offset = signed distance of the plane from
  // the origin). Redundant half-spaces, which touch the solid nowhere, are kept.
  const std::vector<HalfSpace>& faces() const { return faces_; }
  // The corners: the points where three or more face planes meet on the solid, each once.
  const std::vector<Point3>& vertices() const { return vertices_; }

 private:
  std::vector<HalfSpace> faces_;
  std::vector<Point3> vertices_;
  Bounds3 bounds_;
};

}  // namespace hillray
