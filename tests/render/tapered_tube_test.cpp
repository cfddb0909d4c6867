// The course's tapered tube: outer wall, inner wall (facing the axis), base and cap annuli;
// rays through the hole, along the axis, in the wall's plane; the thickness's range; error
// bounds that hold the exact surface.
#include "render/shapes/tapered_tube.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace hillray {
namespace {

TEST(TaperedTubeTest, KindBoundsAndRejectedThicknesses) {
  const TaperedTube tube(0.6, 0.15);
  EXPECT_EQ(tube.kind(), ShapeKind::taperedTube);
  EXPECT_EQ(tube.objectBounds().lower, Point3(-1, -1, 0));
  EXPECT_EQ(tube.objectBounds().upper, Point3(1, 1, 1));
  EXPECT_EQ(TaperedTube(1.5, 0.2).objectBounds().upper, Point3(1.5, 1.5, 1));
  EXPECT_DOUBLE_EQ(tube.innerRadius(0.0), 0.85);
  EXPECT_DOUBLE_EQ(tube.innerRadius(1.0), 0.45);
  EXPECT_DOUBLE_EQ(tube.outerRadius(1.0), 0.6);
  EXPECT_THROW(TaperedTube(0.6, 0.0), std::invalid_argument);
  EXPECT_THROW(TaperedTube(0.6, 0.6), std::invalid_argument);   // the hole closes at the cap
  EXPECT_THROW(TaperedTube(1.5, 1.0), std::invalid_argument);   // ... and at the base
  EXPECT_THROW(TaperedTube(0.6, -0.1), std::invalid_argument);
  EXPECT_THROW(TaperedTube(std::nan(""), 0.1), std::invalid_argument);
  EXPECT_THROW(TaperedTube(0.6, std::nan("")), std::invalid_argument);
  EXPECT_NO_THROW(TaperedTube(1.0, 0.999));
}

TEST(TaperedTubeTest, AcrossTheStraightTubeBothWallsFaceOut) {
  const TaperedTube tube(1.0, 0.25);
  ShapeHit hit;
  // From outside along -x: the outer wall at x = 1, facing +x.
  ASSERT_TRUE(tube.intersect(Ray{{5, 0, 0.5}, {-1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.t, 4.0);
  EXPECT_EQ(hit.point, Point3(1, 0, 0.5));
  EXPECT_EQ(glm::normalize(hit.normal), Vec3(1, 0, 0));
  EXPECT_EQ(hit.geometricNormal, hit.normal);
  // From the axis: the inner wall at x = 0.75, its outward normal towards the axis.
  ASSERT_TRUE(tube.intersect(Ray{{0, 0, 0.5}, {1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.t, 0.75);
  EXPECT_EQ(hit.point, Point3(0.75, 0, 0.5));
  EXPECT_EQ(glm::normalize(hit.normal), Vec3(-1, 0, 0));
  // Past the first wall crossing, the next is the inner wall on the far side.
  ASSERT_TRUE(tube.intersect(Ray{{5, 0, 0.5}, {-1, 0, 0}}, 4.5, infinity, hit));
  EXPECT_EQ(hit.t, 5.75);
  EXPECT_EQ(glm::normalize(hit.normal), Vec3(1, 0, 0));  // the far inner wall faces +x
}

TEST(TaperedTubeTest, AlongTheAxisThroughTheHoleMissesAndTheAnnuliAreHit) {
  for (const double s : {0.6, 1.0, 1.5}) {
    const TaperedTube tube(s, 0.2);
    ShapeHit hit;
    EXPECT_FALSE(tube.intersect(Ray{{0, 0, -3}, {0, 0, 1}}, 0.0, infinity, hit)) << s;
    // Up through the base annulus at the middle of the wall.
    ASSERT_TRUE(tube.intersect(Ray{{0.9, 0, -3}, {0, 0, 1}}, 0.0, infinity, hit)) << s;
    EXPECT_EQ(hit.t, 3.0);
    EXPECT_EQ(hit.point, Point3(0.9, 0, 0));
    EXPECT_EQ(hit.normal, Vec3(0, 0, -1));
    // Down onto the cap annulus.
    ASSERT_TRUE(tube.intersect(Ray{{0, s - 0.1, 4}, {0, 0, -1}}, 0.0, infinity, hit)) << s;
    EXPECT_EQ(hit.t, 3.0);
    EXPECT_EQ(hit.point.z, 1.0);
    EXPECT_EQ(hit.normal, Vec3(0, 0, 1));
  }
}

TEST(TaperedTubeTest, WideningTubeSeenFromAboveShowsItsInnerWall) {
  // s = 1.5, w = 0.2: inner radius 0.8 at the base, 1.3 at the cap. A ray down at x = 1
  // passes the cap's hole and meets the inner wall where 0.8 + 0.5 z = 1: z = 0.4.
  const TaperedTube tube(1.5, 0.2);
  ShapeHit hit;
  ASSERT_TRUE(tube.intersect(Ray{{1, 0, 3}, {0, 0, -1}}, 0.0, infinity, hit));
  EXPECT_NEAR(hit.t, 2.6, 1e-15);
  EXPECT_NEAR(hit.point.z, 0.4, 1e-15);
  EXPECT_NEAR(hit.point.x, 1.0, 1e-15);
  // The inner wall's outward normal points towards the axis and up (the solid lies outside
  // and below it): -gradient of x^2 + y^2 - r(z)^2 with k = 0.5, r = 1: (-1, 0, 0.5).
  const Vec3 n = glm::normalize(hit.normal);
  EXPECT_LT(n.x, 0.0);
  EXPECT_GT(n.z, 0.0);
  EXPECT_NEAR(n.z / n.x, -0.5, 1e-14);
  // A narrowing tube hides its inner wall from above: straight down through the cap's hole
  // (s = 0.5, w = 0.2: hole 0.3 at the cap, wider below) the ray leaves by the base's hole.
  EXPECT_FALSE(TaperedTube(0.5, 0.2).intersect(Ray{{0.25, 0, 3}, {0, 0, -1}}, 0.0, infinity, hit));
}

TEST(TaperedTubeTest, ErrorBoundsHoldTheExactSurface) {
  // Random rays at the tube from afar and from near it: every hit point lies within its error
  // box of the surface it reports (the wall's radius or the annulus's plane).
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const auto& [s, w] : {std::pair{0.6, 0.15}, std::pair{1.0, 0.05}, std::pair{1.5, 0.3}}) {
    const TaperedTube tube(s, w);
    int hits = 0;
    for (int i = 0; i < 4000; ++i) {
      const double distance = (i % 2) ? 1e3 : 3.0;
      const Vec3 towards(unit(random) * 0.8, unit(random) * 0.8, 0.5 + unit(random) * 0.6);
      const Vec3 from = glm::normalize(Vec3(unit(random), unit(random), unit(random)));
      const Ray ray{towards + distance * from, -from};
      ShapeHit hit;
      if (!tube.intersect(ray, 0.0, infinity, hit)) continue;
      ++hits;
      const Point3& p = hit.point;
      const double rho = std::hypot(p.x, p.y);
      const double slack = glm::length(hit.pointError) * 2.0;
      const double dOuter = std::abs(rho - tube.outerRadius(p.z));
      const double dInner = std::abs(rho - tube.innerRadius(p.z));
      const double dPlane = std::min(std::abs(p.z), std::abs(p.z - 1.0));
      EXPECT_LE(std::min({dOuter, dInner, dPlane}), slack + 1e-300) << i;
      EXPECT_GE(p.z, 0.0);
      EXPECT_LE(p.z, 1.0);
      EXPECT_LE(rho, tube.outerRadius(p.z) + slack);
      EXPECT_GE(rho, tube.innerRadius(p.z) - slack);
    }
    EXPECT_GT(hits, 1000);
  }
}

}  // namespace
}  // namespace hillray
