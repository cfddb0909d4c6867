// What POV-Ray can show of a Hill material, and what it cannot (issue 15 defect 6): a
// specularExponent beyond POV-Ray's float roughness is written as the nearest it holds, the
// same highlight to double precision, without a warning; a negative specular, which POV-Ray
// cannot subtract, is written as 0 and reported as inexact (export-pov and compare warn).
#include "povray/pov_export.hpp"
#include "render/shapes/sphere.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace hillray {
namespace {

std::string exported(const Material& material, std::vector<std::string>& inexact) {
  Scene scene;
  SceneObject object;
  object.shape = std::make_shared<Sphere>();
  object.material = material;
  object.provenance = Provenance{"scene.sdl", 3, 7};
  scene.objects.push_back(object);
  return exportPov(scene, CameraSpec{}, 64, 48, inexact);
}

TEST(PovMaterialRanges, AHugeExponentIsTheSmallestFloatRoughness) {
  Material m;
  m.specular = Color(1.0);
  m.specularExponent = 1e46;  // 1/1e46 is below FLT_MIN: POV-Ray would read roughness 0
  std::vector<std::string> inexact;
  const std::string pov = exported(m, inexact);
  EXPECT_NE(pov.find("roughness 1.1754943508222875e-38"), std::string::npos) << pov;
  EXPECT_EQ(pov.find("roughness 1e-46"), std::string::npos);
  EXPECT_TRUE(inexact.empty());
  m.specularExponent = 1e-40;  // like 0: every highlight 1
  EXPECT_NE(exported(m, inexact).find("roughness 1e+30"), std::string::npos);
}

TEST(PovMaterialRanges, ANegativeSpecularIsWrittenAsZeroAndReported) {
  Material m;
  m.specular = Color(-1.0);
  m.specularExponent = 10;
  std::vector<std::string> inexact;
  const std::string pov = exported(m, inexact);
  EXPECT_NE(pov.find("specular 0 roughness 0.1"), std::string::npos) << pov;
  ASSERT_EQ(inexact.size(), 1u);
  EXPECT_NE(inexact[0].find("sphere from scene.sdl:3:7"), std::string::npos) << inexact[0];
  EXPECT_NE(inexact[0].find("cannot subtract"), std::string::npos) << inexact[0];
  // Coloured, with one negative channel: the layered recipe, the channel as 0.
  m.specular = Color(0.5, -0.3, 0.2);
  inexact.clear();
  exported(m, inexact);
  EXPECT_EQ(inexact.size(), 1u);
}

}  // namespace
}  // namespace hillray
