#pragma once
// The course code's tapered tube (`taperedTube s w`): Hill's tapered cylinder (axis +z, radius
// 1 at z = 0, s at z = 1) with a coaxial hole, so that its wall is w thick. Both walls keep the
// taper k = s - 1, and both radii are reduced by w at each end:
//
//   outer wall  x^2 + y^2 = (1 + k z)^2           0 <= z <= 1, facing away from the axis
//   inner wall  x^2 + y^2 = (1 - w + k z)^2       0 <= z <= 1, facing the axis
//   base        z = 0,  1 - w <= rho <= 1          facing -z
//   cap         z = 1,  s - w <= rho <= s          facing +z
//
// (rho = sqrt(x^2 + y^2)). The thickness is measured across the axis, as the radii are given,
// not perpendicular to a sloping wall. 0 < w < min(1, s): the hole is open at both ends and
// every radius is positive, so neither wall reaches its apex.

#include "render/shapes/shape.hpp"
#include "render/shapes/tapered_cylinder.hpp"  // TaperedOrigin

namespace hillray {

class TaperedTube final : public Shape {
 public:
  // Throws std::invalid_argument unless smallRadius and thickness are finite numbers with
  // 0 < thickness < min(1, smallRadius).
  TaperedTube(double smallRadius, double thickness);

  bool intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const override;
  // Whether any crossing lies in (tMin, tMax): intersect()'s answer, without making the hit.
  bool occludes(const Ray& ray, double tMin, double tMax) const override;
  std::size_t hitsInOrder(const Ray& ray, double tMin, std::span<ShapeHit> hits) const override;
  // A packet's lanes two rays at a time where the processor has AVX (both rays' walls solved
  // together, taperedWallRootsOfTwoRays): each lane's answer is intersect()'s or occludes()'s
  // bit for bit.
  std::uint32_t intersectPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                std::uint32_t lanes, std::span<ShapeHit> hits) const override;
  std::uint32_t occludesPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                               std::uint32_t lanes) const override;
  Bounds3 objectBounds() const override;

  double smallRadius() const { return smallRadius_; }
  double thickness() const { return thickness_; }

  // The radius of the outer and the inner wall at height z: 1 + k z and (1 - w) + k z, as
  // intersect() computes them.
  double outerRadius(double z) const { return 1.0 + taper() * z; }
  double innerRadius(double z) const { return innerBaseRadius() + taper() * z; }

 private:
  enum class Part { outerWall, innerWall, base, cap };
  struct Candidate {
    double t = infinity;  // parameter along the (possibly shifted) ray
    Part part = Part::outerWall;
  };
  // Two roots per wall and one per annulus.
  static constexpr int maxCandidates = 6;
  struct Candidates {
    Candidate list[maxCandidates];
    Point3 origin;  // the shifted origin the ray was solved from
    double shift = 0.0;
  };
  // What a solve starts from: the origin near the shape and the quadratics' a, and the walls'
  // roots where they were solved beforehand (wallRoots, as taperedWallRootsTogether gives them,
  // with its mask in realWalls; null: findCandidates solves them).
  struct Start {
    TaperedOrigin near;
    double a = 0.0;
    const double* wallRoots = nullptr;
    unsigned realWalls = 0;
  };
  Start startOf(const Ray& ray) const;
  // With anyWillDo, it may stop at the first part that gives one (enough for occludes).
  int findCandidates(const Ray& ray, double tMin, double tMax, Candidates& found,
                     bool anyWillDo) const;
  // The same from a start made beforehand (a packet's).
  int findCandidates(const Ray& ray, const Start& start, double tMin, double tMax,
                     Candidates& found, bool anyWillDo) const;
  // Both forms' body, inlined into each (tapered_tube.cpp): the one-ray form keeps the
  // origin and a in registers, as before there were two.
  int candidatesFrom(const Ray& ray, const Start& start, double tMin, double tMax,
                     Candidates& found, bool anyWillDo) const;
  // each(i, start) for every lane i of `lanes` in order, the lanes taken two at a time and
  // their walls solved together where both have a != 0 (only called where the processor has
  // AVX).
  template <class Each>
  void lanesInPairs(std::span<const Ray> rays, std::uint32_t lanes, Each&& each) const;
  void makeHit(const Ray& ray, const Candidates& found, const Candidate* nearest,
               ShapeHit& hit) const;

  double taper() const { return smallRadius_ - 1.0; }
  double innerBaseRadius() const { return 1.0 - thickness_; }

  double smallRadius_;
  double thickness_;
};

}  // namespace hillray
