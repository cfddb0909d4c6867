// The cube's packet entries (eight rays to an AVX-512 register where the processor has it,
// and four to an AVX register, both asked for) and the sphere's feeler entry (four rays to an
// AVX register, ray_lanes.hpp) against their scalar tests, lane by lane, bit for bit: packets of 1..16 rays
// with lanes masked off, random rays and edge ones (grazing faces, edges and corners, tangent
// to the sphere, origins inside and on the surface, directions parallel to faces with +0 and
// -0 components, tiny, huge and non-finite coordinates), error bounds as a transform leaves
// them, and each lane's tMax at its hit, just before and just after it.
#include "render/float_error.hpp"
#include "render/shapes/cube.hpp"
#include "render/shapes/sphere.hpp"
#include "render/shapes/ray_lanes.hpp"
#include "tests/support/same_bits.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace hillray {
namespace {

using testing_support::sameBits;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

struct Packet {
  std::vector<Ray> rays;
  std::vector<double> tMax;
  std::uint32_t lanes = 0;
  double tMin = 0.0;
};

// What the packet entries answered against the scalar tests, lane by lane.
struct Tally {
  int lanes = 0;  // lanes tested
  int hits = 0;
};

// Which of a shape's packet entries a test asks: its own (the widest the processor runs), or
// the cube's as without AVX-512.
enum class Entry { own, cubeFourWide };

// The packet entry of `shape` against intersect() lane by lane.
::testing::AssertionResult packetIsScalar(const Shape& shape, const Packet& packet, Tally& tally,
                                          Entry entry = Entry::own) {
  const std::size_t count = packet.rays.size();
  ShapeHit unset;
  unset.t = -7.0;
  std::vector<ShapeHit> hits(count, unset);
  const std::uint32_t found =
      entry == Entry::own
          ? shape.intersectPacket(packet.rays, packet.tMin, packet.tMax, packet.lanes, hits)
          : dynamic_cast<const Cube&>(shape).intersectPacketFourAtATime(packet.rays, packet.tMin, packet.tMax,
                                                                        packet.lanes, hits);
  if (count < 32 && (found >> count) != 0u)
    return ::testing::AssertionFailure() << "answers for lanes past the packet";
  for (std::size_t i = 0; i < count; ++i) {
    const bool asked = ((packet.lanes >> i) & 1u) != 0;
    const bool inFound = ((found >> i) & 1u) != 0;
    if (!asked) {
      if (inFound) return ::testing::AssertionFailure() << "lane " << i << " answered, not asked";
      continue;
    }
    ++tally.lanes;
    ShapeHit alone;
    const bool hit = shape.intersect(packet.rays[i], packet.tMin, packet.tMax[i], alone);
    if (inFound != hit)
      return ::testing::AssertionFailure() << "lane " << i << (hit ? " hits alone, not in the packet"
                                                                   : " hits in the packet, not alone");
    if (!hit) continue;
    ++tally.hits;
    if (!sameBits(hits[i], alone)) {
      return ::testing::AssertionFailure()
             << "lane " << i << ": the packet's hit is not the ray's own (t " << hits[i].t << " vs " << alone.t
             << ", normal " << hits[i].normal.x << " " << hits[i].normal.y << " " << hits[i].normal.z << " vs "
             << alone.normal.x << " " << alone.normal.y << " " << alone.normal.z << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

// The feeler entry (occludesPacket) of `shape` against occludes() lane by lane, and occludes()
// against intersect()'s verdict.
::testing::AssertionResult occlusionIsScalar(const Shape& shape, const Packet& packet, Tally& tally,
                                             Entry entry = Entry::own) {
  const std::size_t count = packet.rays.size();
  const std::uint32_t blocked =
      entry == Entry::own
          ? shape.occludesPacket(packet.rays, packet.tMin, packet.tMax, packet.lanes)
          : dynamic_cast<const Cube&>(shape).occludesPacketFourAtATime(packet.rays, packet.tMin, packet.tMax,
                                                                       packet.lanes);
  if ((blocked & ~packet.lanes) != 0u) return ::testing::AssertionFailure() << "answers for lanes not asked";
  for (std::size_t i = 0; i < count; ++i) {
    if (((packet.lanes >> i) & 1u) == 0) continue;
    ++tally.lanes;
    const bool alone = shape.occludes(packet.rays[i], packet.tMin, packet.tMax[i]);
    ShapeHit hit;
    if (alone != shape.intersect(packet.rays[i], packet.tMin, packet.tMax[i], hit))
      return ::testing::AssertionFailure() << "lane " << i << ": occludes is not intersect's verdict";
    if (((blocked >> i) & 1u) != (alone ? 1u : 0u))
      return ::testing::AssertionFailure() << "lane " << i << (alone ? " blocked alone, not in the packet"
                                                                     : " blocked in the packet, not alone");
    if (alone) ++tally.hits;
  }
  return ::testing::AssertionSuccess();
}

class RayMaker {
 public:
  // Rays about the cube, or about the unit sphere (`sphere`): its surface points, and rays
  // tangent to it.
  explicit RayMaker(std::uint64_t seed, bool sphere = false) : random_(seed), sphere_(sphere) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random_); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(random_); }
  Vec3 inBox(double r) { return Vec3(uniform(-r, r), uniform(-r, r), uniform(-r, r)); }
  // A point on the cube's surface: on a face, an edge or a corner.
  Vec3 onCube() {
    Vec3 p = inBox(1.0);
    const int fixed = 1 + pick(3);  // coordinates put on a face plane
    for (int k = 0; k < fixed; ++k) p[pick(3)] = pick(2) == 0 ? -1.0 : 1.0;
    return p;
  }
  // A direction component: random, or +0 / -0 now and then (parallel to a face pair).
  void zeroSome(Vec3& d) {
    for (int axis = 0; axis < 3; ++axis) {
      const int roll = pick(8);
      if (roll == 0) d[axis] = 0.0;
      if (roll == 1) d[axis] = -0.0;
    }
  }

  // A point on the unit sphere, to within rounding (a feeler's origin off a hit).
  Vec3 onSphere() {
    Vec3 p = inBox(1.0);
    if (glm::dot(p, p) < 1e-6) p = Vec3(0.0, 1.0, 0.0);
    return glm::normalize(p);
  }

  // One ray of a mix of kinds.
  Ray ray() {
    Ray ray;
    const Vec3 surface = sphere_ ? onSphere() : onCube();
    if (sphere_ && pick(4) == 0) {  // tangent to the sphere, or off it by a hair either way
      Vec3 across = glm::cross(surface, inBox(1.0));
      if (glm::dot(across, across) == 0.0) across = Vec3(1.0, 0.0, 0.0);
      ray.direction = across * uniform(0.1, 3.0);
      const double off = pick(3) == 0 ? 0.0 : uniform(-1e-9, 1e-9) * (pick(2) == 0 ? 1.0 : 1e-6);
      ray.origin = surface * (1.0 + off) - uniform(-3.0, 3.0) * ray.direction;
      return ray;
    }
    switch (pick(9)) {
      case 0:  // anywhere
        ray.origin = inBox(4.0);
        ray.direction = inBox(1.0);
        break;
      case 1:  // aimed at the surface from outside: faces, edges, corners
        ray.origin = inBox(4.0) * 2.0;
        ray.direction = surface - ray.origin;
        break;
      case 2:  // from inside
        ray.origin = inBox(0.99);
        ray.direction = inBox(1.0);
        break;
      case 3:  // leaving from the surface (a feeler off a hit), either way
        ray.origin = surface;
        ray.direction = inBox(1.0);
        break;
      case 4:  // grazing: along a face plane, through a face, an edge or a corner
        ray.origin = surface;
        ray.direction = inBox(1.0);
        for (int axis = 0; axis < 3; ++axis)
          if (std::abs(surface[axis]) == 1.0 && pick(2) == 0) ray.direction[axis] = pick(2) == 0 ? 0.0 : -0.0;
        ray.origin -= uniform(0.0, 3.0) * ray.direction;
        break;
      case 5:  // parallel to faces, now inside a slab, now outside, now in its plane
        ray.origin = inBox(2.0);
        for (int axis = 0; axis < 3; ++axis)
          if (pick(3) == 0) ray.origin[axis] = pick(2) == 0 ? 1.0 : -1.0;
        ray.direction = inBox(1.0);
        ray.direction[pick(3)] = pick(2) == 0 ? 0.0 : -0.0;
        break;
      case 6:  // extremes: tiny or zero directions, far origins, non-finite coordinates
        ray.origin = inBox(3.0);
        ray.direction = inBox(1.0);
        switch (pick(7)) {
          case 0: ray.direction *= 1e-160; break;
          case 1: ray.origin *= 1e160; break;
          case 2: ray.direction = Vec3(0.0); break;
          case 3: ray.direction[pick(3)] = pick(2) == 0 ? infinity : -infinity; break;
          case 4: ray.origin[pick(3)] = pick(2) == 0 ? infinity : -infinity; break;
          case 5: ray.direction[pick(3)] = nan; break;
          default: ray.origin = Vec3(pick(2) == 0 ? 1.0 : -1.0); ray.direction = -ray.origin; break;
        }
        break;
      default:  // near the surface, through it
        ray.origin = surface * uniform(0.5, 1.5);
        ray.direction = inBox(1.0);
        break;
    }
    if (pick(3) == 0) zeroSome(ray.direction);
    // Error bounds as a transform into object space leaves them, or none (a world ray).
    if (pick(3) != 0) {
      ray.originError = gamma(3) * glm::abs(ray.origin) * uniform(0.0, 4.0) + Vec3(uniform(0.0, 1e-15));
      ray.directionError = gamma(3) * glm::abs(ray.direction) * uniform(0.0, 4.0);
    }
    return ray;
  }

  // A packet of 1..16 rays, some lanes masked off (their rays NaN, never to be read), each
  // lane's tMax unlimited, random, or at its own hit (on it, just before, just after).
  Packet packet(const Shape& shape) {
    Packet p;
    const int count = 1 + pick(16);
    p.tMin = pick(4) == 0 ? (pick(2) == 0 ? uniform(0.0, 1.0) : -uniform(0.0, 1.0)) : 0.0;
    const int maskKind = pick(3);
    for (int i = 0; i < count; ++i) {
      const bool asked = maskKind == 0 || pick(maskKind == 1 ? 2 : 5) != 0;
      if (!asked) {
        p.rays.push_back(Ray{Vec3(nan), Vec3(nan), Vec3(nan), Vec3(nan)});
        p.tMax.push_back(nan);
        continue;
      }
      p.lanes |= 1u << i;
      p.rays.push_back(ray());
      double tMax = infinity;
      ShapeHit hit;
      switch (pick(5)) {
        case 0: tMax = uniform(0.0, 6.0); break;
        case 1:
        case 2:
          if (shape.intersect(p.rays.back(), p.tMin, infinity, hit)) {
            const int where = pick(3);
            tMax = where == 0 ? hit.t : std::nextafter(hit.t, where == 1 ? -infinity : infinity);
          }
          break;
        default: break;
      }
      p.tMax.push_back(tMax);
    }
    return p;
  }

 private:
  std::mt19937_64 random_;
  bool sphere_;
};

TEST(ShapePacketsTest, TheCubesPacketsAreEachRaysOwnAnswers) {
  const Cube shape;
  for (const Entry entry : {Entry::own, Entry::cubeFourWide}) {
    RayMaker maker(0x5eed0001u);
    Tally tally;
    int failures = 0;
    for (int p = 0; p < 40000 && failures < 5; ++p) {
      const Packet packet = maker.packet(shape);
      const ::testing::AssertionResult same = packetIsScalar(shape, packet, tally, entry);
      if (!same) {
        ++failures;
        ADD_FAILURE() << (entry == Entry::own ? "" : "four wide: ") << "packet " << p << " of "
                      << packet.rays.size() << " rays: " << same.message();
      }
    }
    // Enough of both answers to mean something.
    EXPECT_GT(tally.hits, tally.lanes / 5);
    EXPECT_LT(tally.hits, tally.lanes * 4 / 5);
  }
}

TEST(ShapePacketsTest, FeelerPacketsAreEachRaysOwnAnswers) {
  const Cube cube;
  const Sphere sphere;
  // The cube's own entry, the cube's four-wide one, the sphere's.
  for (const int which : {0, 1, 2}) {
    const bool isSphere = which == 2;
    const Entry entry = which == 1 ? Entry::cubeFourWide : Entry::own;
    const Shape& shape = isSphere ? static_cast<const Shape&>(sphere) : cube;
    RayMaker maker(isSphere ? 0x5eed0003u : 0x5eed0002u, isSphere);
    Tally tally;
    int failures = 0;
    for (int p = 0; p < 40000 && failures < 5; ++p) {
      const Packet packet = maker.packet(shape);
      const ::testing::AssertionResult same = occlusionIsScalar(shape, packet, tally, entry);
      if (!same) {
        ++failures;
        ADD_FAILURE() << (isSphere ? "sphere" : which == 1 ? "cube four wide" : "cube") << " packet " << p
                      << " of " << packet.rays.size() << " rays: " << same.message();
      }
    }
    EXPECT_GT(tally.hits, tally.lanes / 5) << (isSphere ? "sphere" : "cube");
    EXPECT_LT(tally.hits, tally.lanes * 4 / 5) << (isSphere ? "sphere" : "cube");
  }
}

// Hand-made edge rays, one to a lane, in packets of every size from one to sixteen: each
// group of four sees a different mix.
std::vector<Ray> edgeRays() {
  std::vector<Ray> rays;
  const auto add = [&](Point3 o, Vec3 d) { rays.push_back(Ray{o, d}); };
  add({0, 0, 5}, {0, 0, -1});                 // head on
  add({0.5, 1, 5}, {0, 0, -1});               // in a face plane: the closed cube's edge
  add({0.5, 1, 5}, {-0.0, -0.0, -1});         // the same with -0 components
  add({2, 2, 0}, {-1, -1, 0});                // at an edge
  add({3, 3, 3}, {-1, -1, -1});               // at a corner
  add({0, 1.0000001, 5}, {0, 0, -1});         // just outside a face plane, parallel
  add({0.2, 0.3, 0.1}, {1, 0.5, -0.25});      // inside
  add({0, 0, -5}, {0, 0, -1});                // moving away
  add({1, 0, 0}, {1, 0, 0});                  // on the surface, leaving
  add({1, 0, 0}, {-1, 0, 0});                 // on the surface, entering
  add({-5, 1, 0}, {1, 0, 0});                 // along a face plane
  add({0, 0, 0}, {0, 0, 0});                  // no direction
  add({0, 0, 1e300}, {0, 0, -1e-300});        // extreme
  add({0.5, 0.5, 5}, {0, 0, -infinity});      // a non-finite direction
  add({nan, 0, 5}, {0, 0, -1});               // a NaN origin
  add({4, -3, 2}, {-4, 3.0000001, -2});       // past the centre, nearly through it
  add({0, 1, 5}, {0, 0, -1});                 // tangent to the sphere, in the cube's top face
  return rays;
}

TEST(ShapePacketsTest, EdgeRaysInPacketsOfEverySize) {
  const Cube cube;
  const Sphere sphere;
  const std::vector<Ray> all = edgeRays();
  Tally tally, feelers;
  for (int count = 1; count <= 16; ++count) {
    for (int start = 0; start + count <= int(all.size()); ++start) {
      Packet packet;
      packet.rays.assign(all.begin() + start, all.begin() + start + count);
      packet.tMax.assign(std::size_t(count), infinity);
      for (std::uint32_t lanes : {(1u << count) - 1u, 0x5555u & ((1u << count) - 1u)}) {
        if (lanes == 0) continue;
        packet.lanes = lanes;
        for (double tMin : {0.0, -1.0, 1.0}) {
          packet.tMin = tMin;
          EXPECT_TRUE(packetIsScalar(cube, packet, tally)) << count << " rays from " << start;
          EXPECT_TRUE(packetIsScalar(cube, packet, tally, Entry::cubeFourWide)) << count << " rays from " << start;
          EXPECT_TRUE(occlusionIsScalar(cube, packet, feelers)) << count << " rays from " << start;
          EXPECT_TRUE(occlusionIsScalar(cube, packet, feelers, Entry::cubeFourWide))
              << count << " rays from " << start;
          EXPECT_TRUE(occlusionIsScalar(sphere, packet, feelers)) << count << " rays from " << start;
        }
      }
    }
  }
  EXPECT_GT(tally.hits, 0);
}

// The lane groups: every asked lane once, in increasing order, four to a group, the rest of
// a group repeating its first lane.
TEST(ShapePacketsTest, FourLaneGroupsCoverEachAskedLaneOnce) {
  for (std::uint32_t lanes : {0x1u, 0xffffu, 0x8001u, 0x1234u, 0xau, 0xfu, 0x1fu, 0x0u}) {
    avxLanes::FourLaneGroups groups(lanes);
    std::uint32_t seen = 0;
    int last = -1;
    for (avxLanes::FourLanes group; groups.next(group);) {
      ASSERT_GE(group.count, 1);
      ASSERT_LE(group.count, 4);
      for (int k = 0; k < 4; ++k) {
        if (k >= group.count) {
          EXPECT_EQ(group.index[k], group.index[0]);
          continue;
        }
        EXPECT_GT(group.index[k], last);
        last = group.index[k];
        seen |= 1u << group.index[k];
      }
      EXPECT_EQ(group.toPacket(0xfu), [&] {
        std::uint32_t bits = 0;
        for (int k = 0; k < group.count; ++k) bits |= 1u << group.index[k];
        return bits;
      }());
    }
    EXPECT_EQ(seen, lanes);
  }
}

}  // namespace
}  // namespace hillray
