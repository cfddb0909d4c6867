// Hard cases, family "grazing and tangent rays" on every curved shape: rays that touch the
// surface without entering it (tangent to a sphere, to a cylinder's or a cone's side, through
// the cone's apex side-on, along the top of the torus's tube) and rays that pass just inside
// or just outside it, by 2^-10 down to 2^-50 of the size, placed as they are and under an
// inexact rotation.
//   - a ray that touches is no hit (POV-Ray misses it too); before, it was a hit whose normal
//     was perpendicular to the ray, a pixel shaded edge-on (issue 15, "smaller"), on the torus
//     too (its quartic reported the double root);
//   - a ray that passes inside is a hit facing the ray (geometric normal . direction < 0);
//     one that passes outside is none.

#include "tests/hard_cases/hard_case_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

namespace hillray::hard_cases {
namespace {

// A line touching the shape at `touch`, running along `along`; `outwards` is the surface's
// normal there, so touch + e outwards passes outside and touch - e outwards inside.
struct Tangent {
  Point3 touch;
  Vec3 along;
  Vec3 outwards;
};

struct CurvedCase {
  ShapeKind kind;
  std::vector<Tangent> tangents;
};

std::vector<CurvedCase> curvedCases() {
  const Vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  return {
      {ShapeKind::sphere, {{{0, 1, 0}, x, y}, {{0, 0, 1}, y, z}, {{-1, 0, 0}, z, -x}}},
      // The side at x = 1 half way up, and at y = -1 a quarter up, across the axis.
      {ShapeKind::cylinder, {{{1, 0, 0.5}, y, x}, {{0, -1, 0.25}, x, -y}}},
      // Half way up, where the wall's radius is r = 1 + k / 2 (k = s - 1, rounded as the shape
      // rounds it) and its outward normal (1, 0, -k r).
      {ShapeKind::taperedCylinder, {{{1.0 + (0.4 - 1.0) * 0.5, 0, 0.5}, y,
                                     glm::normalize(Vec3(1, 0, -(0.4 - 1.0) * (1.0 + (0.4 - 1.0) * 0.5)))}}},
      // The cone's wall at height 1/2 has radius 1/2; its outward normal there is (1, 0, 1)/sqrt 2
      // in the plane y = 0, and the apex, seen side-on.
      {ShapeKind::cone, {{{0.5, 0, 0.5}, y, glm::normalize(Vec3(1, 0, 1))}, {{0, 0, 1}, x, z}}},
      // The top of the tube (z = 0.2) at x = 1, and its outer equator at y = 1.2.
      {ShapeKind::torus, {{{1, 0, 0.2}, y, z}, {{0, 1.2, 0}, x, y}}},
  };
}

class GrazingRays : public ::testing::TestWithParam<CurvedCase> {};

TEST_P(GrazingRays, TouchingMissesInsideHitsFacingOutsideMisses) {
  const CurvedCase& c = GetParam();
  const std::shared_ptr<const Shape> shape = testing_support::exampleShape(c.kind);
  int touchingHits = 0, insideMisses = 0, insideEdgeOn = 0, outsideHits = 0, rays = 0;
  std::string first;
  const Transform turn = Transform::rotate(37, {0.3, -0.7, 0.2});
  for (const bool turned : {false, true}) {
    const Transform worldFromObject = turned ? turn : Transform();
    const Scene scene = sceneOf({placed(shape, worldFromObject)});
    const SceneIntersector intersector(scene);
    for (const Tangent& tangent : c.tangents) {
      const auto cast = [&](const Point3& through) {
        const Point3 from = worldFromObject.applyToPoint(through - 5.0 * tangent.along);
        const Vec3 direction = worldFromObject.applyToVector(tangent.along);
        SurfaceInteraction hit;
        ++rays;
        const bool met = intersector.intersect(Ray{from, direction}, infinity, hit);
        return std::pair(met, met ? glm::dot(hit.geometricNormal, glm::normalize(direction)) : 0.0);
      };
      // Exactly touching is only exact before the rotation. (The torus's quartic reported its
      // double root as a hit before it kept only the roots where it changes sign.)
      if (!turned && cast(tangent.touch).first) {
        ++touchingHits;
        if (first.empty()) first = "touching ray hit";
      }
      for (int bits = 10; bits <= 50; bits += 4) {
        const double e = std::ldexp(1.0, -bits);
        const auto [inHit, inFacing] = cast(tangent.touch - e * tangent.outwards);
        // Passing inside a curved surface by e cuts a chord of about sqrt(e): met, facing.
        if (!inHit) {
          ++insideMisses;
          if (first.empty()) first = "inside ray missed at 2^-" + std::to_string(bits);
        } else if (!(inFacing < 0.0)) {
          ++insideEdgeOn;
          if (first.empty()) first = "inside ray hit edge-on at 2^-" + std::to_string(bits);
        }
        // Just outside by 2^-50 of the size, within the rounding of the ray: either way.
        if (cast(tangent.touch + e * tangent.outwards).first && bits < 50) {
          ++outsideHits;
          if (first.empty()) first = "outside ray hit at 2^-" + std::to_string(bits);
        }
      }
    }
  }
  EXPECT_EQ(touchingHits, 0) << first;
  EXPECT_EQ(insideEdgeOn, 0) << first;
  EXPECT_EQ(outsideHits, 0) << first;
  // Just inside by 2^-50 of the size, rounding may decide either way; by 2^-46 and more, never.
  EXPECT_LE(insideMisses, int(2 * c.tangents.size())) << first << " (of " << rays << ")";
}

INSTANTIATE_TEST_SUITE_P(EveryCurvedShape, GrazingRays, ::testing::ValuesIn(curvedCases()),
                         [](const auto& info) { return std::string(shapeKindName(info.param.kind)); });

}  // namespace
}  // namespace hillray::hard_cases
