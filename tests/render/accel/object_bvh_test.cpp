// The object BVH: the nearest hit through it is the one testing every object finds, exactly.
#include "render/intersection.hpp"
#include "render/accel/object_bvh.hpp"
#include "render/camera.hpp"
#include "render/lane_vectors.hpp"
#include "render/shapes/cube.hpp"
#include "render/shapes/plane.hpp"
#include "render/shapes/platonic_solids.hpp"
#include "render/shapes/sphere.hpp"
#include "render/shapes/square.hpp"
#include "render/shapes/tapered_cylinder.hpp"

#include "tests/support/same_bits.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

namespace hillray {
namespace {

using testing_support::cameraPacketIsEachRaysOwn;
using testing_support::packetIsEachRaysOwn;
using testing_support::PacketCounters;
using testing_support::sameBits;

SceneObject placed(std::shared_ptr<const Shape> shape, const Transform& worldFromObject) {
  SceneObject object;
  object.shape = std::move(shape);
  object.worldFromObject = worldFromObject;
  return object;
}

SceneObject boolean(BooleanOperation operation, std::vector<SceneObject> operands) {
  SceneObject object;
  object.operation = operation;
  object.operands = std::move(operands);
  return object;
}

// `count` objects of every kind (Booleans among them) placed at random within +-20 * spread,
// and two planes where withUnbounded.
Scene randomScene(std::mt19937_64& random, int count, bool withUnbounded, double spread = 1.0) {
  std::uniform_real_distribution<double> position(-20.0 * spread, 20.0 * spread);
  std::uniform_real_distribution<double> size(0.05, 2.0);
  std::uniform_real_distribution<double> angle(0.0, 360.0);
  std::uniform_int_distribution<int> kind(0, 6);
  const auto sphere = std::make_shared<Sphere>();
  const auto cube = std::make_shared<Cube>();
  const auto cone = std::make_shared<TaperedCylinder>(0.3);
  const auto square = std::make_shared<Square>();
  const auto octahedron = makeOctahedron();
  Scene scene;
  for (int i = 0; i < count; ++i) {
    const Transform where =
        Transform::translate(Vec3(position(random), position(random), position(random))) *
        Transform::rotate(angle(random), Vec3(position(random), position(random), 1.0)) *
        Transform::scale(Vec3(size(random), size(random), size(random)));
    switch (kind(random)) {
      case 0: scene.objects.push_back(placed(sphere, where)); break;
      case 1: scene.objects.push_back(placed(cube, where)); break;
      case 2: scene.objects.push_back(placed(cone, where)); break;
      case 3: scene.objects.push_back(placed(square, where)); break;
      case 4: scene.objects.push_back(placed(octahedron, where)); break;
      case 5:
        scene.objects.push_back(boolean(BooleanOperation::differenceOf,
                                        {placed(cube, where),
                                         placed(sphere, where * Transform::scale(Vec3(1.2)))}));
        break;
      default:
        scene.objects.push_back(boolean(
            BooleanOperation::unionOf,
            {placed(sphere, where), placed(sphere, where * Transform::translate(Vec3(1, 0, 0)))}));
        break;
    }
  }
  if (withUnbounded) {
    scene.objects.push_back(placed(std::make_shared<Plane>(), Transform::translate(Vec3(0, 0, -21))));
    scene.objects.push_back(placed(std::make_shared<Plane>(),
                                   Transform::rotate(37.0, Vec3(1, 2, 3)) *
                                       Transform::translate(Vec3(0, 0, -25))));
  }
  return scene;
}

Ray randomRay(std::mt19937_64& random) {
  std::uniform_real_distribution<double> position(-30.0, 30.0);
  std::uniform_real_distribution<double> direction(-1.0, 1.0);
  std::uniform_int_distribution<int> axisAligned(0, 5);
  Ray ray{Point3(position(random), position(random), position(random)),
          Vec3(direction(random), direction(random), direction(random))};
  // Every sixth ray is parallel to one or two axes' slabs.
  switch (axisAligned(random)) {
    case 0: ray.direction.x = 0.0; break;
    case 1: ray.direction.y = 0.0; ray.direction.z = 0.0; break;
    default: break;
  }
  if (ray.direction == Vec3(0.0)) ray.direction.x = 1.0;
  return ray;
}


int expectSameAsEveryObject(const Scene& scene, std::mt19937_64& random, int rays) {
  const SceneIntersector intersector(scene);
  int hits = 0;
  for (int i = 0; i < rays; ++i) {
    const Ray ray = randomRay(random);
    SurfaceInteraction viaBvh, reference;
    const bool found = intersector.intersect(ray, infinity, viaBvh);
    EXPECT_EQ(found, intersector.intersectEveryObject(ray, infinity, reference)) << "ray " << i;
    if (!found) continue;
    ++hits;
    EXPECT_EQ(viaBvh.t, reference.t) << "ray " << i;
    EXPECT_EQ(viaBvh.object, reference.object) << "ray " << i;
    EXPECT_EQ(viaBvh.normal, reference.normal) << "ray " << i;
    // Every field, bit for bit: intersect keeps the nearest hit in one of two slots while
    // the next shape writes the other (a wrong slot would give another shape's point).
    EXPECT_TRUE(sameBits(viaBvh.point, reference.point)) << "ray " << i;
    EXPECT_TRUE(sameBits(viaBvh.pointError, reference.pointError)) << "ray " << i;
    EXPECT_TRUE(sameBits(viaBvh.normal, reference.normal)) << "ray " << i;
    EXPECT_TRUE(sameBits(viaBvh.geometricNormal, reference.geometricNormal)) << "ray " << i;
  }
  return hits;
}

TEST(ObjectBvhTest, NearestHitEqualsTestingEveryObject) {
  std::mt19937_64 random(1);
  for (int count : {0, 1, 2, 3, 5, 17, 100, 1000}) {
    const Scene scene = randomScene(random, count, false);
    const int hits = expectSameAsEveryObject(scene, random, 3000);
    if (count >= 100) {
      EXPECT_GT(hits, 100);  // the test tests something
    }
  }
}

TEST(ObjectBvhTest, UnboundedObjectsAreTestedAlways) {
  std::mt19937_64 random(2);
  const Scene scene = randomScene(random, 300, true);
  const SceneIntersector intersector(scene);
  EXPECT_EQ(intersector.bvh().unbounded().size(), 2u);
  EXPECT_GT(expectSameAsEveryObject(scene, random, 5000), 1000);
}

TEST(ObjectBvhTest, ShadowLengthRaysStopAtTMax) {
  std::mt19937_64 random(3);
  const Scene scene = randomScene(random, 500, true);
  const SceneIntersector intersector(scene);
  std::uniform_real_distribution<double> limit(0.0, 40.0);
  for (int i = 0; i < 3000; ++i) {
    const Ray ray = randomRay(random);
    const double tMax = limit(random);
    SurfaceInteraction viaBvh, reference;
    const bool found = intersector.intersect(ray, tMax, viaBvh);
    ASSERT_EQ(found, intersector.intersectEveryObject(ray, tMax, reference));
    if (found) {
      ASSERT_LT(viaBvh.t, tMax);
      ASSERT_EQ(viaBvh.t, reference.t);
      ASSERT_EQ(viaBvh.object, reference.object);
    }
  }
}


// A packet of `count` rays: from one point through a small fan of directions (camera rays
// of neighbouring pixels; the fan may straddle an axis, so their signs may differ), or, for
// `scattered`, from anywhere with directions of one random sign per axis.
std::vector<Ray> packetOfRays(std::mt19937_64& random, int count, bool scattered) {
  std::uniform_real_distribution<double> position(-30.0, 30.0);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> spread(-0.02, 0.02);
  const Point3 eye(position(random), position(random), position(random));
  const Vec3 centre(unit(random), unit(random), unit(random));
  const Vec3 sign(unit(random) < 0 ? -1.0 : 1.0, unit(random) < 0 ? -1.0 : 1.0, unit(random) < 0 ? -1.0 : 1.0);
  std::vector<Ray> rays;
  for (int i = 0; i < count; ++i) {
    if (scattered) {
      rays.push_back(Ray{Point3(position(random), position(random), position(random)),
                         sign * glm::abs(Vec3(unit(random), unit(random), unit(random)))});
    } else {
      rays.push_back(Ray{eye, centre + Vec3(spread(random), spread(random), spread(random))});
    }
    if (i % 7 == 3) rays.back().direction.y = 0.0;  // parallel to a slab, now and then
  }
  return rays;
}

// Every packet's answers are, bit for bit, those of intersect() ray by ray, with the same
// statistics; returns the hits.
int expectPacketsAsSingleRays(const Scene& scene, std::mt19937_64& random, int packets) {
  const SceneIntersector intersector(scene);
  std::uniform_int_distribution<int> size(1, SceneIntersector::packetCapacity);
  int hits = 0;
  for (int p = 0; p < packets; ++p) {
    const std::vector<Ray> rays = packetOfRays(random, size(random), p % 3 == 2);
    std::vector<SurfaceInteraction> single;
    std::uint32_t hitLanes = 0;
    EXPECT_TRUE(packetIsEachRaysOwn(intersector, rays, single, hitLanes)) << "packet " << p;
    hits += std::popcount(hitLanes);
  }
  return hits;
}

TEST(ObjectBvhTest, PacketsGiveEachRayItsOwnNearestHitBitForBit) {
  std::mt19937_64 random(5);
  for (int count : {0, 1, 2, 5, 17, 300, 2000}) {
    const Scene scene = randomScene(random, count, count == 300);
    const int hits = expectPacketsAsSingleRays(scene, random, 600);
    if (count >= 300) {
      EXPECT_GT(hits, 500);  // the test tests something
    }
  }
}

// Camera packets through a cell's candidate list (SceneIntersector::cameraCandidates, as the
// renderer makes one per tile) are, bit for bit and count for count, each ray's own walk of
// the BVH: random cameras among random scenes (Booleans, planes, up to 2000 objects, where
// the list overflows and the packets walk the tree), cells of 32 pixels, of one pixel and of
// the whole image, packets of pixel centres and of samples anywhere in the cell, on its edges
// and corners.
TEST(ObjectBvhTest, CameraCellCandidatesGiveEachRayItsOwnNearestHitBitForBit) {
  std::mt19937_64 random(9);
  std::uniform_real_distribution<double> position(-40.0, 40.0);
  std::uniform_real_distribution<double> target(-15.0, 15.0);
  std::uniform_real_distribution<double> angle(10.0, 120.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> size(8, 640);
  std::uniform_int_distribution<int> packetSize(1, SceneIntersector::packetCapacity);
  int culled = 0, empty = 0, overflowed = 0, hits = 0, packets = 0;
  for (int count : {1, 3, 6, 17, 60, 300, 2000}) {
    for (int s = 0; s < 4; ++s) {
      const Scene scene = randomScene(random, count, s == 3);
      const SceneIntersector intersector(scene);
      for (int c = 0; c < 6; ++c) {
        CameraSpec spec;
        spec.eye = Point3(position(random), position(random), position(random));
        spec.look = Point3(target(random), target(random), target(random));
        spec.up = Vec3(0, 1, 0);
        spec.viewAngleDegrees = angle(random);
        if (spec.eye == spec.look) continue;
        const int width = size(random), height = size(random);
        const PerspectiveCamera camera(spec, width, height);
        for (int cell = 0; cell < 12; ++cell) {
          const double side = cell < 9 ? 32.0 : (cell < 11 ? 1.0 : 1024.0);
          const double x0 = std::floor(unit(random) * width / side) * side;
          const double y0 = std::floor(unit(random) * height / side) * side;
          const auto ranges = camera.directionRangesThrough(camera.screenX(x0), camera.screenX(x0 + side),
                                                            camera.screenY(y0 + side), camera.screenY(y0));
          SceneIntersector::CameraCandidates candidates;
          intersector.cameraCandidates(RayRegionBoxTest(camera.eye(), ranges.low, ranges.high), candidates);
          if (candidates.usable && candidates.count < int(scene.objects.size())) ++culled;
          if (candidates.usable && candidates.count == 0) ++empty;
          if (!candidates.usable && count >= 300) ++overflowed;
          for (int p = 0; p < 6; ++p, ++packets) {
            const int n = packetSize(random);
            std::vector<Ray> rays(static_cast<std::size_t>(n));
            double xs[SceneIntersector::packetCapacity], ys[SceneIntersector::packetCapacity];
            for (int i = 0; i < n; ++i) {
              double x = p < 3 ? x0 + std::min(side, 4.0) * ((i % 4 + 0.5) / 4.0) : x0 + unit(random) * side;
              double y = p < 3 ? y0 + std::min(side, 4.0) * ((i / 4 + 0.5) / 4.0) : y0 + unit(random) * side;
              if (p == 5 && i < 4) x = i & 1 ? x0 + side : x0, y = i & 2 ? y0 + side : y0;  // the corners
              xs[i] = camera.screenX(x);
              ys[i] = camera.screenY(y);
            }
            camera.raysThrough(xs, ys, std::size_t(n), rays.data());
            std::vector<SurfaceInteraction> single;
            std::uint32_t hitLanes = 0;
            ASSERT_TRUE(cameraPacketIsEachRaysOwn(intersector, rays, single, hitLanes, &candidates))
                << count << " objects, scene " << s << ", camera " << c << ", cell " << cell << ", packet " << p;
            // The camera's entry without a list: the BVH's walk, from the same lanes.
            std::uint32_t walkedLanes = 0;
            ASSERT_TRUE(cameraPacketIsEachRaysOwn(intersector, rays, single, walkedLanes, nullptr))
                << count << " objects, scene " << s << ", camera " << c << ", cell " << cell << ", packet " << p;
            if (candidates.usable) hits += std::popcount(hitLanes);
          }
        }
      }
    }
  }
  // The test tests something: lists that leave objects out, empty ones, overflowing ones,
  // and hits through the lists.
  EXPECT_GT(culled, 200);
  EXPECT_GT(empty, 50);
  EXPECT_GT(overflowed, 10);
  EXPECT_GT(hits, 5000);
  EXPECT_GT(packets, 8000);
}

// Where a packet's shadow feelers run: to one light at random, from scattered points (even
// packets) or from near one point (odd ones), stopping at the light (tMax 1) but for every
// fifth packet, whose feelers have a random length. The light and the point are drawn first.
class FeelerDraws {
 public:
  // Points within +-30 * spread.
  FeelerDraws(std::mt19937_64& random, int packet, double spread)
      : random_(random), packet_(packet), position_(-30.0 * spread, 30.0 * spread) {}
  Point3 origin() {
    return packet_ % 2 == 0 ? point() : around_ + Vec3(near_(random_), near_(random_), near_(random_));
  }
  double tMax() { return packet_ % 5 == 4 ? length_(random_) : 1.0; }
  const Point3& light() const { return light_; }

 private:
  Point3 point() { return Point3(position_(random_), position_(random_), position_(random_)); }

  std::mt19937_64& random_;
  int packet_;
  std::uniform_real_distribution<double> position_;
  std::uniform_real_distribution<double> near_{-0.5, 0.5};
  std::uniform_real_distribution<double> length_{0.0, 2.0};
  // Drawn in this order, once the distributions above are made.
  Point3 light_ = point();
  Point3 around_ = point();
};

// Every packet of shadow feelers is answered, ray by ray, as occluded() answers each alone,
// with the same statistics: feelers from scattered points (or from near one point) to one
// light, stopping at it (tMax 1), and now and then rays of random length; returns the
// feelers blocked.
int expectFeelerPacketsAsSingleFeelers(const Scene& scene, std::mt19937_64& random, int packets, double spread) {
  const SceneIntersector intersector(scene);
  std::uniform_int_distribution<int> size(1, SceneIntersector::packetCapacity);
  int blocked = 0;
  for (int p = 0; p < packets; ++p) {
    FeelerDraws draws(random, p, spread);
    const int n = size(random);
    std::vector<Ray> rays;
    std::vector<double> tMax;
    for (int i = 0; i < n; ++i) {
      const Point3 from = draws.origin();
      rays.push_back(Ray{from, draws.light() - from});
      tMax.push_back(draws.tMax());
      if (i % 6 == 5) rays.back().direction.x = 0.0;  // parallel to a slab, now and then
    }
    PacketCounters counters;
    const std::uint32_t viaPacket = counters.run([&] { return intersector.occludedPacket(rays, tMax); });
    for (int i = 0; i < n; ++i) {
      const bool alone = intersector.occluded(rays[std::size_t(i)], tMax[std::size_t(i)]);
      EXPECT_EQ(((viaPacket >> i) & 1u) != 0, alone) << "packet " << p << " ray " << i;
      blocked += alone;
    }
    EXPECT_EQ(viaPacket >> n, 0u);
    EXPECT_TRUE(counters.sameTestsAndHits()) << "packet " << p;
  }
  return blocked;
}

// Every packet of shadow feelers laid out by coordinate (SceneIntersector::occludedLanes, as
// a packet's shading makes them: not every lane wanted, the others holding rays of their own)
// is answered, for the lanes wanted, as occluded() answers each alone, with the same
// statistics, and says nothing of the others; returns the feelers blocked.
int expectFeelerLanesAsSingleFeelers(const Scene& scene, std::mt19937_64& random, int packets, double spread) {
  const SceneIntersector intersector(scene);
  constexpr int capacity = SceneIntersector::packetCapacity;
  std::uniform_int_distribution<int> size(1, capacity);
  int blocked = 0;
  for (int p = 0; p < packets; ++p) {
    FeelerDraws draws(random, p, spread);
    const int count = size(random);
    const double tMax = draws.tMax();
    LaneVectors origins, directions;
    for (int i = 0; i < filledLanes(count); ++i) {
      const Point3 from = draws.origin();
      origins.set(i, from);
      directions.set(i, draws.light() - from);
      if (i % 6 == 5) directions.x[i] = 0.0;  // parallel to a slab, now and then
    }
    const std::uint32_t lanes = (1u << count) - 1u;
    const std::uint32_t wanted = p % 3 == 0 ? lanes : std::uint32_t(random()) & lanes;
    // Some lanes not wanted run another way (which would part the packet's signs).
    for (int i = 0; i < filledLanes(count); ++i)
      if (((wanted >> i) & 1u) == 0 && p % 4 == 1) directions.set(i, -directions[i]);
    PacketCounters counters;
    const std::uint32_t viaLanes =
        counters.run([&] { return intersector.occludedLanes(origins, directions, count, wanted, tMax); });
    for (int i = 0; i < count; ++i) {
      if (((wanted >> i) & 1u) == 0) continue;
      const bool alone = intersector.occluded(Ray{origins[i], directions[i]}, tMax);
      EXPECT_EQ(((viaLanes >> i) & 1u) != 0, alone) << "packet " << p << " lane " << i;
      blocked += alone;
    }
    EXPECT_EQ(viaLanes & ~wanted, 0u) << "packet " << p;
    EXPECT_TRUE(counters.sameTestsAndHits()) << "packet " << p;
  }
  return blocked;
}

// A test of feeler packets (expectFeelerPacketsAsSingleFeelers or its lanes' form, 800
// packets a scene) over random scenes of 0 to 2000 objects, with planes in those of 17 and
// 300; in the scenes of 300 objects and more it must find more than `fewestBlocked` feelers
// blocked (the test tests something).
void expectOverRandomScenes(int (*test)(const Scene&, std::mt19937_64&, int, double), std::uint64_t seed,
                            int fewestBlocked) {
  std::mt19937_64 random(seed);
  for (int count : {0, 1, 2, 5, 17, 300, 2000}) {
    const Scene scene = randomScene(random, count, count == 17 || count == 300);
    const int blocked = test(scene, random, 800, 1.0);
    if (count >= 300) {
      EXPECT_GT(blocked, fewestBlocked) << count << " objects";
    }
  }
}

// The same over small scenes (at most ObjectBvh::flatListLimit objects in the tree, whose
// feeler packets test the objects' boxes in the walk's order instead of walking it), the
// objects, the feelers' origins and the lights crowded into a few units, so that many feelers
// are blocked and the order of the objects tested decides the statistics; with planes in
// every other scene. It must find more than `fewestBlocked` feelers blocked over all of them.
void expectOverSmallCrowdedScenes(int (*test)(const Scene&, std::mt19937_64&, int, double), std::uint64_t seed,
                                  int fewestBlocked) {
  std::mt19937_64 random(seed);
  int blocked = 0;
  for (int round = 0; round < 24; ++round) {
    const int count = 1 + round % ObjectBvh::flatListLimit;
    const Scene scene = randomScene(random, count, round % 2 == 1, 0.1);
    blocked += test(scene, random, 300, 0.1);
  }
  EXPECT_GT(blocked, fewestBlocked);
}

TEST(ObjectBvhTest, FeelerPacketsGiveEachFeelerItsOwnAnswer) {
  expectOverRandomScenes(expectFeelerPacketsAsSingleFeelers, 6, 500);
  expectOverSmallCrowdedScenes(expectFeelerPacketsAsSingleFeelers, 16, 5000);
}

TEST(ObjectBvhTest, FeelerLanesGiveEachFeelerItsOwnAnswer) {
  expectOverRandomScenes(expectFeelerLanesAsSingleFeelers, 7, 300);
  expectOverSmallCrowdedScenes(expectFeelerLanesAsSingleFeelers, 17, 5000);
}

TEST(ObjectBvhTest, TreeIsWellFormed) {
  std::mt19937_64 random(4);
  const Scene scene = randomScene(random, 2000, true);
  std::vector<Bounds3> boxes;
  for (const SceneObject& object : scene.objects) boxes.push_back(worldBoundsOf(object));
  const ObjectBvh bvh(boxes);
  EXPECT_LE(bvh.depth(), ObjectBvh::maxDepth);
  // Every bounded primitive is in exactly one leaf; every leaf's box holds its primitives'.
  std::vector<int> seen(boxes.size(), 0);
  for (const BvhNode& node : bvh.nodes()) {
    if (node.count == 0) continue;
    EXPECT_LE(node.count, 4);
    for (std::uint32_t i = node.offset; i < node.offset + node.count; ++i) {
      const std::uint32_t p = bvh.order()[i];
      ++seen[p];
      for (int axis = 0; axis < 3; ++axis) {
        EXPECT_LE(node.bounds.lower[axis], boxes[p].lower[axis]);
        EXPECT_GE(node.bounds.upper[axis], boxes[p].upper[axis]);
      }
    }
  }
  for (std::uint32_t p : bvh.unbounded()) ++seen[p];
  for (std::size_t p = 0; p < boxes.size(); ++p) {
    EXPECT_EQ(seen[p], boxes[p].empty() ? 0 : 1) << p;
  }
}

}  // namespace
}  // namespace hillray
