// The generic plane: hits anywhere, parallel rays miss, exact plane points, distant hits,
// spawned rays, scaled rays; and infinite bounds through the scene's intersector.
#include "render/shapes/plane.hpp"

#include "render/float_error.hpp"
#include "render/intersection.hpp"
#include "render/scene.hpp"
#include "render/shapes/sphere.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>

namespace hillray {
namespace {

TEST(PlaneTest, HitsFarFromTheOriginOnThePlaneExactly) {
  ShapeHit hit;
  ASSERT_TRUE(Plane().intersect(Ray{{1e6, -3e5, 2}, {0.5, 0, -1}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.t, 2.0);
  EXPECT_EQ(hit.point, Point3(1e6 + 1, -3e5, 0));
  EXPECT_EQ(hit.normal, Vec3(0, 0, 1));
}

TEST(PlaneTest, ParallelRaysMissEvenInThePlane) {
  ShapeHit hit;
  EXPECT_FALSE(Plane().intersect(Ray{{0, 0, 0}, {1, 1, 0}}, 0.0, infinity, hit));
  EXPECT_FALSE(Plane().intersect(Ray{{0, 0, 1}, {1, 0, 0}}, 0.0, infinity, hit));
}

TEST(PlaneTest, BehindAndBeyondTMaxMiss) {
  ShapeHit hit;
  EXPECT_FALSE(Plane().intersect(Ray{{0, 0, -3}, {0, 0, -1}}, 0.0, infinity, hit));
  EXPECT_FALSE(Plane().intersect(Ray{{0, 0, -3}, {0, 0, 1}}, 0.0, 2.5, hit));
}

TEST(PlaneTest, BoundsAreInfiniteInXAndYAndFlatInZ) {
  const Bounds3 bounds = Plane().objectBounds();
  EXPECT_EQ(bounds.lower, Point3(-infinity, -infinity, 0));
  EXPECT_EQ(bounds.upper, Point3(infinity, infinity, 0));
}

TEST(PlaneTest, SpawnedRaysDoNotReHit) {
  std::mt19937_64 random(9);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const Point3 from(100 * uniform(random), 100 * uniform(random), 1 + uniform(random));
    const Vec3 direction(uniform(random), uniform(random), -0.1 - std::abs(uniform(random)));
    ShapeHit hit;
    ASSERT_TRUE(Plane().intersect(Ray{from, direction}, 0.0, infinity, hit));
    EXPECT_EQ(hit.point.z, 0.0);
    for (const double side : {1.0, -1.0}) {
      const Vec3 w = side * glm::normalize(Vec3(uniform(random), uniform(random), 1.0));
      ShapeHit again;
      EXPECT_FALSE(Plane().intersect(
          Ray{offsetRayOrigin(hit.point, hit.pointError, hit.normal, w), w}, 0.0, infinity, again));
    }
  }
}

TEST(PlaneTest, ScaledRaysScaleTheHitParameter) {
  const Ray base{{0.3, -0.2, 5}, {0.01, 0.02, -1}};
  ShapeHit reference;
  ASSERT_TRUE(Plane().intersect(base, 0.0, infinity, reference));
  for (const double scale : {1e-4, 1e6}) {
    ShapeHit hit;
    ASSERT_TRUE(Plane().intersect(Ray{base.origin, base.direction / scale}, 0.0, infinity, hit));
    EXPECT_NEAR(hit.t, reference.t * scale, 4e-16 * reference.t * scale);
  }
}

// The scene's slab test and frame with a plane under several placements: every ray that
// should meet the plane does, through the bounds test.
TEST(PlaneTest, SceneIntersectorFindsPlanesUnderAnyPlacement) {
  const auto plane = std::make_shared<Plane>();
  const Transform placements[] = {
      Transform(),
      Transform::translate({0, -1, 0}) * Transform::rotate(90, {1, 0, 0}),  // a floor y = -1
      Transform::rotate(30, {1, 0.2, 0}) * Transform::scale({2, 3, 4}),
      Transform::translate({5, 5, 5}) * Transform::rotate(45, {0, 1, 0})};
  std::mt19937_64 random(13);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (const Transform& placement : placements) {
    Scene scene;
    SceneObject object;
    object.shape = plane;
    object.worldFromObject = placement;
    scene.objects.push_back(object);
    EXPECT_TRUE(scene.worldBounds().empty());  // an infinite plane does not frame the scene
    const SceneIntersector intersector(scene);
    int hits = 0;
    for (int i = 0; i < 200; ++i) {
      const Ray ray{{10 * uniform(random), 10 * uniform(random), 10 * uniform(random)},
                    {uniform(random), uniform(random), uniform(random)}};
      ShapeHit expected;
      const bool shouldHit =
          plane->intersect(placement.applyInverseToRay(ray), 0.0, infinity, expected);
      SurfaceInteraction interaction;
      ASSERT_EQ(intersector.intersect(ray, infinity, interaction), shouldHit) << i;
      if (shouldHit) {
        ++hits;
        EXPECT_EQ(interaction.t, expected.t);
      }
    }
    EXPECT_GT(hits, 50);
  }
}

// Transform::applyToBounds multiplies the infinite corners by the matrix, and 0 * infinity
// is NaN: a plane's world bounds come out empty (lower +inf, upper -inf) rather than
// infinite. SceneIntersector's slab test happens to let every ray through such a box, but a
// union of a plane and a sphere gets the sphere's box only and loses the plane outside it.
// Enable when applyToBounds treats 0 * infinity as 0 (render/transform.cpp).
TEST(PlaneTest, WorldBoundsOfAPlaneAndOfAUnionContainThePlane) {
  SceneObject planeObject;
  planeObject.shape = std::make_shared<Plane>();
  planeObject.worldFromObject = Transform::translate({0, 0, 1});
  const Bounds3 bounds = worldBoundsOf(planeObject);
  EXPECT_EQ(bounds.lower, Point3(-infinity, -infinity, 1));
  EXPECT_EQ(bounds.upper, Point3(infinity, infinity, 1));
  SceneObject sphereObject;
  sphereObject.shape = std::make_shared<Sphere>();
  SceneObject both;
  both.operation = BooleanOperation::unionOf;
  both.operands = {planeObject, sphereObject};
  EXPECT_EQ(worldBoundsOf(both).upper.x, infinity);
}

}  // namespace
}  // namespace hillray

namespace hillray {
namespace {

TEST(PlaneTest, RotatedPlaneBoundsCoverThePlane) {
  // Turned 30 degrees about z, the plane z = 0 still spans all of x and y; turned about x it
  // leans into z, so its box spans every axis. No bound may come out NaN.
  const Bounds3 planeBox = Plane().objectBounds();
  const Bounds3 aboutZ = Transform::rotate(30, {0, 0, 1}).applyToBounds(planeBox);
  EXPECT_EQ(aboutZ.lower, Point3(-infinity, -infinity, 0));
  EXPECT_EQ(aboutZ.upper, Point3(infinity, infinity, 0));
  const Bounds3 aboutX = Transform::rotate(30, {1, 0, 0}).applyToBounds(planeBox);
  EXPECT_EQ(aboutX.lower, Point3(-infinity));
  EXPECT_EQ(aboutX.upper, Point3(infinity));
}

}  // namespace
}  // namespace hillray
