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
      const std::uint32_t inFront = lightCosines(light, points, unit, facing, count, wanted, lambert, highlight, width);
      for (int k = 0; k < count; ++k) {
        const Vec3 toLight = glm::normalize(light - points[k]);
        const Vec3 toViewer = -unit[k];
        ASSERT_TRUE(same(lambert[k], glm::dot(facing[k], toLight)))
            << nameOf(width) << " trial " << trial << " lane " << k;
        ASSERT_EQ(((inFront >> k) & 1u) != 0, lambert[k] >= minLightCosine)
            << nameOf(width) << " trial " << trial << " lane " << k;
        behind += !(lambert[k] >= 0.0);
        if (((wanted >> k) & 1u) == 0) continue;
        ASSERT_TRUE(same(highlight[k], glm::dot(facing[k], glm::normalize(toLight + toViewer))))
            << nameOf(width) << " trial " << trial << " lane " << k;
        ++highlights;
      }
      ASSERT_EQ(inFront >> count, 0u) << nameOf(width) << " trial " << trial;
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


// localColours' contract (render/shading_lanes.hpp), written out hit by hit: the light loop of
// WhittedTracer's localColour for an untextured material whose lights' cosines and feelers'
// answers are known.
Color localColourOf(const Material& m, int k, const Color& globalAmbient, const std::vector<PointLight>& lights,
                    const double* lamberts, const double* highlights, std::size_t stride, const std::uint32_t* lit,
                    std::uint32_t highlightsWanted) {
  Color colour = m.emissive + m.ambient * globalAmbient;
  for (std::size_t j = 0; j < lights.size(); ++j) {
    const double lambert = lamberts[j * stride + std::size_t(k)];
    if (!(lambert >= 1e-10)) continue;
    const double shadow = lit == nullptr || ((lit[j] >> k) & 1u) != 0 ? 1.0 : 0.0;
    if (shadow == 0.0) continue;
    Color reflected = m.diffuse * lambert;
    const double highlight = highlights[j * stride + std::size_t(k)];
    if (((highlightsWanted >> k) & 1u) != 0 && highlight > 0.0)
      reflected += m.specular * std::pow(highlight, m.specularExponent);
    colour += shadow * lights[j].color * reflected;
  }
  return colour;
}

// A colour component: random, or now and then a zero of either sign, a negative, a tiny, huge
// or infinite one.
double anyComponent(std::mt19937_64& random) {
  static const double specials[] = {0.0, -0.0, -0.25, std::numeric_limits<double>::denorm_min(),
                                    -std::numeric_limits<double>::denorm_min(), 1e300,
                                    std::numeric_limits<double>::infinity()};
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 30);
  const int p = pick(random);
  return p < int(std::size(specials)) ? specials[p] : unit(random);
}

// A cosine: random in [-1, 1], or one at an edge of the light loop's tests (minLightCosine and
// its neighbours, zeros of either sign, a hair above 1, NaN).
double anyCosine(std::mt19937_64& random) {
  static const double specials[] = {1e-10,
                                    std::nextafter(1e-10, 0.0),
                                    std::nextafter(1e-10, 1.0),
                                    0.0,
                                    -0.0,
                                    std::numeric_limits<double>::denorm_min(),
                                    1.0,
                                    1.0 + 0x1p-52,
                                    std::numeric_limits<double>::quiet_NaN()};
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 24);
  const int p = pick(random);
  return p < int(std::size(specials)) ? specials[p] : unit(random);
}

