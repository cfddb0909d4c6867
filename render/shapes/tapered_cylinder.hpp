#pragma once
// Hill's generic tapered cylinder: axis +z from z = 0 (radius 1) to z = 1 (radius s), the
// wall x^2 + y^2 = (1 + (s - 1) z)^2, closed by the base disk at z = 0 (facing -z) and, when
// s > 0, the cap disk of radius s at z = 1 (facing +z). s = 1 is Hill's `cylinder`, s = 0 his
// `cone` (no cap: the wall closes at the apex (0, 0, 1)).

#include "render/shapes/shape.hpp"

namespace hillray {

class TaperedCylinder final : public Shape {
 public:
  // Throws std::invalid_argument unless smallRadius is finite and >= 0, and `kind` is
  // taperedCylinder, cylinder (s = 1) or cone (s = 0).
  explicit TaperedCylinder(double smallRadius, ShapeKind kind = ShapeKind::taperedCylinder);

  bool intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const override;
  Bounds3 objectBounds() const override;

  double smallRadius() const { return smallRadius_; }

 private:
  double smallRadius_;
};

}  // namespace hillray
