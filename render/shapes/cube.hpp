#pragma once
// Hill's generic cube, corners (+-1, +-1, +-1), hit by Cyrus-Beck clipping against its six
// face planes (the seed lecture, and Hill's figure 14.23).

#include "render/shapes/shape.hpp"

namespace hillray {

class Cube final : public Shape {
 public:
  Cube() : Shape(ShapeKind::cube) {}

  bool intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const override;
  // intersect()'s verdict without the hit point and its normal.
  bool occludes(const Ray& ray, double tMin, double tMax) const override;
  Bounds3 objectBounds() const override { return Bounds3{Point3(-1.0), Point3(1.0)}; }
};

}  // namespace hillray
