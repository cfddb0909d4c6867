// The generic square: hits inside, misses past the edges, parallel rays, exact plane points,
// spawned rays and scaled rays.
#include "render/shapes/square.hpp"

#include "render/float_error.hpp"

#include <gtest/gtest.h>

#include <random>

namespace hillray {
namespace {

TEST(SquareTest, HitsFromAboveAndBelowWithNormalPlusZ) {
  ShapeHit hit;
  ASSERT_TRUE(Square().intersect(Ray{{0.5, -0.25, 3}, {0, 0, -1}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.t, 3.0);
  EXPECT_EQ(hit.point, Point3(0.5, -0.25, 0));
  EXPECT_EQ(hit.normal, Vec3(0, 0, 1));
  ASSERT_TRUE(Square().intersect(Ray{{0.5, -0.25, -2}, {0, 0, 4}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.t, 0.5);
  EXPECT_EQ(hit.normal, Vec3(0, 0, 1));  // outward is +z from either side
}

TEST(SquareTest, EdgesAreIncludedAndJustPastThemMisses) {
  ShapeHit hit;
  EXPECT_TRUE(Square().intersect(Ray{{1, 1, 1}, {0, 0, -1}}, 0.0, infinity, hit));
  EXPECT_TRUE(Square().intersect(Ray{{-1, 0.3, 1}, {0, 0, -1}}, 0.0, infinity, hit));
  EXPECT_FALSE(Square().intersect(Ray{{1 + 1e-15, 0, 1}, {0, 0, -1}}, 0.0, infinity, hit));
  EXPECT_FALSE(Square().intersect(Ray{{0, -1 - 1e-15, 1}, {0, 0, -1}}, 0.0, infinity, hit));
}

TEST(SquareTest, ParallelRaysMissEvenInThePlane) {
  ShapeHit hit;
  EXPECT_FALSE(Square().intersect(Ray{{-5, 0, 0}, {1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_FALSE(Square().intersect(Ray{{-5, 0, 0.5}, {1, 0, 0}}, 0.0, infinity, hit));
}

TEST(SquareTest, BehindAndBeyondTMaxMiss) {
  ShapeHit hit;
  EXPECT_FALSE(Square().intersect(Ray{{0, 0, 3}, {0, 0, 1}}, 0.0, infinity, hit));
  EXPECT_FALSE(Square().intersect(Ray{{0, 0, 3}, {0, 0, -1}}, 0.0, 2.5, hit));
}

TEST(SquareTest, ObliqueHitsLieExactlyOnThePlane) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const Point3 target(uniform(random), uniform(random), 0.0);
    const Point3 from(3 * uniform(random), 3 * uniform(random), 1 + uniform(random));
    ShapeHit hit;
    ASSERT_TRUE(Square().intersect(Ray{from, target - from}, 0.0, infinity, hit));
    EXPECT_EQ(hit.point.z, 0.0);
    EXPECT_EQ(hit.pointError.z, 0.0);
    EXPECT_NEAR(hit.point.x, target.x, 1e-15);
    EXPECT_LE(std::abs(hit.point.x - target.x), hit.pointError.x + 1e-16);
    // Spawned off the hit: outward does not re-hit, inward (downward here) has nothing more.
    const Vec3 w = glm::normalize(Vec3(uniform(random), uniform(random), 0.5 + uniform(random)));
    ShapeHit again;
    EXPECT_FALSE(Square().intersect(
        Ray{offsetRayOrigin(hit.point, hit.pointError, hit.normal, w), w}, 0.0, infinity, again));
    EXPECT_FALSE(Square().intersect(
        Ray{offsetRayOrigin(hit.point, hit.pointError, hit.normal, -w), -w}, 0.0, infinity, again));
  }
}

TEST(SquareTest, ScaledRaysScaleTheHitParameter) {
  const Ray base{{0.3, -0.2, 5}, {0.01, 0.02, -1}};
  ShapeHit reference;
  ASSERT_TRUE(Square().intersect(base, 0.0, infinity, reference));
  for (const double scale : {1e-4, 1e6}) {
    ShapeHit hit;
    ASSERT_TRUE(Square().intersect(Ray{base.origin, base.direction / scale}, 0.0, infinity, hit));
    EXPECT_NEAR(hit.t, reference.t * scale, 4e-16 * reference.t * scale);
    EXPECT_NEAR(hit.point.x, reference.point.x, 1e-15);
  }
}

}  // namespace
}  // namespace hillray
