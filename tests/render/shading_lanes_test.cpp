// A packet's shading vectors across its lanes (render/shading_lanes.hpp): each lane, two to a
// register and (where the processor has AVX) four, is glm's scalar arithmetic bit for bit,
// on random vectors and on special ones (zeros of either sign, subnormals, huge and tiny
// lengths, infinities, NaN, a normal at right angles to the ray, a light at the hit).
#include "render/shading_lanes.hpp"

#include "render/intersection.hpp"

#include "tests/support/same_bits.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace hillray {
namespace {

// Bit for bit, but for a NaN's sign and payload, which depend on the order in which a
// compiler puts an operation's operands (x86 returns the first operand's NaN), not on the
// arithmetic.
bool same(double a, double b) { return testing_support::sameBits(a, b) || (std::isnan(a) && std::isnan(b)); }
bool same(const Vec3& a, const Vec3& b) { return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z); }

std::vector<LaneWidth> widths() {
  std::vector<LaneWidth> result{LaneWidth::two};
  if (widestLanes() == LaneWidth::four) result.push_back(LaneWidth::four);
  return result;
}

const char* nameOf(LaneWidth width) { return width == LaneWidth::four ? "AVX" : "SSE2"; }

// Random vectors, and now and then a special one.
Vec3 anyVector(std::mt19937_64& random) {
  static const double specials[] = {0.0,
                                    -0.0,
                                    1.0,
                                    -1.0,
                                    std::numeric_limits<double>::denorm_min(),
                                    -std::numeric_limits<double>::min(),
                                    1e-160,
                                    1e160,
                                    1e300,
                                    std::numeric_limits<double>::infinity(),
                                    -std::numeric_limits<double>::infinity(),
                                    std::numeric_limits<double>::quiet_NaN()};
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 40);
  Vec3 v(unit(random), unit(random), unit(random));
  for (int axis = 0; axis < 3; ++axis) {
    const int p = pick(random);
    if (p < int(std::size(specials))) v[axis] = specials[p];
  }
  return v;
}

TEST(ShadingLanesTest, UnitDirectionsAndFacingNormalsAreGlmsBitForBit) {
  std::mt19937_64 random(5);
  std::uniform_int_distribution<int> size(1, LaneVectors::capacity);
  int flipped = 0;
  for (const LaneWidth width : widths()) {
    for (int trial = 0; trial < 20000; ++trial) {
      const int count = size(random);
      LaneVectors directions, normals, unit, facing;
      for (int k = 0; k < filledLanes(count); ++k) {
        directions.set(k, anyVector(random));
        Vec3 n = anyVector(random);
        if (trial % 7 == 0) n = glm::cross(directions[k], Vec3(0, 0, 1));  // at right angles
        normals.set(k, n);
      }
      unitDirectionsAndFacingNormals(directions, normals, count, unit, facing, width);
      for (int k = 0; k < count; ++k) {
        const Vec3 u = glm::normalize(directions[k]);
        const Vec3 f = glm::dot(normals[k], u) > 0.0 ? -normals[k] : normals[k];
        ASSERT_TRUE(same(unit[k], u)) << nameOf(width) << " trial " << trial << " lane " << k;
        ASSERT_TRUE(same(facing[k], f)) << nameOf(width) << " trial " << trial << " lane " << k;
        flipped += glm::dot(normals[k], u) > 0.0;
      }
    }
  }
  EXPECT_GT(flipped, 10000);  // both sides are tested
}

TEST(ShadingLanesTest, LightCosinesAreGlmsBitForBit) {
  std::mt19937_64 random(6);
  std::uniform_int_distribution<int> size(1, LaneVectors::capacity);
  std::uniform_int_distribution<std::uint32_t> lanes(0, 0xffffu);
  int behind = 0, highlights = 0;
  for (const LaneWidth width : widths()) {
    for (int trial = 0; trial < 20000; ++trial) {
      const int count = size(random);
      const Point3 light = trial % 11 == 0 ? Point3(0.0) : 5.0 * anyVector(random);
      LaneVectors points, unit, facing;
      for (int k = 0; k < filledLanes(count); ++k) {
        // A light at the hit now and then: a zero vector to normalise.
        points.set(k, trial % 13 == 0 && k == 0 ? light : 3.0 * anyVector(random));
        unit.set(k, glm::normalize(anyVector(random)));
        facing.set(k, glm::normalize(anyVector(random)));
      }
      const std::uint32_t wanted = trial % 5 == 0 ? 0xffffu : lanes(random);
      alignas(32) double lambert[LaneVectors::capacity];
      alignas(32) double highlight[LaneVectors::capacity];
      lightCosines(light, points, unit, facing, count, wanted, lambert, highlight, width);
      for (int k = 0; k < count; ++k) {
        const Vec3 toLight = glm::normalize(light - points[k]);
        const Vec3 toViewer = -unit[k];
        ASSERT_TRUE(same(lambert[k], glm::dot(facing[k], toLight)))
            << nameOf(width) << " trial " << trial << " lane " << k;
        behind += !(lambert[k] >= 0.0);
        if (((wanted >> k) & 1u) == 0) continue;
        ASSERT_TRUE(same(highlight[k], glm::dot(facing[k], glm::normalize(toLight + toViewer))))
            << nameOf(width) << " trial " << trial << " lane " << k;
        ++highlights;
      }
    }
  }
  EXPECT_GT(behind, 10000);
  EXPECT_GT(highlights, 50000);
}

