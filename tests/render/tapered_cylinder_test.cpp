// The tapered cylinder, cylinder and cone: wall, base, cap and apex; rays along the axis and
// parallel to the wall; grazing; distant origins; spawned rays; scaled rays.
#include "render/shapes/tapered_cylinder.hpp"

#include "render/float_error.hpp"

#include <gtest/gtest.h>

#include "tests/support/same_bits.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace hillray {
namespace {

// How far p is from the wall x^2 + y^2 = r(z)^2, in units of distance.
double wallResidual(double s, const Point3& p) {
  return std::hypot(p.x, p.y) - (1.0 + (s - 1.0) * p.z);
}

TEST(TaperedCylinderTest, KindsBoundsAndRejectedRadii) {
  EXPECT_EQ(TaperedCylinder(0.5).kind(), ShapeKind::taperedCylinder);
  EXPECT_EQ(TaperedCylinder(1.0, ShapeKind::cylinder).kind(), ShapeKind::cylinder);
  EXPECT_EQ(TaperedCylinder(0.0, ShapeKind::cone).kind(), ShapeKind::cone);
  // A kind is what the shape is: a cylinder has s = 1, a cone s = 0, and no other kind.
  EXPECT_THROW(TaperedCylinder(0.5, ShapeKind::cylinder), std::invalid_argument);
  EXPECT_THROW(TaperedCylinder(1.0, ShapeKind::cone), std::invalid_argument);
  EXPECT_THROW(TaperedCylinder(1.0, ShapeKind::sphere), std::invalid_argument);
  EXPECT_EQ(TaperedCylinder(2.0).objectBounds().upper, Point3(2, 2, 1));
  EXPECT_EQ(TaperedCylinder(0.0).objectBounds().lower, Point3(-1, -1, 0));
  EXPECT_THROW(TaperedCylinder{-0.5}, std::invalid_argument);
  EXPECT_THROW(TaperedCylinder{std::nan("")}, std::invalid_argument);
  EXPECT_THROW(TaperedCylinder{infinity}, std::invalid_argument);
}

TEST(TaperedCylinderTest, CylinderWallBaseAndCap) {
  const TaperedCylinder cylinder(1.0, ShapeKind::cylinder);
  ShapeHit hit;
  ASSERT_TRUE(cylinder.intersect(Ray{{5, 0, 0.5}, {-1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.t, 4.0);
  EXPECT_EQ(hit.point, Point3(1, 0, 0.5));
  EXPECT_EQ(glm::normalize(hit.normal), Vec3(1, 0, 0));
  ASSERT_TRUE(cylinder.intersect(Ray{{0.2, 0.3, -2}, {0, 0, 1}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.t, 2.0);
  EXPECT_EQ(hit.normal, Vec3(0, 0, -1));
  EXPECT_EQ(hit.point, Point3(0.2, 0.3, 0));
  ASSERT_TRUE(cylinder.intersect(Ray{{0.2, 0.3, 4}, {0, 0, -1}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.t, 3.0);
  EXPECT_EQ(hit.normal, Vec3(0, 0, 1));
  EXPECT_EQ(hit.point.z, 1.0);
}

TEST(TaperedCylinderTest, RaysAlongTheAxis) {
  ShapeHit hit;
  for (const double s : {0.0, 0.5, 1.0, 2.0}) {
    const TaperedCylinder shape(s);
    ASSERT_TRUE(shape.intersect(Ray{{0, 0, -3}, {0, 0, 1}}, 0.0, infinity, hit)) << s;
    EXPECT_EQ(hit.t, 3.0);
    EXPECT_EQ(hit.normal, Vec3(0, 0, -1));
    ASSERT_TRUE(shape.intersect(Ray{{0, 0, 0.5}, {0, 0, 1}}, 0.0, infinity, hit)) << s;
    EXPECT_EQ(hit.t, 0.5);  // from inside: the cap, or the cone's apex
    EXPECT_EQ(glm::normalize(hit.normal), Vec3(0, 0, 1));
    ASSERT_TRUE(shape.intersect(Ray{{0, 0, 4}, {0, 0, -1}}, 0.0, infinity, hit)) << s;
    EXPECT_EQ(hit.t, 3.0);
    EXPECT_EQ(hit.point, Point3(0, 0, 1));
  }
}

TEST(TaperedCylinderTest, ConeApexAndNoCap) {
  const TaperedCylinder cone(0.0, ShapeKind::cone);
  ShapeHit hit;
  ASSERT_TRUE(cone.intersect(Ray{{0, 0, 5}, {0, 0, -1}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.t, 4.0);
  EXPECT_EQ(hit.normal, Vec3(0, 0, 1));
  // Just off the axis from above, the wall near the apex, with a wall normal.
  ASSERT_TRUE(cone.intersect(Ray{{0.01, 0, 5}, {0, 0, -1}}, 0.0, infinity, hit));
  EXPECT_NEAR(hit.t, 4.01, 1e-15);
  EXPECT_NEAR(glm::dot(glm::normalize(hit.normal), glm::normalize(Vec3(1, 0, 1))), 1.0, 1e-15);
  // Past the apex side by side in the plane z = 1: nothing (no cap), except the apex point.
  EXPECT_FALSE(cone.intersect(Ray{{-5, 0.1, 1}, {1, 0, 0}}, 0.0, infinity, hit));
}

TEST(TaperedCylinderTest, ConeRayParallelToAGeneratorCrossesOnce) {
  // Direction (1, 0, -1) is a generator's: the quadratic is linear.
  const TaperedCylinder cone(0.0, ShapeKind::cone);
  ShapeHit hit;
  ASSERT_TRUE(cone.intersect(Ray{{-3, 0, 3.5}, {1, 0, -1}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.t, 2.75);
  EXPECT_NEAR(hit.point.x, -0.25, 1e-16);
  EXPECT_NEAR(hit.point.z, 0.75, 1e-16);
  // From inside the cone, along the same direction: out through the base.
  ASSERT_TRUE(cone.intersect(Ray{{-0.25, 0, 0.75}, {1, 0, -1}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.t, 0.75);
  EXPECT_EQ(hit.normal, Vec3(0, 0, -1));
  // Along the generator itself (in the wall), from above the apex: meets it at the apex,
  // which is where the ray comes in.
  ASSERT_TRUE(cone.intersect(Ray{{-1, 0, 2}, {1, 0, -1}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.t, 1.0);
}

TEST(TaperedCylinderTest, RaysParallelToTheCylinderWall) {
  const TaperedCylinder cylinder(1.0, ShapeKind::cylinder);
  ShapeHit hit;
  EXPECT_FALSE(cylinder.intersect(Ray{{1.5, 0, -3}, {0, 0, 1}}, 0.0, infinity, hit));
  // On the wall itself: the base rim.
  ASSERT_TRUE(cylinder.intersect(Ray{{1, 0, -3}, {0, 0, 1}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.t, 3.0);
  // In the plane of the base: the wall at the rim.
  ASSERT_TRUE(cylinder.intersect(Ray{{-5, 0, 0}, {1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.t, 4.0);
  EXPECT_EQ(hit.point, Point3(-1, 0, 0));
}

// A ray through the cone's tip, 0.017 from the apex, crosses the wall twice 0.02 apart: the
// quadratic's b^2 - a c cancels four digits there, which cost its roots 1e-14 of t (twice the
// tolerance Booleans give them) until each root was polished by a Newton step. Found by the
// shape contract test (tests/render/shape_contract_test.cpp); the exact roots from the ray's
// doubles, to 40 digits.
TEST(TaperedCylinderTest, RaysThroughTheConesTipFindTheirRootsToAFewUlps) {
  const TaperedCylinder cone(0.0, ShapeKind::cone);
  const Ray ray{{0.04433267268512342, -0.95919278329915691, 0.98407093055640704},
                {-0.017942027368585224, 0.55996631559366816, -0.00073552053258558298}};
  const double entering = 1.694981775876229130312936517727926912409;
  const double leaving = 1.732548030592762265168275021411865643589;
  const double fewUlps = 4.0 * std::numeric_limits<double>::epsilon() * leaving;
  ShapeHit hit;
  ASSERT_TRUE(cone.intersect(ray, 0.0, infinity, hit));
  EXPECT_NEAR(hit.t, entering, fewUlps);
  ASSERT_TRUE(cone.intersect(ray, hit.t, infinity, hit));
  EXPECT_NEAR(hit.t, leaving, fewUlps);
}

TEST(TaperedCylinderTest, GrazingTheWall) {
  for (const double s : {1.0, 0.5}) {
    const TaperedCylinder shape(s);
    const double r = 1.0 + (s - 1.0) * 0.5;  // the radius at z = 1/2
    ShapeHit hit;
    EXPECT_FALSE(shape.intersect(Ray{{r + 1e-9, -5, 0.5}, {0, 1, 0}}, 0.0, infinity, hit));
    ASSERT_TRUE(shape.intersect(Ray{{r - 1e-9, -5, 0.5}, {0, 1, 0}}, 0.0, infinity, hit));
    EXPECT_NEAR(hit.t, 5.0 - std::sqrt(2e-9 * r), 1e-9);
    EXPECT_LE(std::abs(wallResidual(s, hit.point)), 1e-15);
  }
}

TEST(TaperedCylinderTest, DistantOriginsStayAccurate) {
  const TaperedCylinder shape(0.5);
  ShapeHit hit;
  // From 1e6 along -x at z = 1/2 towards y = 0.3: the wall at x = sqrt(0.75^2 - 0.09).
  ASSERT_TRUE(shape.intersect(Ray{{1e6, 0.3, 0.5}, {-1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_NEAR(hit.t, 1e6 - std::sqrt(0.75 * 0.75 - 0.09), 2e-10);
  EXPECT_LE(std::abs(wallResidual(0.5, hit.point)), 1e-15);
  EXPECT_NEAR(hit.point.y, 0.3, 1e-10);
}

TEST(TaperedCylinderTest, HitPointsLieOnTheSurfaceAndSpawnedRaysBehave) {
  std::mt19937_64 random(17);
  std::normal_distribution<double> normal;
  for (const double s : {0.0, 0.3, 1.0, 2.5}) {
    const TaperedCylinder shape(s);
    int walls = 0;
    for (int i = 0; i < 3000; ++i) {
      const Vec3 from = Vec3(0, 0, 0.5) + 4.0 * glm::normalize(Vec3(normal(random), normal(random), normal(random)));
      const Vec3 to = Vec3(0.5 * normal(random), 0.5 * normal(random), 0.5 + 0.3 * normal(random));
      ShapeHit hit;
      if (!shape.intersect(Ray{from, to - from}, 0.0, infinity, hit)) continue;
      const bool wall = hit.point.z != 0.0 && hit.point.z != 1.0;
      if (wall) {
        ++walls;
        EXPECT_LE(std::abs(wallResidual(s, hit.point)), 4e-16 * (1 + s)) << s;
      }
      const Vec3 n = glm::normalize(hit.normal);
      Vec3 w(normal(random), normal(random), normal(random));
      if (glm::dot(w, n) < 0.0) w = -w;
      ShapeHit again;
      const Ray out{offsetRayOrigin(hit.point, hit.pointError, n, w), w};
      // Outwards a convex solid is not met again (s >= 0 keeps it convex).
      EXPECT_FALSE(shape.intersect(out, 0.0, infinity, again)) << s << " " << i << " " << again.t;
      const Ray in{offsetRayOrigin(hit.point, hit.pointError, n, -w), -w};
      ASSERT_TRUE(shape.intersect(in, 0.0, infinity, again)) << s << " " << i;
      EXPECT_GT(again.t, 1e-9);
    }
    EXPECT_GT(walls, 300) << s;
  }
}

TEST(TaperedCylinderTest, ScaledRaysScaleTheHitParameter) {
  for (const double s : {0.0, 0.5, 1.0}) {
    const TaperedCylinder shape(s);
    const Ray base{{3, 0.2, 0.4}, {-1, 0.01, 0.02}};
    ShapeHit reference;
    ASSERT_TRUE(shape.intersect(base, 0.0, infinity, reference));
    for (const double scale : {1e-4, 1e6}) {
      ShapeHit hit;
      ASSERT_TRUE(shape.intersect(Ray{base.origin, base.direction / scale}, 0.0, infinity, hit));
      EXPECT_NEAR(hit.t, reference.t * scale, 1e-15 * reference.t * scale);
      EXPECT_NEAR(hit.point.x, reference.point.x, 1e-15);
    }
  }
}

// The hits a Boolean gathers in one solve (TaperedCylinder::hitsInOrder) against asking
// intersect again from each hit (Shape::hitsInOrder, the base class's loop, kept as the
// reference), and the shadow feeler's answer (occludes) against intersect's: bit for bit, for
// random rays of every kind at cylinders, cones and tapered cylinders.
TEST(TaperedCylinderTest, HitsInOrderAndOccludesAreThoseOfIntersectBitForBit) {
  using testing_support::sameBits;
  std::mt19937_64 random(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 6);
  int compared = 0, multiple = 0;
  for (const auto& [s, kind] : {std::pair{1.0, ShapeKind::cylinder}, std::pair{0.0, ShapeKind::cone},
                                std::pair{0.5, ShapeKind::taperedCylinder},
                                std::pair{2.5, ShapeKind::taperedCylinder}}) {
    const TaperedCylinder shape(s, kind);
    const double k = s - 1.0;
    for (int i = 0; i < 20000; ++i) {
      Ray ray;
      const Vec3 towards(unit(random) * 1.2, unit(random) * 1.2, 0.5 + unit(random) * 0.7);
      const Vec3 from = glm::normalize(Vec3(unit(random), unit(random), unit(random)));
      switch (pick(random)) {
        case 0: ray = Ray{towards + 1e3 * from, -from}; break;
        case 1: ray = Ray{towards, from}; break;
        case 2: ray = Ray{Point3(unit(random), unit(random), 3.0), Vec3(0, 0, -1)}; break;
        case 3: {
          const double angle = unit(random) * 3.2;  // along a generator: a = 0
          ray = Ray{towards + 4.0 * from, Vec3(k * std::cos(angle), k * std::sin(angle), 1.0)};
          break;
        }
        case 4: ray = Ray{Point3(towards.x, towards.y, (i % 2) ? 0.0 : 1.0),
                          Vec3(from.x, from.y, 0.0)}; break;
        case 5: ray = Ray{Point3(0.0, 0.0, 1.0) + 2.0 * from, -from}; break;  // through the apex
        default: ray = Ray{towards + 3.0 * from, -from * 1e-3}; break;
      }
      const double tMin = (i % 3 == 0) ? unit(random) * 2.0 : 0.0;
      const double tMax = (i % 2) ? infinity : std::abs(unit(random)) * 8.0;
      ShapeHit ignored;
      ASSERT_EQ(shape.occludes(ray, tMin, tMax), shape.intersect(ray, tMin, tMax, ignored)) << i;
      const std::size_t size = std::size_t(1 + i % 5);
      std::vector<ShapeHit> fast(size), slow(size);
      const std::size_t nFast = shape.hitsInOrder(ray, tMin, fast);
      ASSERT_EQ(nFast, shape.Shape::hitsInOrder(ray, tMin, slow)) << "s " << s << " ray " << i;
      for (std::size_t j = 0; j < nFast; ++j) {
        ASSERT_TRUE(sameBits(fast[j], slow[j])) << "s " << s << " ray " << i << " hit " << j;
      }
      ++compared;
      if (nFast > 1) ++multiple;
    }
  }
  EXPECT_EQ(compared, 80000);
  EXPECT_GT(multiple, 10000);
}

}  // namespace
}  // namespace hillray
