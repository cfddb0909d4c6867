// Camera rays in packets through a scene of meshes: SceneIntersector::intersectPacket hands
// the rays that meet a mesh object to the mesh's packet entry (TriangleMesh::intersectPacket,
// Embree's packets), and each ray's hit is still, bit for bit, the one intersect() finds for
// it alone, with the same statistics.
#include "render/intersection.hpp"
#include "render/render_statistics.hpp"
#include "render/shapes/plane.hpp"
#include "render/shapes/sphere.hpp"
#include "render/shapes/triangle_mesh.hpp"
#include "tests/support/same_bits.hpp"
#include "tests/support/uv_sphere.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

namespace hillray {
namespace {

using testing_support::uvSphere;

SceneObject placed(std::shared_ptr<const Shape> shape, const Transform& worldFromObject) {
  SceneObject object;
  object.shape = std::move(shape);
  object.worldFromObject = worldFromObject;
  return object;
}

// Meshes (two shared by many objects, smooth and flat), spheres, a Boolean with a mesh
// operand and a plane, scattered over [-20, 20]^3.
Scene meshScene(std::mt19937_64& random, int count) {
  std::uniform_real_distribution<double> position(-20.0, 20.0);
  std::uniform_real_distribution<double> size(0.3, 4.0);
  std::uniform_real_distribution<double> angle(0.0, 360.0);
  const auto smooth = std::make_shared<TriangleMesh>(uvSphere(40, 20, true));
  const auto flat = std::make_shared<TriangleMesh>(uvSphere(24, 12, false));
  const auto sphere = std::make_shared<Sphere>();
  Scene scene;
  for (int i = 0; i < count; ++i) {
    const Transform where =
        Transform::translate(Vec3(position(random), position(random), position(random))) *
        Transform::rotate(angle(random), Vec3(position(random), position(random), 1.0)) *
        Transform::scale(Vec3(size(random), size(random), size(random)));
    switch (i % 5) {
      case 0:
      case 1: scene.objects.push_back(placed(smooth, where)); break;
      case 2: scene.objects.push_back(placed(flat, where)); break;
      case 3: scene.objects.push_back(placed(sphere, where)); break;
      default: {
        SceneObject difference;
        difference.operation = BooleanOperation::differenceOf;
        difference.operands = {placed(flat, where),
                               placed(sphere, where * Transform::translate(Vec3(0.5, 0.0, 0.0)))};
        scene.objects.push_back(std::move(difference));
      }
    }
  }
  scene.objects.push_back(placed(std::make_shared<Plane>(), Transform::translate(Vec3(0, 0, -25))));
  return scene;
}

using testing_support::packetIsEachRaysOwn;
using testing_support::PacketCounters;

TEST(MeshPackets, SceneIntersectorGivesEachRayItsOwnHitBitForBit) {
  std::mt19937_64 random(7);
  for (int count : {1, 6, 60}) {
    const Scene scene = meshScene(random, count);
    const SceneIntersector intersector(scene);
    std::uniform_real_distribution<double> position(-30.0, 30.0);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_int_distribution<int> width(1, SceneIntersector::packetCapacity);
    int hits = 0, meshHits = 0;
    for (int p = 0; p < 500; ++p) {
      // A fan from one eye towards one object (camera rays of neighbouring pixels), or rays
      // from anywhere with one sign per axis.
      const int n = width(random);
      const Point3 eye(position(random), position(random), position(random));
      const SceneObject& target = scene.objects[std::size_t(p) % scene.objects.size()];
      const Point3 towards = target.isBoolean() ? Point3(0.0) : target.worldFromObject.applyToPoint(Point3(0.0));
      const Vec3 sign(unit(random) < 0 ? -1.0 : 1.0, unit(random) < 0 ? -1.0 : 1.0, unit(random) < 0 ? -1.0 : 1.0);
      const double spread = p % 4 == 0 ? 0.3 : 0.03;
      std::vector<Ray> rays;
      for (int i = 0; i < n; ++i) {
        if (p % 3 == 2) {
          rays.push_back(Ray{Point3(position(random), position(random), position(random)),
                             sign * glm::abs(Vec3(unit(random), unit(random), unit(random)))});
        } else {
          rays.push_back(Ray{eye, glm::normalize(towards - eye) + spread * Vec3(unit(random), unit(random), unit(random))});
        }
      }
      std::vector<SurfaceInteraction> single;
      std::uint32_t hitLanes = 0;
      ASSERT_TRUE(packetIsEachRaysOwn(intersector, rays, single, hitLanes)) << count << " objects, packet " << p;
      for (std::uint32_t left = hitLanes; left != 0; left &= left - 1) {
        const SurfaceInteraction& hit = single[std::size_t(std::countr_zero(left))];
        ++hits;
        meshHits += hit.object->shape != nullptr && hit.object->shape->kind() == ShapeKind::mesh;
      }
    }
    EXPECT_GT(hits, 1000) << count << " objects";     // the test tests something
    EXPECT_GT(meshHits, 500) << count << " objects";  // most of it on meshes
  }
}

// Shadow feelers in packets through the same scenes: SceneIntersector::occludedPacket hands
// the feelers that meet a mesh object to the mesh's packet entry (TriangleMesh::occludesPacket,
// Embree's occlusion packets), and each feeler's answer is still occluded()'s for it alone,
// with the same statistics. Feelers leave the hits of a camera fan (spawned off the surface as
// the tracer spawns them) towards one light and stop at it; now and then they leave scattered
// points, or stop at a random fraction of the way.
TEST(MeshPackets, FeelerPacketsGiveEachFeelerItsOwnAnswer) {
  std::mt19937_64 random(8);
  for (int count : {1, 6, 60}) {
    const Scene scene = meshScene(random, count);
    const SceneIntersector intersector(scene);
    std::uniform_real_distribution<double> position(-30.0, 30.0);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> fraction(0.0, 1.5);
    std::uniform_int_distribution<int> width(1, SceneIntersector::packetCapacity);
    int blocked = 0, clear = 0, meshTests = 0;
    for (int p = 0; p < 500; ++p) {
      const int n = width(random);
      const Point3 eye(position(random), position(random), position(random));
      const Point3 light(position(random), position(random), position(random));
      const SceneObject& target = scene.objects[std::size_t(p) % scene.objects.size()];
      const Point3 towards = target.isBoolean() ? Point3(0.0) : target.worldFromObject.applyToPoint(Point3(0.0));
      std::vector<Ray> feelers;
      std::vector<double> tMax;
      for (int i = 0; feelers.size() < std::size_t(n) && i < 4 * n; ++i) {
        Point3 from(position(random), position(random), position(random));
        Ray feeler{from, light - from};
        if (p % 4 != 3) {
          const Ray camera{eye, glm::normalize(towards - eye) + 0.1 * Vec3(unit(random), unit(random), unit(random))};
          SurfaceInteraction hit;
          if (!intersector.intersect(camera, infinity, hit)) continue;
          feeler = spawnRay(hit, light - hit.point);
        }
        feelers.push_back(feeler);
        tMax.push_back(p % 5 == 4 ? fraction(random) : 1.0);
      }
      if (feelers.empty()) continue;
      PacketCounters counters;
      const std::uint32_t viaPacket = counters.run([&] { return intersector.occludedPacket(feelers, tMax); });
      for (std::size_t i = 0; i < feelers.size(); ++i) {
        const bool alone = intersector.occluded(feelers[i], tMax[i]);
        ASSERT_EQ(((viaPacket >> i) & 1u) != 0, alone) << count << " objects, packet " << p << " feeler " << i;
        (alone ? blocked : clear) += 1;
      }
      EXPECT_EQ(viaPacket >> feelers.size(), 0u);
      ASSERT_TRUE(counters.sameTestsAndHits()) << "packet " << p;
      meshTests += int(threadCounters().intersectionTests[shapeKindId(ShapeKind::mesh)] -
                       counters.before().intersectionTests[shapeKindId(ShapeKind::mesh)]);
    }
    // The test tests something: blocked and clear feelers, most tests on meshes.
    EXPECT_GT(blocked, 300) << count << " objects";
    EXPECT_GT(clear, 300) << count << " objects";
    EXPECT_GT(meshTests, 500) << count << " objects";
  }
}

}  // namespace
}  // namespace hillray
