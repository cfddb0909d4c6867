// The torus against a brute-force reference (fine sampling of the implicit function and
// bisection) over random rays, grazing rays tangent to the tube and to the hole, rays
// through the hole and along the axis; distant origins, spawned rays and scaled rays.
#include "render/shapes/torus.hpp"

#include "render/float_error.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <random>
#include <string>

namespace hillray {
namespace {

constexpr double R = Torus::majorRadius;
constexpr double r = Torus::minorRadius;

// Distance of p from the torus surface (signed: positive outside the tube).
double surfaceDistance(const Point3& p) { return std::hypot(std::hypot(p.x, p.y) - R, p.z) - r; }

// The implicit function along the ray, in long double (64-bit mantissa on x86) so that the
// reference is more accurate than the solver it checks.
long double implicitAlong(const Ray& ray, long double t) {
  const long double x = ray.origin.x + t * static_cast<long double>(ray.direction.x);
  const long double y = ray.origin.y + t * static_cast<long double>(ray.direction.y);
  const long double z = ray.origin.z + t * static_cast<long double>(ray.direction.z);
  const long double q = x * x + y * y + z * z + (R * R - r * r);
  return q * q - 4 * R * R * (x * x + y * y);
}

// The first t > tMin where the implicit function changes sign along the ray, by sampling
// [tMin, tEnd] at `samples` points and bisecting the first bracket to adjacent values.
bool referenceHit(const Ray& ray, double tMin, double tEnd, int samples, double& t) {
  long double a = tMin;
  long double fa = implicitAlong(ray, a);
  for (int i = 1; i <= samples; ++i) {
    const long double b = tMin + (tEnd - tMin) * static_cast<long double>(i) / samples;
    const long double fb = implicitAlong(ray, b);
    if ((fa < 0) != (fb < 0)) {
      long double lo = a, hi = b;
      const bool loNegative = fa < 0;
      for (int step = 0; step < 200; ++step) {
        const long double mid = 0.5L * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        if ((implicitAlong(ray, mid) < 0) == loNegative) lo = mid;
        else hi = mid;
      }
      t = static_cast<double>(0.5L * (lo + hi));
      return true;
    }
    a = b;
    fa = fb;
  }
  return false;
}

TEST(TorusTest, KindAndBounds) {
  EXPECT_EQ(Torus().kind(), ShapeKind::torus);
  EXPECT_EQ(Torus().objectBounds().lower, Point3(-1.2, -1.2, -0.2));
  EXPECT_EQ(Torus().objectBounds().upper, Point3(1.2, 1.2, 0.2));
}

TEST(TorusTest, HeadOnHitsOfTheOuterAndInnerEquatorsAndTheTop) {
  ShapeHit hit;
  ASSERT_TRUE(Torus().intersect(Ray{{5, 0, 0}, {-1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_NEAR(hit.t, 3.8, 1e-15);
  EXPECT_NEAR(glm::dot(glm::normalize(hit.normal), Vec3(1, 0, 0)), 1.0, 1e-15);
  // From the centre outwards: the inner equator.
  ASSERT_TRUE(Torus().intersect(Ray{{0, 0, 0}, {0, 1, 0}}, 0.0, infinity, hit));
  EXPECT_NEAR(hit.t, 0.8, 1e-15);
  EXPECT_NEAR(glm::dot(glm::normalize(hit.normal), Vec3(0, -1, 0)), 1.0, 1e-15);
  // Straight down onto the top of the tube.
  ASSERT_TRUE(Torus().intersect(Ray{{0, 1, 5}, {0, 0, -1}}, 0.0, infinity, hit));
  EXPECT_NEAR(hit.t, 4.8, 1e-15);
  EXPECT_NEAR(glm::dot(glm::normalize(hit.normal), Vec3(0, 0, 1)), 1.0, 1e-15);
}

TEST(TorusTest, RaysThroughTheHoleAndAlongTheAxisMiss) {
  ShapeHit hit;
  EXPECT_FALSE(Torus().intersect(Ray{{0, 0, 5}, {0, 0, -1}}, 0.0, infinity, hit));
  EXPECT_FALSE(Torus().intersect(Ray{{0, 0, -5}, {0, 0, 1}}, 0.0, infinity, hit));
  EXPECT_FALSE(Torus().intersect(Ray{{0.3, -0.2, 5}, {0.02, 0.01, -1}}, 0.0, infinity, hit));
  EXPECT_FALSE(Torus().intersect(Ray{{0, 0, 1e6}, {0, 0, -1}}, 0.0, infinity, hit));
}

TEST(TorusTest, GrazingTheTopOfTheTube) {
  // Along x at y = 1, just under and just over the top z = 0.2 (touched at x = 0).
  for (const double gap : {1e-4, 1e-6}) {
    ShapeHit hit;
    ASSERT_TRUE(Torus().intersect(Ray{{-3, 1, r - gap}, {1, 0, 0}}, 0.0, infinity, hit)) << gap;
    double reference = 0.0;
    ASSERT_TRUE(referenceHit(Ray{{-3, 1, r - gap}, {1, 0, 0}}, 2.0, 3.0, 200000, reference));
    // A grazing root is ill-conditioned: it moves by halfChord / (2 gap) per unit of the
    // gap, and the coefficients know the gap to a few ulps of the torus' size (8 eps here).
    const double halfChord = 3.0 - reference;
    EXPECT_NEAR(hit.t, reference, halfChord / (2 * gap) * 8 * DBL_EPSILON) << gap;
    EXPECT_NEAR(surfaceDistance(hit.point), 0.0, 1e-15);
    EXPECT_FALSE(Torus().intersect(Ray{{-3, 1, r + gap}, {1, 0, 0}}, 0.0, infinity, hit)) << gap;
  }
}

TEST(TorusTest, GrazingTheInnerEquatorFromInsideTheTube) {
  // From inside the tube along y, at x = 0.8 -+ gap: just inside the hole the ray leaves the
  // tube into it near y = 0; just outside it, it grazes the inner equator and stays in the
  // tube to its far wall.
  for (const double gap : {1e-4, 1e-6}) {
    ShapeHit hit;
    const Ray through{{R - r - gap, -0.5, 0}, {0, 1, 0}};
    ASSERT_TRUE(Torus().intersect(through, 0.0, infinity, hit));
    double reference = 0.0;
    ASSERT_TRUE(referenceHit(through, 0.0, 2.0, 200000, reference));
    EXPECT_NEAR(hit.t, reference, 1e-12) << gap;
    EXPECT_LT(hit.t, 0.5);
    const Ray past{{R - r + gap, -0.5, 0}, {0, 1, 0}};
    ASSERT_TRUE(Torus().intersect(past, 0.0, infinity, hit));
    EXPECT_GT(hit.t, 1.0) << gap;
  }
}

TEST(TorusTest, AgreesWithTheBruteForceReferenceOnRandomRays) {
  std::mt19937_64 random(42);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  double worstT = 0.0, worstResidual = 0.0, worstProjection = 0.0;
  int hits = 0;
  for (int i = 0; i < 10000; ++i) {
    // From a sphere of radius 3 towards a random point of the bounding box.
    const Point3 from = 3.0 * glm::normalize(Vec3(normal(random), normal(random), normal(random)));
    const Point3 to(1.2 * uniform(random), 1.2 * uniform(random), 0.2 * uniform(random));
    const Ray ray{from, to - from};
    ShapeHit hit;
    const bool found = Torus().intersect(ray, 0.0, infinity, hit);
    double reference = 0.0;
    // The ray is inside the bounding sphere for t in at most [0.4, 1.6] (|to - from| >= 1.8).
    const bool expected = referenceHit(ray, 0.0, 2.0, 20000, reference);
    ASSERT_EQ(found, expected) << i;
    if (!found) continue;
    ++hits;
    worstT = std::max(worstT, std::abs(hit.t - reference));
    // The unprojected point's distance from the surface measures the root itself.
    worstResidual = std::max(worstResidual, std::abs(surfaceDistance(ray.at(hit.t))));
    worstProjection = std::max(worstProjection, std::abs(surfaceDistance(hit.point)));
    EXPECT_NEAR(glm::dot(glm::normalize(hit.normal), glm::normalize(glm::dvec3(
                    4 * (glm::dot(hit.point, hit.point) + R * R - r * r) * hit.point -
                    8 * R * R * Vec3(hit.point.x, hit.point.y, 0)))), 1.0, 1e-14);
  }
  EXPECT_GT(hits, 3000);
  EXPECT_LT(worstT, 1e-13);
  EXPECT_LT(worstResidual, 1e-14);
  EXPECT_LT(worstProjection, 1e-15);
  RecordProperty("hits", std::to_string(hits));
  RecordProperty("worstTDifference", std::to_string(worstT * 1e16) + "e-16");
  RecordProperty("worstUnprojectedDistance", std::to_string(worstResidual * 1e16) + "e-16");
  RecordProperty("worstProjectedDistance", std::to_string(worstProjection * 1e16) + "e-16");
}

TEST(TorusTest, DistantOriginsStayAccurate) {
  ShapeHit hit;
  ASSERT_TRUE(Torus().intersect(Ray{{1e6, 0, 0.1}, {-1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_NEAR(hit.t, 1e6 - (R + std::sqrt(r * r - 0.01)), 2e-10);
  EXPECT_NEAR(surfaceDistance(hit.point), 0.0, 1e-15);
  EXPECT_NEAR(hit.point.z, 0.1, 1e-10);
  // From far away along a diagonal through the tube's top.
  const Vec3 direction = glm::normalize(Vec3(-1, -1, -1));
  ASSERT_TRUE(Torus().intersect(Ray{Point3(0, 1, 0.2) - 1e7 * direction, direction}, 0.0,
                                infinity, hit));
  EXPECT_NEAR(hit.t, 1e7, 1e-8);
}

TEST(TorusTest, SpawnedRaysDoNotReHitOutwardAndCrossInward) {
  std::mt19937_64 random(8);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  int checked = 0;
  for (int i = 0; i < 5000; ++i) {
    const Point3 from = 3.0 * glm::normalize(Vec3(normal(random), normal(random), normal(random)));
    const Point3 to(1.2 * uniform(random), 1.2 * uniform(random), 0.2 * uniform(random));
    ShapeHit hit;
    if (!Torus().intersect(Ray{from, to - from}, 0.0, infinity, hit)) continue;
    const Vec3 n = glm::normalize(hit.normal);
    // Directions close to the tangent plane too: the hardest for re-hits.
    Vec3 w = glm::normalize(Vec3(normal(random), normal(random), normal(random)));
    w -= (i % 2 == 0 ? 0.999 : 0.0) * glm::dot(w, n) * n;
    if (glm::dot(w, n) < 0.0) w = -w;
    if (glm::dot(w, n) <= 0.0) continue;
    ShapeHit again;
    const Ray out{offsetRayOrigin(hit.point, hit.pointError, n, w), w};
    // Outwards the ray may meet the torus again elsewhere, but not here.
    // (Near-tangent rays may truly meet it again close by, where it curves towards them;
    // a re-hit of the spot left would be at the error bound's scale, 1e-14.)
    if (Torus().intersect(out, 0.0, infinity, again)) {
      EXPECT_GT(again.t, 1e-9) << i;
    }
    const Ray in{offsetRayOrigin(hit.point, hit.pointError, n, -w), -w};
    ASSERT_TRUE(Torus().intersect(in, 0.0, infinity, again)) << i;
    EXPECT_GT(again.t, 1e-9) << i;  // short chords for near-tangent rays, but not a re-hit
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(TorusTest, ScaledRaysScaleTheHitParameter) {
  const Ray base{{3, 0.9, 0.05}, {-1, 0.01, 0.02}};
  ShapeHit reference;
  ASSERT_TRUE(Torus().intersect(base, 0.0, infinity, reference));
  for (const double scale : {1e-4, 1e6}) {
    ShapeHit hit;
    ASSERT_TRUE(Torus().intersect(Ray{base.origin, base.direction / scale}, 0.0, infinity, hit));
    EXPECT_NEAR(hit.t, reference.t * scale, 1e-15 * reference.t * scale);
    EXPECT_NEAR(glm::length(hit.point - reference.point), 0.0, 1e-15);
  }
}

TEST(TorusTest, TMinAndTMaxSelectAmongTheFourCrossings) {
  // Along x through the tube's centre circle: crossings at 3.8, 4.2, 5.8, 6.2 from x = 5.
  const Ray ray{{5, 0, 0}, {-1, 0, 0}};
  ShapeHit hit;
  ASSERT_TRUE(Torus().intersect(ray, 4.0, infinity, hit));
  EXPECT_NEAR(hit.t, 4.2, 1e-15);
  ASSERT_TRUE(Torus().intersect(ray, 5.0, infinity, hit));
  EXPECT_NEAR(hit.t, 5.8, 1e-15);
  ASSERT_TRUE(Torus().intersect(ray, 6.0, infinity, hit));
  EXPECT_NEAR(hit.t, 6.2, 1e-15);
  EXPECT_FALSE(Torus().intersect(ray, 6.3, infinity, hit));
  EXPECT_FALSE(Torus().intersect(ray, 4.0, 4.1, hit));
}

}  // namespace
}  // namespace hillray