TEST(ShadingLanesTest, LocalColoursAreTheLightLoopsBitForBit) {
  // Packets of 1-16 hits over 1-16 materials (in runs, scattered, or one for all), 0-8 lights,
  // the feelers' answers known or not asked (lit null), random highlights wanted; colours,
  // exponents and cosines at the edges of the loop's tests (a light at minLightCosine exactly,
  // a highlight of +-0, whose pow is 0 or infinity and whose zero product turns a -0 sum into
  // +0). The lanes past the packet hold NaN, which must not reach its hits.
  std::mt19937_64 random(78);
  std::uniform_int_distribution<int> size(1, LaneVectors::capacity);
  std::uniform_int_distribution<int> lightsOf(0, 8);
  std::uniform_int_distribution<std::uint32_t> bits(0, 0xffffu);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double exponents[] = {0.0, 0.5, 1.0, 8.0, 40.0, 100.0, -2.0, 1e13, std::numeric_limits<double>::quiet_NaN()};
  constexpr std::size_t stride = LaneVectors::capacity;
  int lit = 0, highlighted = 0;
  for (int packet = 0; packet < 20000; ++packet) {
    const int count = size(random);
    std::vector<Material> materials(std::size_t(1 + bits(random) % 16));
    for (Material& m : materials) {
      m.ambient = Color(anyComponent(random), anyComponent(random), anyComponent(random));
      m.diffuse = Color(anyComponent(random), anyComponent(random), anyComponent(random));
      m.specular = Color(anyComponent(random), anyComponent(random), anyComponent(random));
      m.emissive = packet % 3 == 0 ? Color(anyComponent(random), anyComponent(random), anyComponent(random)) : Color(0.0);
      m.specularExponent = exponents[bits(random) % std::size(exponents)];
    }
    const Material* of[LaneVectors::capacity];
    const int layout = packet % 3;  // runs, scattered, one material
    for (int k = 0; k < count; ++k) {
      const std::size_t which = layout == 0 ? std::size_t(k * int(materials.size()) / count)
                                : layout == 1 ? std::size_t(bits(random)) % materials.size()
                                              : 0;
      of[k] = &materials[which];
    }
    std::vector<PointLight> lights(std::size_t(lightsOf(random)));
    for (PointLight& light : lights) light.color = Color(anyComponent(random), anyComponent(random), anyComponent(random));
    const Color globalAmbient(unit(random), packet % 7 == 0 ? -0.0 : unit(random), unit(random));
    alignas(64) double lamberts[8][stride];
    alignas(64) double highlights[8][stride];
    std::uint32_t litBits[8];
    for (std::size_t j = 0; j < 8; ++j) {
      for (int k = 0; k < int(stride); ++k) {
        lamberts[j][k] = k < count ? anyCosine(random) : std::numeric_limits<double>::quiet_NaN();
        highlights[j][k] = k < count ? anyCosine(random) : std::numeric_limits<double>::quiet_NaN();
      }
      litBits[j] = bits(random);
    }
    const std::uint32_t* litOrNull = packet % 4 == 0 ? nullptr : litBits;
    const std::uint32_t wanted = bits(random);
    LaneVectors colours;
    localColours(of, count, globalAmbient, lights, &lamberts[0][0], &highlights[0][0], stride, litOrNull, wanted,
                 colours);
    for (int k = 0; k < count; ++k) {
      const Color expected = localColourOf(*of[k], k, globalAmbient, lights, &lamberts[0][0], &highlights[0][0],
                                           stride, litOrNull, wanted);
      ASSERT_TRUE(same(colours[k], expected))
          << "packet " << packet << " hit " << k << ": " << colours[k].x << " " << colours[k].y << " "
          << colours[k].z << " against " << expected.x << " " << expected.y << " " << expected.z;
      for (std::size_t j = 0; j < lights.size(); ++j) {
        const bool on = lamberts[j][k] >= 1e-10 && (litOrNull == nullptr || ((litBits[j] >> k) & 1u) != 0);
        lit += on;
        highlighted += on && ((wanted >> k) & 1u) != 0 && highlights[j][k] > 0.0;
      }
    }
  }
  EXPECT_GT(lit, 100000);  // the test tests something: lights added, highlights among them
  EXPECT_GT(highlighted, 30000);
}

}  // namespace
}  // namespace hillray
