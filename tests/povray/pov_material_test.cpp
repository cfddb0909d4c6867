// Hill materials as POV-Ray textures: the solid textures as POV-Ray patterns.
#include "povray/pov_material.hpp"
#include "render/textures/checkerboard.hpp"
#include "render/textures/marble.hpp"
#include "render/textures/wood.hpp"

#include <gtest/gtest.h>

namespace hillray::pov {
namespace {

Material checkered(std::vector<double> parameters) {
  Material m;
  m.ambient = Color(0.2);
  m.diffuse = Color(0.8, 0.4, 0.2);
  m.texture = checkerboardTexture;
  m.textureParameters = std::move(parameters);
  return m;
}

TEST(PovMaterialTest, CheckerboardIsACheckerPigmentOfItsCellsAndShade) {
  const PovMaterial pov = translateMaterial(checkered({0.5, 0.25}), SceneSettings{}, "");
  ASSERT_FALSE(pov.layered);
  EXPECT_NE(pov.textures.find("pigment { checker rgbt <0.8, 0.4, 0.2, 0>, rgbt <0.2, 0.1, 0.05, 0> "
                              "scale <0.5, 0.5, 0.5> }"),
            std::string::npos)
      << pov.textures;
}

TEST(PovMaterialTest, LayeredCheckerboardIsWrittenUntexturedWithANote) {
  Material m = checkered({});
  m.specular = Color(0.5, 0.2, 0.1);  // coloured: the layered recipe
  const PovMaterial pov = translateMaterial(m, SceneSettings{}, "");
  ASSERT_TRUE(pov.layered);
  EXPECT_EQ(pov.textures.find("checker"), std::string::npos);
  ASSERT_FALSE(pov.notes.empty());
  EXPECT_NE(pov.notes.front().find("checkerboard"), std::string::npos);
}

Material textured(int texture, std::vector<double> parameters) {
  Material m = checkered(std::move(parameters));
  m.texture = texture;
  return m;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(PovMaterialTest, WoodIsAWoodPigmentWithAMapFromBlackToTheColour) {
  const PovMaterial pov = translateMaterial(textured(woodTexture, {0.5, 0.1}), SceneSettings{}, "");
  ASSERT_FALSE(pov.layered);
  EXPECT_TRUE(contains(pov.textures,
                       "pigment { wood noise_generator 2 turbulence 0.1 octaves 6 omega 0.5 "
                       "lambda 2 scale <0.5, 0.5, 0.5> color_map { [0 rgbt <0, 0, 0, 0>] "
                       "[1 rgbt <0.8, 0.4, 0.2, 0>] } }"))
      << pov.textures;
  // The ambient relative to the pigment, as for an untextured material.
  EXPECT_TRUE(contains(pov.textures, "diffuse 1 ")) << pov.textures;
}

TEST(PovMaterialTest, MarbleDefaultsAndNoTurbulenceWhenZero) {
  const PovMaterial defaults = translateMaterial(textured(marbleTexture, {}), SceneSettings{}, "");
  EXPECT_TRUE(contains(defaults.textures,
                       "pigment { marble noise_generator 2 turbulence 0.5 octaves 6 omega 0.5 "
                       "lambda 2 scale <0.5, 0.5, 0.5> color_map"))
      << defaults.textures;
  const PovMaterial calm =
      translateMaterial(textured(marbleTexture, {1, 2, 3, 0}), SceneSettings{}, "");
  EXPECT_TRUE(contains(calm.textures, "pigment { marble noise_generator 2 scale <1, 2, 3> "))
      << calm.textures;
}

TEST(PovMaterialTest, TransparentWoodKeepsItsTransmitAtBothEndsOfTheMap) {
  Material m = textured(woodTexture, {});
  m.transparency = 0.75;  // above minTransparency: transmitted
  const PovMaterial pov = translateMaterial(m, SceneSettings{}, "");
  EXPECT_TRUE(contains(pov.textures, "[0 rgbt <0, 0, 0, 0.75>] [1 rgbt <3.2, 1.6, 0.8, 0.75>]"))
      << pov.textures;
}

TEST(PovMaterialTest, EmissiveTextureIsATextureMapOfTwoFinishes) {
  // The pigment would scale the emission with the pattern: two textures that differ in ambient
  // and diffuse only, blended by the pattern, keep it out.
  Material m = textured(marbleTexture, {});
  m.emissive = Color(0.1, 0.2, 0.3);
  const PovMaterial pov = translateMaterial(m, SceneSettings{}, "");
  ASSERT_FALSE(pov.layered);
  EXPECT_TRUE(contains(pov.textures, "texture_map {")) << pov.textures;
  EXPECT_FALSE(contains(pov.textures, "color_map")) << pov.textures;
  // Index 0: the emission alone (relative to the pigment 0.8 0.4 0.2), no diffuse.
  EXPECT_TRUE(contains(pov.textures, "ambient rgb <0.125, 0.5, 1.49")) << pov.textures;
  EXPECT_TRUE(contains(pov.textures, "diffuse 0 ")) << pov.textures;
  // The checkerboard likewise becomes a checker of two textures.
  m.texture = checkerboardTexture;
  const PovMaterial checker = translateMaterial(m, SceneSettings{}, "");
  EXPECT_TRUE(contains(checker.textures, "  checker\n  texture {")) << checker.textures;
  EXPECT_TRUE(contains(checker.textures, "diffuse 0.5 ")) << checker.textures;
}

TEST(PovMaterialTest, LayeredWoodIsWrittenUntexturedWithANote) {
  Material m = textured(woodTexture, {});
  m.specular = Color(0.5, 0.2, 0.1);
  const PovMaterial pov = translateMaterial(m, SceneSettings{}, "");
  ASSERT_TRUE(pov.layered);
  EXPECT_FALSE(contains(pov.textures, "wood"));
  ASSERT_FALSE(pov.notes.empty());
  EXPECT_TRUE(contains(pov.notes.front(), "wood (texture -2) not written")) << pov.notes.front();
}

}  // namespace
}  // namespace hillray::pov
