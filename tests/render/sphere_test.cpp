#include "render/shapes/sphere.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <utility>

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

// The nearest crossing t with tMin < t < tMax, if any.
bool referenceNearestCrossing(const Ray& ray, double tMin, double tMax, double& tHit) {
  // As render/shapes/sphere.cpp computed it before its early answer for rays moving away.
  const Vec3& o = ray.origin;
  const Vec3& d = ray.direction;
  const double a = glm::dot(d, d);
  const double b = glm::dot(o, d);
  const double c = glm::dot(o, o) - 1.0;
  const Vec3 nearest = o - (b / a) * d;
  const double discriminant = a * (1.0 - glm::dot(nearest, nearest));
  // A double root is a ray touching the sphere without entering it (a tangent): no crossing,
  // as in POV-Ray; shading it would use a normal perpendicular to the ray.
  if (!(discriminant > 0.0)) return false;
  const double root = std::sqrt(discriminant);
  const double q = -(b + std::copysign(root, b));
  double t0 = q == 0.0 ? 0.0 : c / q;
  double t1 = q / a;
  if (t0 > t1) std::swap(t0, t1);

  double t;
  if (t0 > tMin) t = t0;
  else if (t1 > tMin) t = t1;
  else return false;
  if (!(t < tMax)) return false;
  tHit = t;
  return true;
}


std::uint64_t bitsOf(double v) { return std::bit_cast<std::uint64_t>(v); }

// The early answer for a ray from outside moving away changes no verdict and no t: random rays
// from outside, inside, on the sphere (shadow feelers leaving it), tangent and degenerate ones,
// with tMin of 0 and above, and a negative tMin (where the early answer must not be taken).
TEST(SphereTest, EarlyAnswerForRaysMovingAwayKeepsEveryVerdictAndT) {
  const Sphere sphere;
  std::uint64_t state = 0x853c49e6748fea9bu;
  const auto uniform = [&] {
    state = state * 6364136223846793005u + 1442695040888963407u;
    return double(state >> 11) * 0x1.0p-53;
  };
  int compared = 0, hits = 0, mismatches = 0, movingAway = 0;
  for (int i = 0; i < 300000; ++i) {
    Vec3 o(uniform() * 6 - 3, uniform() * 6 - 3, uniform() * 6 - 3);
    Vec3 d(uniform() * 2 - 1, uniform() * 2 - 1, uniform() * 2 - 1);
    if (i % 3 == 0) o /= glm::length(o);  // on the sphere, as rounding leaves a hit point
    if (i % 11 == 0) d *= 1e-160;          // a tiny direction: d.d underflows
    if (i % 13 == 0) o *= 1e160;           // a far origin: o.o overflows
    if (i % 17 == 0) d = Vec3(0.0);
    const double tMin = i % 4 == 0 ? uniform() : (i % 4 == 1 ? -uniform() : 0.0);
    const double tMax = i % 5 == 0 ? uniform() * 3 : infinity;
    const Ray ray{o, d};
    double expectedT = -1.0;
    const bool expected = referenceNearestCrossing(ray, tMin, tMax, expectedT);
    ShapeHit hit;
    const bool got = sphere.intersect(ray, tMin, tMax, hit);
    const bool occludes = sphere.occludes(ray, tMin, tMax);
    movingAway += glm::dot(o, d) > 0.0 && glm::dot(o, o) > 1.0;
    ++compared;
    hits += expected;
    if (got != expected || occludes != expected || (expected && bitsOf(hit.t) != bitsOf(expectedT))) {
      if (++mismatches <= 5) ADD_FAILURE() << "ray " << i;
    }
  }
  EXPECT_EQ(mismatches, 0) << "of " << compared;
  EXPECT_GT(hits, compared / 10);
  EXPECT_GT(movingAway, compared / 5);
}

}  // namespace
}  // namespace hillray