TEST(ShadingLanesTest, FeelersAreSpawnRaysBitForBit) {
  // Made for one light (feelersTowards), and from the origins the lights share
  // (feelerOriginsFacing, then feelersTowards for the lanes wanted), both widths.
  // Every branch of offsetRayOrigin's ulp steps: offsets of either sign and zero (a normal
  // along an axis, -0 components, a light in the tangent plane), points at zero, at the
  // smallest subnormal, huge, infinite and NaN; errors of zero and subnormal size.
  std::mt19937_64 random(7);
  std::uniform_int_distribution<int> size(1, LaneVectors::capacity);
  std::uniform_int_distribution<int> pick(0, 9);
  int stepped = 0, zeroOffsets = 0, onFacingSide = 0, onOtherSide = 0;
  for (int trial = 0; trial < 40000; ++trial) {
    const int count = size(random);
    const Point3 light = 4.0 * anyVector(random);
    LaneVectors points, errors, normals, origins, directions, facing;
    std::vector<SurfaceInteraction> hits(std::size_t(filledLanes(count)));
    for (int k = 0; k < filledLanes(count); ++k) {
      SurfaceInteraction& hit = hits[std::size_t(k)];
      hit.point = anyVector(random);
      if (pick(random) == 0) hit.point = Vec3(0.0, -0.0, std::numeric_limits<double>::denorm_min());
      hit.pointError = glm::abs(anyVector(random)) * 1e-12;
      if (pick(random) == 0) hit.pointError = Vec3(0.0, std::numeric_limits<double>::denorm_min(), 1e-300);
      switch (pick(random)) {
        case 0: hit.geometricNormal = Vec3(0.0, 1.0, 0.0); break;
        case 1: hit.geometricNormal = Vec3(-0.0, -1.0, 0.0); break;
        case 2: hit.geometricNormal = glm::normalize(glm::cross(light - hit.point, Vec3(1, 2, 3))); break;
        default: hit.geometricNormal = glm::normalize(anyVector(random));
      }
      points.set(k, hit.point);
      errors.set(k, hit.pointError);
      normals.set(k, hit.geometricNormal);
      // The normal facing the ray: the geometric one either way round (a flat shape), or
      // another (a smooth mesh's), so the light is now on its side, now not.
      const int facingKind = pick(random);
      facing.set(k, facingKind < 4 ? hit.geometricNormal : facingKind < 8 ? -hit.geometricNormal
                                                                           : anyVector(random));
    }
    feelersTowards(light, points, errors, normals, count, origins, directions);
    // The same feelers from the origins the lights share, for some of the lanes.
    std::uint32_t wanted = 0;
    for (int k = 0; k < count; ++k)
      if (pick(random) < 8) wanted |= 1u << k;
    std::vector<LaneVectors> sharedOrigins, sharedDirections;
    for (const LaneWidth width : widths()) {
      FeelerOrigins shared;
      feelerOriginsFacing(points, errors, normals, facing, count, shared, width);
      sharedOrigins.emplace_back();
      sharedDirections.emplace_back();
      feelersTowards(light, points, errors, normals, shared, wanted, count, sharedOrigins.back(),
                     sharedDirections.back(), width);
    }
    for (int k = 0; k < count; ++k) {
      const SurfaceInteraction& hit = hits[std::size_t(k)];
      const Ray feeler = spawnRay(hit, light - hit.point);
      ASSERT_TRUE(same(origins[k], feeler.origin)) << "trial " << trial << " lane " << k;
      ASSERT_TRUE(same(directions[k], feeler.direction)) << "trial " << trial << " lane " << k;
      for (std::size_t w = 0; w < widths().size(); ++w) {
        const char* name = nameOf(widths()[w]);
        ASSERT_TRUE(same(sharedDirections[w][k], feeler.direction)) << name << " trial " << trial << " lane " << k;
        if (((wanted >> k) & 1u) == 0) continue;
        ASSERT_TRUE(same(sharedOrigins[w][k], feeler.origin)) << name << " trial " << trial << " lane " << k;
        const bool facingSide = (glm::dot(facing[k], hit.geometricNormal) < 0.0) ==
                                (glm::dot(feeler.direction, hit.geometricNormal) < 0.0);
        (facingSide ? onFacingSide : onOtherSide) += 1;
      }
      const Vec3 moved = feeler.origin - hit.point;
      for (int axis = 0; axis < 3; ++axis) {
        stepped += moved[axis] != 0.0;
        zeroOffsets += moved[axis] == 0.0 && !std::isnan(moved[axis]);
      }
    }
  }
  EXPECT_GT(stepped, 100000);
  EXPECT_GT(zeroOffsets, 10000);
  // Both ways of the shared origins: taken, and made again for a light on the other side.
  EXPECT_GT(onFacingSide, 50000);
  EXPECT_GT(onOtherSide, 50000);
}

}  // namespace
}  // namespace hillray
