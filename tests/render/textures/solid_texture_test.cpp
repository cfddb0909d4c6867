// The closed list of Hill's solid textures and the dispatch from a material to its value
// (render/textures/solid_texture.hpp).
#include "render/textures/solid_texture.hpp"

#include <gtest/gtest.h>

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
