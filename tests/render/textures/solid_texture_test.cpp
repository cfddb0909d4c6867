// The closed list of Hill's solid textures and the dispatch from a material to its value
// (render/textures/solid_texture.hpp).
#include "render/textures/solid_texture.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "render/textures/checkerboard.hpp"
#include "render/textures/marble.hpp"
#include "render/textures/wood.hpp"

namespace hillray {
namespace {

Material withTexture(int texture, std::vector<double> parameters = {}) {
  Material m;
  m.texture = texture;
  m.textureParameters = std::move(parameters);
  return m;
}

// Wood's and marble's parameters are read once for a run of hits on a thread
// (solid_texture.cpp): the value is still Wood::value's or Marble::value's with the material's
// own parameters read afresh, bit for bit, when hits alternate between materials (wood and
// marble with the same numbers, lists that differ in one number's last bit or in their length,
// lists of another form that give the defaults) or keep to one.
TEST(SolidTextureTest, ParametersReadOnceGiveTheValueOfParametersReadAfresh) {
  const std::vector<std::vector<double>> lists = {
      {}, {0.3}, {0.3, 0.2}, {std::nextafter(0.3, 1.0), 0.2}, {0.3, 0.2, 0.5},
      {0.3, 0.2, 0.5, 0.9}, {0.3, 0.2, 0.5, 0.9, 1.0}, {-1.0, 0.5}, {0.45, 0.0}};
  std::vector<Material> materials;
  for (int texture : {-2, -3}) {
    for (const std::vector<double>& list : lists) materials.push_back(withTexture(texture, list));
  }
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> unit(-2.0, 2.0);
  std::uniform_int_distribution<std::size_t> pick(0, materials.size() - 1);
  int differ = 0;
  std::size_t m = 0;
  for (int i = 0; i < 200000; ++i) {
    if (i % 7 == 0) m = pick(random);  // runs of hits on one material, then another
    const Material& material = materials[m];
    const Point3 p(unit(random), unit(random), unit(random));
    const double expected = material.texture == -2
                                ? Wood::fromParameters(material.textureParameters).value(p)
                                : Marble::fromParameters(material.textureParameters).value(p);
    if (std::bit_cast<std::uint64_t>(solidTextureValue(material, p)) !=
        std::bit_cast<std::uint64_t>(expected)) {
      ++differ;
    }
  }
  EXPECT_EQ(differ, 0);
}

// solidTextureValues (a packet's hits together) against solidTextureValue hit by hit: runs of
// 1 to 20 points close together or scattered, on materials of every solid texture and none,
// wood's and marble's parameters of every form (turbulence 0, more than four numbers), mixed
// within a run. Bit for bit.
TEST(SolidTextureTest, ValuesTogetherAreEachPointsValueBitForBit) {
  const std::vector<std::vector<double>> lists = {
      {}, {0.3}, {0.3, 0.2}, {0.4, 0.0}, {0.3, 0.2, 0.5}, {0.3, 0.2, 0.5, 0.9}, {0.3, 0.2, 0.5, 0.9, 1.0}};
  std::vector<Material> materials;
  for (int texture : {-3, -2, -1, 0, 2, -7}) {
    for (const std::vector<double>& list : lists) materials.push_back(withTexture(texture, list));
  }
  std::mt19937_64 random(6);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, materials.size() - 1);
  int differ = 0, points = 0;
  for (int run = 0; points < 200000; ++run) {
    const std::size_t n = 1 + std::size_t(run) % 20;
    const Point3 centre(2.0 * unit(random), 2.0 * unit(random), 2.0 * unit(random));
    const double spread = run % 3 == 0 ? 1.0 : 0.01;
    const std::size_t first = pick(random);
    std::vector<const Material*> on(n);
    std::vector<Point3> p(n);
    for (std::size_t i = 0; i < n; ++i) {
      on[i] = &materials[run % 2 == 0 ? first : pick(random)];
      p[i] = centre + spread * Vec3(unit(random), unit(random), unit(random));
    }
    points += int(n);
    std::vector<double> values(n);
    solidTextureValues(on, p, values);
    for (std::size_t i = 0; i < n; ++i) {
      if (std::bit_cast<std::uint64_t>(values[i]) != std::bit_cast<std::uint64_t>(solidTextureValue(*on[i], p[i]))) {
        ++differ;
      }
    }
  }
  EXPECT_EQ(differ, 0);
}

TEST(SolidTextureTest, TheNumbersHillrayKnows) {
  EXPECT_EQ(solidTextureOf(-1), SolidTexture::checkerboard);
  EXPECT_EQ(solidTextureOf(-2), SolidTexture::wood);
  EXPECT_EQ(solidTextureOf(-3), SolidTexture::marble);
  for (int other : {0, 1, 2, 15, -4, -100}) EXPECT_FALSE(solidTextureOf(other)) << other;
  EXPECT_STREQ(solidTextureName(SolidTexture::wood), "wood");
}

TEST(SolidTextureTest, EachTextureNumberGivesItsPatternsValue) {
  const Point3 p(0.31, -0.47, 0.83);
  EXPECT_EQ(solidTextureValue(withTexture(-1, {0.3, 0.2}), p),
            Checkerboard::fromParameters({0.3, 0.2}).value(p));
  EXPECT_EQ(solidTextureValue(withTexture(-2, {0.2, 0.1}), p),
            Wood::fromParameters({0.2, 0.1}).value(p));
  EXPECT_EQ(solidTextureValue(withTexture(-3), p), Marble::fromParameters({}).value(p));
  // Wood and marble differ, and both vary over the object.
  EXPECT_NE(solidTextureValue(withTexture(-2), p), solidTextureValue(withTexture(-3), p));
  EXPECT_NE(solidTextureValue(withTexture(-3), p), solidTextureValue(withTexture(-3), -p));
  // No texture, an unknown one and a pixmap number leave the material as it is.
  for (int other : {0, -4, 3}) EXPECT_EQ(solidTextureValue(withTexture(other), p), 1.0);
}

TEST(SolidTextureTest, ParameterProblemsPerTexture) {
  EXPECT_FALSE(solidTextureParametersProblem(SolidTexture::checkerboard, {0.5, -2}));
  EXPECT_TRUE(solidTextureParametersProblem(SolidTexture::wood, {0.5, -2}));
  EXPECT_FALSE(solidTextureParametersProblem(SolidTexture::marble, {1, 2}));
  EXPECT_EQ(solidTextureParametersProblem(SolidTexture::checkerboard, {1, 0, 1}).value_or(""),
            "cell edge 0 is not a positive number");
}

}  // namespace
}  // namespace hillray
