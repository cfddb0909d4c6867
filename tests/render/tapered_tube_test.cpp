// The course's tapered tube: outer wall, inner wall (facing the axis), base and cap annuli;
// rays through the hole, along the axis, in the wall's plane; the thickness's range; error
// bounds that hold the exact surface.
#include "render/shapes/tapered_tube.hpp"

#include "render/cpu_features.hpp"
#include "render/shapes/tapered_tube_walls.hpp"

#include "tests/support/same_bits.hpp"

#include <gtest/gtest.h>

#include <bit>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace hillray {
namespace {

TEST(TaperedTubeTest, KindBoundsAndRejectedThicknesses) {
  const TaperedTube tube(0.6, 0.15);
  EXPECT_EQ(tube.kind(), ShapeKind::taperedTube);
  EXPECT_EQ(tube.objectBounds().lower, Point3(-1, -1, 0));
  EXPECT_EQ(tube.objectBounds().upper, Point3(1, 1, 1));
  EXPECT_EQ(TaperedTube(1.5, 0.2).objectBounds().upper, Point3(1.5, 1.5, 1));
  EXPECT_DOUBLE_EQ(tube.innerRadius(0.0), 0.85);
  EXPECT_DOUBLE_EQ(tube.innerRadius(1.0), 0.45);
  EXPECT_DOUBLE_EQ(tube.outerRadius(1.0), 0.6);
  EXPECT_THROW(TaperedTube(0.6, 0.0), std::invalid_argument);
  EXPECT_THROW(TaperedTube(0.6, 0.6), std::invalid_argument);   // the hole closes at the cap
  EXPECT_THROW(TaperedTube(1.5, 1.0), std::invalid_argument);   // ... and at the base
  EXPECT_THROW(TaperedTube(0.6, -0.1), std::invalid_argument);
  EXPECT_THROW(TaperedTube(std::nan(""), 0.1), std::invalid_argument);
  EXPECT_THROW(TaperedTube(0.6, std::nan("")), std::invalid_argument);
  EXPECT_NO_THROW(TaperedTube(1.0, 0.999));
}

TEST(TaperedTubeTest, AcrossTheStraightTubeBothWallsFaceOut) {
  const TaperedTube tube(1.0, 0.25);
  ShapeHit hit;
  // From outside along -x: the outer wall at x = 1, facing +x.
  ASSERT_TRUE(tube.intersect(Ray{{5, 0, 0.5}, {-1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.t, 4.0);
  EXPECT_EQ(hit.point, Point3(1, 0, 0.5));
  EXPECT_EQ(glm::normalize(hit.normal), Vec3(1, 0, 0));
  EXPECT_EQ(hit.geometricNormal, hit.normal);
  // From the axis: the inner wall at x = 0.75, its outward normal towards the axis.
  ASSERT_TRUE(tube.intersect(Ray{{0, 0, 0.5}, {1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.t, 0.75);
  EXPECT_EQ(hit.point, Point3(0.75, 0, 0.5));
  EXPECT_EQ(glm::normalize(hit.normal), Vec3(-1, 0, 0));
  // Past the first wall crossing, the next is the inner wall on the far side.
  ASSERT_TRUE(tube.intersect(Ray{{5, 0, 0.5}, {-1, 0, 0}}, 4.5, infinity, hit));
  EXPECT_EQ(hit.t, 5.75);
  EXPECT_EQ(glm::normalize(hit.normal), Vec3(1, 0, 0));  // the far inner wall faces +x
}

TEST(TaperedTubeTest, AlongTheAxisThroughTheHoleMissesAndTheAnnuliAreHit) {
  for (const double s : {0.6, 1.0, 1.5}) {
    const TaperedTube tube(s, 0.2);
    ShapeHit hit;
    EXPECT_FALSE(tube.intersect(Ray{{0, 0, -3}, {0, 0, 1}}, 0.0, infinity, hit)) << s;
    // Up through the base annulus at the middle of the wall.
    ASSERT_TRUE(tube.intersect(Ray{{0.9, 0, -3}, {0, 0, 1}}, 0.0, infinity, hit)) << s;
    EXPECT_EQ(hit.t, 3.0);
    EXPECT_EQ(hit.point, Point3(0.9, 0, 0));
    EXPECT_EQ(hit.normal, Vec3(0, 0, -1));
    // Down onto the cap annulus.
    ASSERT_TRUE(tube.intersect(Ray{{0, s - 0.1, 4}, {0, 0, -1}}, 0.0, infinity, hit)) << s;
    EXPECT_EQ(hit.t, 3.0);
    EXPECT_EQ(hit.point.z, 1.0);
    EXPECT_EQ(hit.normal, Vec3(0, 0, 1));
  }
}

TEST(TaperedTubeTest, WideningTubeSeenFromAboveShowsItsInnerWall) {
  // s = 1.5, w = 0.2: inner radius 0.8 at the base, 1.3 at the cap. A ray down at x = 1
  // passes the cap's hole and meets the inner wall where 0.8 + 0.5 z = 1: z = 0.4.
  const TaperedTube tube(1.5, 0.2);
  ShapeHit hit;
  ASSERT_TRUE(tube.intersect(Ray{{1, 0, 3}, {0, 0, -1}}, 0.0, infinity, hit));
  EXPECT_NEAR(hit.t, 2.6, 1e-15);
  EXPECT_NEAR(hit.point.z, 0.4, 1e-15);
  EXPECT_NEAR(hit.point.x, 1.0, 1e-15);
  // The inner wall's outward normal points towards the axis and up (the solid lies outside
  // and below it): -gradient of x^2 + y^2 - r(z)^2 with k = 0.5, r = 1: (-1, 0, 0.5).
  const Vec3 n = glm::normalize(hit.normal);
  EXPECT_LT(n.x, 0.0);
  EXPECT_GT(n.z, 0.0);
  EXPECT_NEAR(n.z / n.x, -0.5, 1e-14);
  // A narrowing tube hides its inner wall from above: straight down through the cap's hole
  // (s = 0.5, w = 0.2: hole 0.3 at the cap, wider below) the ray leaves by the base's hole.
  EXPECT_FALSE(TaperedTube(0.5, 0.2).intersect(Ray{{0.25, 0, 3}, {0, 0, -1}}, 0.0, infinity, hit));
}

TEST(TaperedTubeTest, ErrorBoundsHoldTheExactSurface) {
  // Random rays at the tube from afar and from near it: every hit point lies within its error
  // box of the surface it reports (the wall's radius or the annulus's plane).
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const auto& [s, w] : {std::pair{0.6, 0.15}, std::pair{1.0, 0.05}, std::pair{1.5, 0.3}}) {
    const TaperedTube tube(s, w);
    int hits = 0;
    for (int i = 0; i < 4000; ++i) {
      const double distance = (i % 2) ? 1e3 : 3.0;
      const Vec3 towards(unit(random) * 0.8, unit(random) * 0.8, 0.5 + unit(random) * 0.6);
      const Vec3 from = glm::normalize(Vec3(unit(random), unit(random), unit(random)));
      const Ray ray{towards + distance * from, -from};
      ShapeHit hit;
      if (!tube.intersect(ray, 0.0, infinity, hit)) continue;
      ++hits;
      const Point3& p = hit.point;
      const double rho = std::hypot(p.x, p.y);
      const double slack = glm::length(hit.pointError) * 2.0;
      const double dOuter = std::abs(rho - tube.outerRadius(p.z));
      const double dInner = std::abs(rho - tube.innerRadius(p.z));
      const double dPlane = std::min(std::abs(p.z), std::abs(p.z - 1.0));
      EXPECT_LE(std::min({dOuter, dInner, dPlane}), slack + 1e-300) << i;
      EXPECT_GE(p.z, 0.0);
      EXPECT_LE(p.z, 1.0);
      EXPECT_LE(rho, tube.outerRadius(p.z) + slack);
      EXPECT_GE(rho, tube.innerRadius(p.z) - slack);
    }
    EXPECT_GT(hits, 1000);
  }
}

// The hits a Boolean gathers in one solve (TaperedTube::hitsInOrder) against asking intersect
// again from each hit (Shape::hitsInOrder, the reference kept as the base class's loop): the
// same hits, bit for bit, in the same order, for random rays from afar, from near and inside
// the wall, along the axis and parallel to a generator (the a = 0 case), in the annuli's
// planes, from random tMin, in spans of every size (a full span continues from its last hit).
TEST(TaperedTubeTest, HitsInOrderAreThoseOfRepeatedIntersectBitForBit) {
  using testing_support::sameBits;
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 8);
  int compared = 0, multiple = 0;
  for (const auto& [s, w] : {std::pair{0.6, 0.15}, std::pair{1.0, 0.05}, std::pair{1.5, 0.3},
                             std::pair{0.3, 0.29}, std::pair{2.0, 0.9}}) {
    const TaperedTube tube(s, w);
    const double k = s - 1.0;
    for (int i = 0; i < 20000; ++i) {
      Ray ray;
      const Vec3 towards(unit(random) * 1.2, unit(random) * 1.2, 0.5 + unit(random) * 0.7);
      const Vec3 from = glm::normalize(Vec3(unit(random), unit(random), unit(random)));
      switch (pick(random)) {
        case 0: ray = Ray{towards + 1e3 * from, -from}; break;
        case 1: ray = Ray{towards, from}; break;  // from near or inside the wall
        case 2: ray = Ray{Point3(unit(random), unit(random), 3.0), Vec3(0, 0, -1)}; break;
        case 3: {
          // Parallel to a generator of the outer wall: direction (cos, sin) * k, 1 has a = 0.
          const double angle = unit(random) * 3.2;
          ray = Ray{towards + 4.0 * from, Vec3(k * std::cos(angle), k * std::sin(angle), 1.0)};
          if (unit(random) < 0.0) ray.direction = -ray.direction;
          break;
        }
        case 4: ray = Ray{Point3(towards.x, towards.y, (i % 2) ? 0.0 : 1.0),
                          Vec3(from.x, from.y, 0.0)}; break;  // in an annulus's plane
        case 5: ray = Ray{towards + 3.0 * from, -from * 1e-3}; break;  // short direction
        case 6: ray = Ray{Point3(1.0, 0.0, 0.5), Vec3(0.0, 1.0, 0.0)}; break;  // tangent
        case 7: {
          // In the outer wall itself, along its generator through (1 + k z0, 0, z0): a = b =
          // c = 0 exactly, so it meets the rim where the annulus is met at the same t, and
          // the two candidates of equal t must keep their order (the wall's first).
          const double z0 = 0.1 + 0.4 * (unit(random) + 1.0);
          ray = Ray{Point3(1.0 + k * z0, 0.0, z0), Vec3(k, 0.0, 1.0)};
          if (i % 2) ray.direction = -ray.direction;
          break;
        }
        default: ray = Ray{towards + 2.0 * from, -from + Vec3(0, 0, unit(random) * 1e-9)}; break;
      }
      const double tMin = (i % 3 == 0) ? unit(random) * 2.0 : 0.0;
      // The shadow feeler's answer without the hit is intersect's.
      const double tMax = (i % 2) ? infinity : std::abs(unit(random)) * 8.0;
      ShapeHit ignored;
      ASSERT_EQ(tube.occludes(ray, tMin, tMax), tube.intersect(ray, tMin, tMax, ignored)) << i;
      const std::size_t size = std::size_t(1 + i % 8);
      std::vector<ShapeHit> fast(size), slow(size);
      const std::size_t nFast = tube.hitsInOrder(ray, tMin, fast);
      const std::size_t nSlow = tube.Shape::hitsInOrder(ray, tMin, slow);
      ASSERT_EQ(nFast, nSlow) << "s " << s << " ray " << i;
      for (std::size_t j = 0; j < nFast; ++j) {
        ASSERT_TRUE(sameBits(fast[j], slow[j])) << "s " << s << " ray " << i << " hit " << j;
      }
      // The next span, from the last hit of a full one.
      if (nFast == size && nFast > 0) {
        const double next = fast[nFast - 1].t;
        std::vector<ShapeHit> fast2(8), slow2(8);
        const std::size_t more = tube.hitsInOrder(ray, next, fast2);
        ASSERT_EQ(more, tube.Shape::hitsInOrder(ray, next, slow2)) << i;
        for (std::size_t j = 0; j < more; ++j) ASSERT_TRUE(sameBits(fast2[j], slow2[j])) << i;
      }
      ++compared;
      if (nFast > 1) ++multiple;
    }
  }
  EXPECT_EQ(compared, 100000);
  EXPECT_GT(multiple, 10000);  // most of the comparisons have several hits in order
}

}  // namespace
// Both walls' roots at once in AVX's lanes are each wall's alone, bit for bit: rays from afar,
// from near and inside the walls, short and long directions, nearly along the axis and nearly
// along a generator (a small but nonzero a: the cancelling quadratic), tangent to a wall (a
// zero discriminant, q = 0 and a zero slope at the root), and rays meeting one wall's cone
// but not the other's.
TEST(TaperedTubeTest, BothWallsInLanesAreEachWallAloneBitForBit) {
  if (!processorHasAvx()) GTEST_SKIP() << "the four-lane form needs AVX";
  using testing_support::sameBits;
  std::mt19937_64 random(23);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 6);
  int compared = 0, oneWallOnly = 0, tangent = 0;
  for (const auto& [s, w] : {std::pair{0.6, 0.15}, std::pair{1.0, 0.05}, std::pair{1.5, 0.3},
                             std::pair{0.3, 0.29}, std::pair{2.0, 0.9}}) {
    const double k = s - 1.0;
    const double innerBase = 1.0 - w;
    for (int i = 0; i < 20000; ++i) {
      Point3 o;
      Vec3 d;
      const Vec3 towards(unit(random) * 1.2, unit(random) * 1.2, 0.5 + unit(random) * 0.7);
      const Vec3 from = glm::normalize(Vec3(unit(random), unit(random), unit(random)));
      switch (pick(random)) {
        case 0: o = towards + 30.0 * from; d = -from; break;
        case 1: o = towards; d = from; break;
        case 2: o = towards + 3.0 * from; d = -from * 1e-3; break;
        case 3: o = towards + 2.0 * from; d = Vec3(unit(random) * 1e-7, unit(random) * 1e-7, 1); break;
        case 4: {
          const double angle = unit(random) * 3.2;
          o = towards + 4.0 * from;
          d = Vec3(k * std::cos(angle), k * std::sin(angle), 1.0) + 1e-9 * from;
          break;
        }
        case 5: {
          // Tangent to one wall at height 0, along y: b = c = 0, a zero discriminant.
          const double r0 = (i % 2) ? 1.0 : innerBase;
          o = Point3(r0, 0.0, 0.0);
          d = Vec3(0.0, (i % 4 < 2) ? 1.0 : -2.5, 0.0);
          break;
        }
        default: o = towards + 2.0 * from; d = -from + Vec3(0, 0, unit(random) * 1e-9); break;
      }
      const double a = d.x * d.x + d.y * d.y - k * k * d.z * d.z;
      if (a == 0.0) continue;  // solved apart (tapered_tube.cpp)
      double together[4];
      const unsigned real = taperedWallRootsTogether(o, d, k, a, innerBase, together);
      double outer[2], inner[2];
      const bool outerReal = taperedWallRoots(o, d, k, a, 1.0, outer);
      const bool innerReal = taperedWallRoots(o, d, k, a, innerBase, inner);
      ASSERT_EQ(real, (outerReal ? 1u : 0u) | (innerReal ? 2u : 0u)) << "s " << s << " ray " << i;
      if (outerReal) {
        ASSERT_TRUE(sameBits(together[0], outer[0]) && sameBits(together[1], outer[1]))
            << "s " << s << " ray " << i << ": " << together[0] << " " << outer[0] << ", "
            << together[1] << " " << outer[1];
      }
      if (innerReal) {
        ASSERT_TRUE(sameBits(together[2], inner[0]) && sameBits(together[3], inner[1]))
            << "s " << s << " ray " << i << ": " << together[2] << " " << inner[0] << ", "
            << together[3] << " " << inner[1];
      }
      if (outerReal != innerReal) ++oneWallOnly;
      if ((outerReal && outer[0] == 0.0 && outer[1] == 0.0) ||
          (innerReal && inner[0] == 0.0 && inner[1] == 0.0)) {
        ++tangent;  // q = 0, and the slope at the root is 0
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 99000);
  EXPECT_GT(oneWallOnly, 3000);
  EXPECT_GT(tangent, 1000);
}

// A tube's packets two rays at a time (TaperedTube::intersectPacket, occludesPacket: two rays'
// walls in the four lanes of one AVX register) against intersect() and occludes() ray by ray,
// bit for bit: packets of 1 to 16 rays with lanes masked off, mixing rays parallel to a
// generator (a = 0, solved apart, which breaks the pairs) with rays from afar, from inside the
// wall, with short directions, tangent to a wall and nearly along the axis, each lane's tMax
// infinite, random, at its hit, and an ulp either side of it.
TEST(TaperedTubeTest, PacketsTwoRaysAtATimeAreEachRaysOwnAnswersBitForBit) {
  using testing_support::sameBits;
  std::mt19937_64 random(29);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 7), size(1, 16);
  std::uniform_int_distribution<std::uint32_t> mask(0, 0xffffu);
  int lanesCompared = 0, hits = 0, paired = 0;
  for (const auto& [s, w] : {std::pair{0.6, 0.15}, std::pair{1.0, 0.05}, std::pair{1.5, 0.3},
                             std::pair{1.3, 0.12}, std::pair{2.0, 0.9}}) {
    const TaperedTube tube(s, w);
    const double k = s - 1.0;
    const double width = w;  // (clang 14 captures no structured binding in a lambda)
    const auto makeRay = [&](int i) {
      const Vec3 towards(unit(random) * 1.2, unit(random) * 1.2, 0.5 + unit(random) * 0.7);
      const Vec3 from = glm::normalize(Vec3(unit(random), unit(random), unit(random)));
      switch (pick(random)) {
        case 0: return Ray{towards + 1e3 * from, -from};
        case 1: return Ray{towards, from};
        case 2: {
          const double angle = unit(random) * 3.2;  // along a generator: a = 0
          return Ray{towards + 4.0 * from, Vec3(k * std::cos(angle), k * std::sin(angle), 1.0) * ((i % 2) ? 1.0 : -1.0)};
        }
        case 3: return Ray{towards + 3.0 * from, -from * 1e-3};
        case 4: return Ray{Point3((i % 2) ? 1.0 : 1.0 - width, 0.0, 0.0), Vec3(0.0, 1.0, 0.0)};  // tangent
        case 5: return Ray{towards + 2.0 * from, Vec3(unit(random) * 1e-7, unit(random) * 1e-7, 1.0)};
        case 6: return Ray{Point3(unit(random), unit(random), 3.0), Vec3(0, 0, -1)};
        default: return Ray{towards + 2.0 * from, -from + Vec3(0, 0, unit(random) * 1e-9)};
      }
    };
    for (int p = 0; p < 4000; ++p) {
      const int count = size(random);
      std::vector<Ray> rays;
      std::vector<double> tMax;
      for (int i = 0; i < count; ++i) {
        rays.push_back(makeRay(i));
        // tMax infinite, random, or at the lane's own nearest hit and an ulp either side.
        ShapeHit first;
        const bool meets = tube.intersect(rays.back(), 0.0, infinity, first);
        switch (i % 5) {
          case 0: tMax.push_back(infinity); break;
          case 1: tMax.push_back(std::abs(unit(random)) * 8.0); break;
          case 2: tMax.push_back(meets ? first.t : infinity); break;
          case 3: tMax.push_back(meets ? std::nextafter(first.t, 0.0) : 1.0); break;
          default: tMax.push_back(meets ? std::nextafter(first.t, infinity) : 2.0); break;
        }
      }
      const std::uint32_t all = (count == 32) ? ~0u : (1u << count) - 1u;
      const std::uint32_t lanes = (p % 3 == 0) ? all : (mask(random) & all);
      if (lanes == 0) continue;
      const double tMin = (p % 4 == 0) ? unit(random) : 0.0;
      ShapeHit unset;
      unset.t = -7.0;
      std::vector<ShapeHit> packetHits(std::size_t(count), unset);
      const std::uint32_t found = tube.intersectPacket(rays, tMin, tMax, lanes, packetHits);
      const std::uint32_t blocked = tube.occludesPacket(rays, tMin, tMax, lanes);
      ASSERT_EQ(found & ~lanes, 0u);
      ASSERT_EQ(blocked & ~lanes, 0u);
      int generator = 0;
      for (int i = 0; i < count; ++i) {
        if (!((lanes >> i) & 1u)) continue;
        const Ray& ray = rays[std::size_t(i)];
        const Vec3& d = ray.direction;
        if (d.x * d.x + d.y * d.y - k * k * d.z * d.z == 0.0) ++generator;
        ShapeHit alone;
        const bool hit = tube.intersect(ray, tMin, tMax[std::size_t(i)], alone);
        ASSERT_EQ(((found >> i) & 1u) != 0, hit) << "s " << s << " packet " << p << " lane " << i;
        if (hit) {
          ASSERT_TRUE(sameBits(packetHits[std::size_t(i)], alone)) << "s " << s << " packet " << p << " lane " << i;
          ++hits;
        }
        ASSERT_EQ(((blocked >> i) & 1u) != 0, tube.occludes(ray, tMin, tMax[std::size_t(i)]))
            << "s " << s << " packet " << p << " lane " << i;
        ++lanesCompared;
      }
      if (std::popcount(lanes) - generator >= 2) ++paired;
    }
  }
  EXPECT_GT(lanesCompared, 50000);
  EXPECT_GT(hits, lanesCompared / 5);
  EXPECT_GT(paired, 10000);
}

// Two rays' walls at once are each ray's taperedWallRootsTogether, bit for bit.
TEST(TaperedTubeTest, TwoRaysWallsInLanesAreEachRaysAloneBitForBit) {
  if (!processorHasAvx()) GTEST_SKIP() << "the two-ray form needs AVX";
  using testing_support::sameBits;
  std::mt19937_64 random(31);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int compared = 0, mixed = 0;
  for (const auto& [s, w] : {std::pair{0.6, 0.15}, std::pair{1.0, 0.05}, std::pair{2.0, 0.9}}) {
    const double k = s - 1.0, innerBase = 1.0 - w;
    for (int i = 0; i < 30000; ++i) {
      Point3 o[2];
      Vec3 d[2];
      double a[2];
      for (int r = 0; r < 2; ++r) {
        const Vec3 towards(unit(random) * 1.2, unit(random) * 1.2, 0.5 + unit(random) * 0.7);
        const Vec3 from = glm::normalize(Vec3(unit(random), unit(random), unit(random)));
        switch ((i + 3 * r) % 4) {
          case 0: o[r] = towards + 30.0 * from; d[r] = -from; break;
          case 1: o[r] = towards; d[r] = from; break;
          case 2: o[r] = Point3((i % 2) ? 1.0 : innerBase, 0.0, 0.0); d[r] = Vec3(0.0, 1.0, 0.0); break;
          default: o[r] = towards + 2.0 * from; d[r] = Vec3(unit(random) * 1e-7, unit(random) * 1e-7, 1); break;
        }
        a[r] = d[r].x * d[r].x + d[r].y * d[r].y - k * k * d[r].z * d[r].z;
      }
      if (a[0] == 0.0 || a[1] == 0.0) continue;
      double both[8], alone[2][4];
      const unsigned real = taperedWallRootsOfTwoRays(o[0], d[0], a[0], o[1], d[1], a[1], k, innerBase, both, both + 4);
      const unsigned real0 = taperedWallRootsTogether(o[0], d[0], k, a[0], innerBase, alone[0]);
      const unsigned real1 = taperedWallRootsTogether(o[1], d[1], k, a[1], innerBase, alone[1]);
      ASSERT_EQ(real, real0 | (real1 << 2)) << i;
      for (int r = 0; r < 2; ++r) {
        const unsigned mine = r == 0 ? real0 : real1;
        for (int wall = 0; wall < 2; ++wall) {
          if (!((mine >> wall) & 1u)) continue;
          for (int root = 0; root < 2; ++root) {
            ASSERT_TRUE(sameBits(both[4 * r + 2 * wall + root], alone[r][2 * wall + root]))
                << "ray " << r << " wall " << wall << " root " << root << " at " << i;
          }
        }
      }
      if (real0 != real1) ++mixed;
      ++compared;
    }
  }
  EXPECT_GT(compared, 80000);
  EXPECT_GT(mixed, 1000);
}

}  // namespace hillray
