// Rays spawned off a surface (render/intersection.hpp spawnRay) stay on the side they leave
// towards when the object is placed by an anisotropic transform: the origin, offset in the
// world, goes back into object space through the stored inverse, whose rounding, and whose
// disagreement with the matrix, the offset must clear too (render/float_error.hpp,
// objectRoundTripError).

#include "render/intersection.hpp"
#include "render/shapes/cube.hpp"
#include "render/shapes/sphere.hpp"
#include "render/shapes/teapot.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <vector>

namespace hillray {
namespace {

Scene sceneOf(std::shared_ptr<const Shape> shape, const Transform& worldFromObject) {
  Scene scene;
  SceneObject object;
  object.shape = std::move(shape);
  object.worldFromObject = worldFromObject;
  scene.objects.push_back(object);
  return scene;
}

// The inline steps offsetRayOrigin rounds with give std::nextafter's values exactly.
TEST(SpawnRay, NextUpAndNextDownAreNextafter) {
  const double special[] = {0.0, -0.0, 1.0, -1.0, std::numeric_limits<double>::denorm_min(),
                            -std::numeric_limits<double>::denorm_min(),
                            std::numeric_limits<double>::min(), -std::numeric_limits<double>::min(),
                            std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
                            infinity, -infinity, 1e-300, -3.5e300, 0.1, -0.7};
  std::mt19937_64 random(10);
  std::vector<double> values(std::begin(special), std::end(special));
  std::uniform_real_distribution<double> uniform(-1e6, 1e6);
  for (int i = 0; i < 10000; ++i) values.push_back(uniform(random));
  for (int i = 0; i < 10000; ++i) {
    double x;
    const std::uint64_t bits = random();
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isnan(x)) values.push_back(x);
  }
  for (double x : values) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(nextUp(x)), std::bit_cast<std::uint64_t>(std::nextafter(x, infinity))) << x;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(nextDown(x)), std::bit_cast<std::uint64_t>(std::nextafter(x, -infinity))) << x;
  }
  EXPECT_TRUE(std::isnan(nextUp(std::nan(""))));
  EXPECT_TRUE(std::isnan(nextDown(std::nan(""))));
}

// A case the shape contract test found: the teapot stretched 5700 times more along one axis
// than another, and tilted. The stored inverse times the matrix is 8e-14 off the identity in
// one entry (the rotation's transpose is its inverse only to a few ulps, times the scale
// ratio), which took the spawned origin 7e-16 back across the triangle it left: the inward ray
// met that triangle again at t = 3e-15.
TEST(SpawnRayTest, ClearsTheDisagreementOfTheStoredInverseWithTheMatrix) {
  const Mat4 matrix(glm::dvec4(4.5995502284387033, -0.037572356479546799, 0.0086994607152337793, 0),
                    glm::dvec4(8.7177049126810824e-05, 0.010676943080277381, 2.1000761329696022e-05, 0),
                    glm::dvec4(-0.11588801158219983, -0.11856394711722444, 60.759858635134215, 0),
                    glm::dvec4(-0.29702936664152846, 0.046150144012570775, 0.33977948930684676, 1));
  const Mat4 inverse(glm::dvec4(0.21739727805876596, 0.7646763830851675, -3.139075549434724e-05, 0),
                     glm::dvec4(-0.0017758536429071123, 93.653160996037869, -3.2115590073453051e-05, 0),
                     glm::dvec4(0.00041117913407654242, 0.18420887580476747, 0.016458111932775264, 0),
                     glm::dvec4(0.064515621476562757, -4.1575659231928341, -0.0055999707045892456, 1));
  const Scene scene = sceneOf(makeTeapot(8), Transform(matrix, inverse));
  const SceneIntersector intersector(scene);
  const Ray ray{Point3(-6.1500108699345715, 0.14099209145199618, -21.5290985881716),
                Vec3(3.2048553086519402, -0.016256008086617795, -6.7131084314575009)};
  SurfaceInteraction hit;
  ASSERT_TRUE(intersector.intersect(ray, infinity, hit));
  const Vec3 inwards(0.96123553861210853, -0.06979347269718629, 0.26674915272209676);
  ASSERT_LT(glm::dot(inwards, hit.geometricNormal), 0.0);
  SurfaceInteraction again;
  if (intersector.intersect(spawnRay(hit, inwards), infinity, again)) {
    // Whatever it meets is elsewhere: beyond the two points' error boxes.
    const Vec3 apart = glm::abs(again.point - hit.point);
    const Vec3 boxes = again.pointError + hit.pointError;
    EXPECT_TRUE(apart.x > boxes.x || apart.y > boxes.y || apart.z > boxes.z)
        << "met again at t " << again.t;
  }
}

// Solids placed with scales of 1/100 to 100 per axis, rotated about random axes: a ray spawned
// inwards leaves the solid (its first hit is leaving, not the face it left), one spawned
// outwards meets nothing (the solids are convex). Before the round trip was cleared, 12 of
// these 32000 rays met the face they left again, half of them inward, half outward.
TEST(SpawnRayTest, RaysSpawnedOffAnisotropicallyPlacedSolidsStayOnTheirSide) {
  std::mt19937_64 random(20240611);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const auto unitVector = [&] {
    for (;;) {
      const Vec3 v(uniform(random), uniform(random), uniform(random));
      const double length = glm::length(v);
      if (length > 0.01 && length <= 1.0) return v / length;
    }
  };
  int inwardFailures = 0, outwardFailures = 0, spawned = 0;
  for (const std::shared_ptr<const Shape>& shape :
       {std::shared_ptr<const Shape>(std::make_shared<Cube>()),
        std::shared_ptr<const Shape>(std::make_shared<Sphere>())}) {
    for (int placement = 0; placement < 400; ++placement) {
      const Vec3 scale(std::pow(10.0, 2.0 * uniform(random)), std::pow(10.0, 2.0 * uniform(random)),
                       std::pow(10.0, 2.0 * uniform(random)));
      const Transform worldFromObject = Transform::translate(10.0 * unitVector()) *
                                        Transform::rotate(180.0 * (uniform(random) + 1.0), unitVector()) *
                                        Transform::scale(scale);
      const Scene scene = sceneOf(shape, worldFromObject);
      const SceneIntersector intersector(scene);
      for (int i = 0; i < 10; ++i) {
        const Point3 target = worldFromObject.applyToPoint(0.9 * unitVector());
        const Point3 eye = target + 50.0 * unitVector();
        SurfaceInteraction hit;
        if (!intersector.intersect(Ray{eye, target - eye}, infinity, hit)) continue;
        for (int j = 0; j < 4; ++j) {
          Vec3 w = unitVector();
          const bool outwards = glm::dot(w, hit.geometricNormal) > 0.0;
          SurfaceInteraction again;
          const bool met = intersector.intersect(spawnRay(hit, w), infinity, again);
          ++spawned;
          if (outwards && met) ++outwardFailures;
          if (!outwards && !(met && glm::dot(again.geometricNormal, w) > 0.0)) ++inwardFailures;
        }
      }
    }
  }
  EXPECT_GT(spawned, 20000);
  EXPECT_EQ(inwardFailures, 0) << "of " << spawned;
  EXPECT_EQ(outwardFailures, 0) << "of " << spawned;
}

}  // namespace
}  // namespace hillray
