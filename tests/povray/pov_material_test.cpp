// Hill materials as POV-Ray textures: the checkerboard as a `checker` pigment.
#include "povray/pov_material.hpp"
#include "render/textures.hpp"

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

}  // namespace
}  // namespace hillray::pov
