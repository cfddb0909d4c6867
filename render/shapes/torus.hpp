#pragma once
// Hill's generic torus, as GLUT's glutSolidTorus(0.2, 1.0): a tube of radius 0.2 around the
// circle of radius 1 about the z axis in the plane z = 0. Implicitly,
//   (x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2) = 0,   R = 1, r = 0.2,
// a quartic along a ray, solved by render/shapes/quartic.hpp.

#include "render/shapes/shape.hpp"

namespace hillray {

class Torus final : public Shape {
 public:
  static constexpr double majorRadius = 1.0;  // of the tube's centre circle
  static constexpr double minorRadius = 0.2;  // of the tube

  Torus() : Shape(ShapeKind::torus) {}

  bool intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const override;
  Bounds3 objectBounds() const override {
    constexpr double outer = majorRadius + minorRadius;
    return Bounds3{Point3(-outer, -outer, -minorRadius), Point3(outer, outer, minorRadius)};
  }
};

}  // namespace hillray
