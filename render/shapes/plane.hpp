#pragma once
// Hill's generic plane: the whole plane z = 0, normal +z.

#include "render/shapes/shape.hpp"

namespace hillray {

class Plane final : public Shape {
 public:
  Plane() : Shape(ShapeKind::plane) {}

  bool intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const override;
  // Infinite in x and y, flat in z. Scene::worldBounds leaves non-finite bounds out of the
  // scene's frame; SceneIntersector's slab test accepts them (tests/render/plane_test.cpp).
  Bounds3 objectBounds() const override {
    return Bounds3{Point3(-infinity, -infinity, 0.0), Point3(infinity, infinity, 0.0)};
  }
};

}  // namespace hillray
