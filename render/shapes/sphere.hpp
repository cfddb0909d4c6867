#pragma once
// Hill's generic sphere: radius 1 about the origin.

#include "render/shapes/shape.hpp"

namespace hillray {

class Sphere final : public Shape {
 public:
  Sphere() : Shape(ShapeKind::sphere) {}

  bool intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const override;
  // intersect()'s verdict without the hit point and its normal.
  bool occludes(const Ray& ray, double tMin, double tMax) const override;
  // occludes() for shadow feelers in packets: four rays to an AVX register where the
  // processor has AVX (ray_lanes.hpp), each lane's answer occludes()'s bit for bit; ray by ray
  // elsewhere.
  std::uint32_t occludesPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                               std::uint32_t lanes) const override;
  Bounds3 objectBounds() const override { return Bounds3{Point3(-1.0), Point3(1.0)}; }
};

}  // namespace hillray
