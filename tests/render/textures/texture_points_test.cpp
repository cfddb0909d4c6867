// The object-space points at which solid textures are evaluated, four hits to an AVX register
// (render/textures/texture_points.hpp), against the hit-by-hit form, bit for bit.
#include "render/textures/texture_points.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "render/cpu_features.hpp"
#include "render/shapes/cube.hpp"
#include "tests/support/scene_objects.hpp"

namespace hillray {
namespace {

bool sameBits(const Point3& a, const Point3& b) {
  for (int axis = 0; axis < 3; ++axis) {
    if (std::bit_cast<std::uint64_t>(a[axis]) != std::bit_cast<std::uint64_t>(b[axis])) return false;
  }
  return true;
}

// Objects turned, scaled unevenly and moved; hits on them in runs of 1 to 16 (a packet's),
// mostly on one object, sometimes mixed: points near the object or far out, with error bounds
// of every size (zero among them), unit normals of every direction and along the axes (offsets
// of zero on the other axes), points whose pushed coordinates land on zero (the ulp step's
// special case, made hit by hit) and NaN normals.
TEST(TexturePointsTest, FourHitsInLanesAreEachHitsOwnPointBitForBit) {
  if (!processorHasAvx()) GTEST_SKIP() << "the four-lane form needs AVX";
  std::mt19937_64 random(77);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<SceneObject> objects;
  for (int i = 0; i < 8; ++i) {
    const Transform where = Transform::translate({5.0 * unit(random), 5.0 * unit(random), 5.0 * unit(random)}) *
                            Transform::rotate(180.0 * unit(random), {unit(random), unit(random), 1.0}) *
                            Transform::scale({0.1 + std::abs(unit(random)), 0.05 + std::abs(unit(random)), 2.0 + unit(random)});
    objects.push_back(testing_support::object(std::make_shared<Cube>(), i == 0 ? Transform() : where));
  }
  int differ = 0, hits = 0;
  for (int run = 0; hits < 400000; ++run) {
    const std::size_t n = 1 + std::size_t(run) % 16;
    std::vector<SurfaceInteraction> made(n);
    std::vector<const SurfaceInteraction*> on(n);
    const std::size_t first = std::size_t(run) % objects.size();
    for (std::size_t k = 0; k < n; ++k) {
      SurfaceInteraction& hit = made[k];
      hit.object = &objects[run % 5 == 0 ? std::size_t(random() % objects.size()) : first];
      const double reach = run % 7 == 0 ? 1e6 : 3.0;
      hit.point = Point3(reach * unit(random), reach * unit(random), reach * unit(random));
      const double bound = run % 9 == 0 ? 0.0 : std::ldexp(std::abs(unit(random)), -40 + int(random() % 30));
      hit.pointError = Vec3(bound, 2.0 * bound, 0.5 * bound);
      Vec3 normal(unit(random), unit(random), unit(random));
      if (run % 3 == 1) normal = Vec3(0.0, 1.0, 0.0);
      if (run % 11 == 2) normal = Vec3(-1.0, 0.0, 0.0);
      hit.normal = glm::normalize(normal);
      if (run % 13 == 3 && k == 1) hit.normal = Vec3(std::nan(""), 0.0, 0.0);
      if (run % 17 == 4 && k == 2) {
        // The object point's x on zero: a cube on the identity has the world point's own.
        hit.object = &objects[0];
        hit.point.x = 0.0;
        hit.normal = Vec3(0.0, 0.0, 1.0);
      }
      on[k] = &hit;
    }
    hits += int(n);
    std::vector<Point3> alone(n), four(n);
    texture_points::oneAtATime(on, alone);
    texture_points::fourAtATime(on, four);
    for (std::size_t k = 0; k < n; ++k) {
      if (!sameBits(alone[k], four[k]) && !(std::isnan(alone[k].x) && std::isnan(four[k].x))) ++differ;
      if (!sameBits(alone[k], solidTexturePoint(*on[k])) && !std::isnan(alone[k].x)) ++differ;
    }
  }
  EXPECT_EQ(differ, 0);
}

}  // namespace
}  // namespace hillray
