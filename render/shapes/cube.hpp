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
  // The hits a Boolean gathers, from one chopping of the ray's line by the faces.
  std::size_t hitsInOrder(const Ray& ray, double tMin, std::span<ShapeHit> hits) const override;
  // Eight rays at a time where the processor has AVX-512, four where it has AVX
  // (ray_lanes.hpp), each lane's answer and hit bit for bit intersect()'s; ray by ray
  // elsewhere.
  std::uint32_t intersectPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                std::uint32_t lanes, std::span<ShapeHit> hits) const override;
  // The same for shadow feelers: each lane's answer occludes()'s.
  std::uint32_t occludesPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                               std::uint32_t lanes) const override;
  // The two entries as on a processor with AVX but not AVX-512 (ray by ray without AVX), for
  // tests.
  std::uint32_t intersectPacketFourAtATime(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                           std::uint32_t lanes, std::span<ShapeHit> hits) const;
  std::uint32_t occludesPacketFourAtATime(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                          std::uint32_t lanes) const;
  Bounds3 objectBounds() const override { return Bounds3{Point3(-1.0), Point3(1.0)}; }
};

}  // namespace hillray
