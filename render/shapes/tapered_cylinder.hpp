#pragma once
// Hill's generic tapered cylinder: axis +z from z = 0 (radius 1) to z = 1 (radius s), the
// wall x^2 + y^2 = (1 + (s - 1) z)^2, closed by the base disk at z = 0 (facing -z) and, when
// s > 0, the cap disk of radius s at z = 1 (facing +z). s = 1 is Hill's `cylinder`, s = 0 his
// `cone` (no cap: the wall closes at the apex (0, 0, 1)).

#include "render/shapes/shape.hpp"

#include <algorithm>

namespace hillray {

// The ray origin the tapered shapes (this one and the tapered tube) solve from. An origin
// outside the bounding sphere about (0, 0, 1/2), through the rims of radii 1 and smallRadius,
// moves along the ray to the point nearest that centre, and `shift` is added back to t. Every
// term of their quadratics is then of the size of the shape, whatever the distance of the
// origin, which is what the sphere's nearest-point discriminant achieves (Haines et al., Ray
// Tracing Gems ch. 7). Origins near the surface (spawned rays) are left where they are, so
// roots near t = 0 keep their full precision.
struct TaperedOrigin {
  Point3 origin;
  double shift = 0.0;
};
inline TaperedOrigin taperedShapeOrigin(const Ray& ray, double smallRadius) {
  const Point3 centre(0.0, 0.0, 0.5);
  const double boundingRadius2 = std::max(1.0, smallRadius * smallRadius) + 0.25;
  TaperedOrigin near{ray.origin, 0.0};
  if (glm::dot(near.origin - centre, near.origin - centre) > boundingRadius2) {
    near.shift = glm::dot(centre - near.origin, ray.direction) / glm::dot(ray.direction, ray.direction);
    near.origin += near.shift * ray.direction;
  }
  return near;
}

class TaperedCylinder final : public Shape {
 public:
  // Throws std::invalid_argument unless smallRadius is finite and >= 0, and `kind` is
  // taperedCylinder, cylinder (s = 1) or cone (s = 0).
  explicit TaperedCylinder(double smallRadius, ShapeKind kind = ShapeKind::taperedCylinder);

  bool intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const override;
  // Whether any crossing lies in (tMin, tMax): intersect()'s answer, without making the hit.
  bool occludes(const Ray& ray, double tMin, double tMax) const override;
  // Every hit from one solve (Shape::hitsInOrder).
  std::size_t hitsInOrder(const Ray& ray, double tMin, std::span<ShapeHit> hits) const override;
  Bounds3 objectBounds() const override;

  double smallRadius() const { return smallRadius_; }

 private:
  enum class Part { wall, base, cap };
  struct Candidate {
    double t = infinity;  // parameter along the (possibly shifted) ray
    Part part = Part::wall;
  };
  static constexpr int maxCandidates = 4;  // two wall roots (or rim crossings) and two disks
  struct Candidates {
    Candidate list[maxCandidates];
    Point3 origin;  // the shifted origin the ray was solved from
    double shift = 0.0;
  };
  // With anyWillDo, it may stop at the first part that gives one (enough for occludes).
  int findCandidates(const Ray& ray, double tMin, double tMax, Candidates& found,
                     bool anyWillDo) const;
  void makeHit(const Ray& ray, const Candidates& found, const Candidate* nearest,
               ShapeHit& hit) const;

  double smallRadius_;
};

}  // namespace hillray
