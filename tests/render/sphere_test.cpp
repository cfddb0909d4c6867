#include "render/shapes/sphere.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hillray {
namespace {

TEST(SphereTest, HeadOnHitIsAtTheNearSurface) {
  ShapeHit hit;
  ASSERT_TRUE(Sphere().intersect(Ray{{0, 0, 5}, {0, 0, -1}}, 0.0, infinity, hit));
  EXPECT_DOUBLE_EQ(hit.t, 4.0);
  EXPECT_EQ(hit.normal, Vec3(0, 0, 1));
}

TEST(SphereTest, OriginInsideHitsTheFarSide) {
  ShapeHit hit;
  ASSERT_TRUE(Sphere().intersect(Ray{{0, 0, 0}, {1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_DOUBLE_EQ(hit.t, 1.0);
}

TEST(SphereTest, MissAndBehind) {
  ShapeHit hit;
  EXPECT_FALSE(Sphere().intersect(Ray{{0, 1.01, 5}, {0, 0, -1}}, 0.0, infinity, hit));
  EXPECT_FALSE(Sphere().intersect(Ray{{0, 0, 5}, {0, 0, 1}}, 0.0, infinity, hit));
}

TEST(SphereTest, DistantOriginStaysAccurate) {
  // From 1e6 away the naive b^2 - ac loses every digit of the discriminant.
  ShapeHit hit;
  const Ray ray{{0.5, 0, 1e6}, {0, 0, -1}};
  ASSERT_TRUE(Sphere().intersect(ray, 0.0, infinity, hit));
  EXPECT_NEAR(hit.t, 1e6 - std::sqrt(0.75), 1e-9);
  EXPECT_NEAR(glm::length(hit.point), 1.0, 1e-15);
}

TEST(SphereTest, HitPointIsOnTheSphereWithinItsErrorBound) {
  ShapeHit hit;
  ASSERT_TRUE(Sphere().intersect(Ray{{0.3, -0.2, 3}, {0.01, 0.05, -1}}, 0.0, infinity, hit));
  EXPECT_NEAR(glm::length(hit.point), 1.0, 4 * DBL_EPSILON);
  EXPECT_GT(hit.pointError.x, 0.0);
}

}  // namespace
}  // namespace hillray
