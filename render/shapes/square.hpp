#pragma once
// Hill's generic square: the face z = 0, |x| <= 1, |y| <= 1, normal +z.

#include "render/shapes/shape.hpp"

namespace hillray {

class Square final : public Shape {
 public:
  Square() : Shape(ShapeKind::square) {}

  bool intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const override;
  Bounds3 objectBounds() const override { return Bounds3{Point3(-1, -1, 0), Point3(1, 1, 0)}; }
};

}  // namespace hillray
