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

TEST(PovMaterialTest, LayeredCheckerboardScalesTheDiffuseAndAmbientLayers) {
  Material m = checkered({});
  m.specular = Color(0.5, 0.2, 0.1);  // coloured: the layered recipe
  const PovMaterial pov = translateMaterial(m, SceneSettings{}, "");
  ASSERT_TRUE(pov.layered);
  // L1: 4 v diffuse at transmit 0.5, v = 1 in the even cells and 0.5 in the odd ones.
  EXPECT_NE(pov.textures.find("pigment { checker rgbt <3.2, 1.6, 0.8, 0.5>, rgbt <1.6, 0.8, 0.4, "
                              "0.5> scale <1, 1, 1> }"),
            std::string::npos)
      << pov.textures;
  // L0: no emission, so the share of its ambient is v itself.
  EXPECT_NE(pov.textures.find("pigment { checker rgbt <1, 1, 1, 0.5>, rgbt <0.5, 0.5, 0.5, 0.5> "
                              "scale <1, 1, 1> }"),
            std::string::npos)
      << pov.textures;
  EXPECT_TRUE(pov.notes.empty()) << pov.notes.front();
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

TEST(PovMaterialTest, LayeredEmissiveWoodKeepsTheEmissionOutOfThePattern) {
  Material m = textured(woodTexture, {0.5, 0.1});
  m.specular = Color(0.5, 0.2, 0.1);
  m.emissive = Color(0.3, 0.0, 0.1);
  SceneSettings settings;
  settings.globalAmbient = Color(0.5);  // ambient light 0.2 * 0.5 = 0.1 a channel
  const PovMaterial pov = translateMaterial(m, settings, "");
  ASSERT_TRUE(pov.layered);
  EXPECT_TRUE(contains(pov.textures,
                       "pigment { wood noise_generator 2 turbulence 0.1 octaves 6 omega 0.5 "
                       "lambda 2 scale <0.5, 0.5, 0.5> color_map { [0 rgbt <0, 0, 0, 0.5>] "
                       "[1 rgbt <3.2, 1.6, 0.8, 0.5>] } }"))
      << pov.textures;
  // L0's ambient 2 (emissive + 0.1) is all emission at v = 0: shares 0.3 / 0.4, 0 / 0.1,
  // 0.1 / 0.2.
  EXPECT_TRUE(contains(pov.textures, "ambient rgb <0.8, 0.2, 0.4")) << pov.textures;
  EXPECT_TRUE(contains(pov.textures, "color_map { [0 rgbt <0.7499999999999999, 0, 0.5, 0.5>] "
                                     "[1 rgbt <1, 1, 1, 0.5>] } }"))
      << pov.textures;
}

}  // namespace
}  // namespace hillray::pov
