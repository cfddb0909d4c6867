// A scene scaled by 1e-20 to 1e20, camera and lights too, renders the same image: no
// tolerance in the tracer is an absolute distance (hit points carry their own error bounds),
// and no bound takes a direction to be about unit length (a mesh scaled by 1e20, whose
// object-space directions are some 1e-20 long, once vanished).
#include "image/image.hpp"
#include "render/renderer.hpp"
#include "render/shapes/cube.hpp"
#include "render/shapes/sphere.hpp"
#include "render/shapes/teapot.hpp"
#include "render/shapes/torus.hpp"
#include "tests/render/render_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

namespace hillray {
namespace {

Scene sceneAtScale(double s) {
  Scene scene;
  scene.settings.globalAmbient = Color(0.2);
  const Transform world = Transform::scale(Vec3(s));
  Material floor;
  floor.diffuse = Color(0.6, 0.6, 0.5);
  floor.reflectivity = 0.7;  // above minReflectivity: mirror rays are traced
  Material red;
  red.diffuse = Color(0.8, 0.1, 0.1);
  red.specular = Color(0.5);
  red.specularExponent = 30;
  Material glass;
  glass.diffuse = Color(0.1);
  glass.transparency = 0.8;
  glass.speedOfLight = 1 / 1.5;
  scene.objects.push_back(testing_support::object(
      std::make_shared<Cube>(), world * Transform::translate({0, -0.5, 0}) * Transform::scale({4, 0.5, 4}), floor));
  // Resting exactly on the floor: the contact is the hardest place for shadow rays.
  scene.objects.push_back(
      testing_support::object(std::make_shared<Sphere>(), world * Transform::translate({0, 1, 0}), red));
  scene.objects.push_back(testing_support::object(
      std::make_shared<Sphere>(), world * Transform::translate({1.6, 0.6, 1}) * Transform::scale(Vec3(0.6)), glass));
  scene.objects.push_back(testing_support::object(
      std::make_shared<Torus>(), world * Transform::translate({-1.6, 0.2, 1}) * Transform::rotate(90, {1, 0, 0}), red));
  // A triangle mesh, in front of the glass sphere and seen through it.
  scene.objects.push_back(testing_support::object(
      makeTeapot(), world * Transform::translate({0.4, 0.45, 2.0}) * Transform::scale(Vec3(0.6)), red));
  scene.lights.push_back({s * Point3(5, 8, 4), Color(0.8)});
  scene.lights.push_back({s * Point3(-6, 4, 2), Color(0.3)});
  scene.camera = CameraSpec{s * Point3(4, 3, 6), s * Point3(0, 0.5, 0), Vec3(0, 1, 0), 45};
  return scene;
}

double equalPercent(const Image8& a, const Image8& b) {
  size_t equal = 0;
  for (size_t i = 0; i < a.values.size(); ++i) equal += a.values[i] == b.values[i];
  return 100.0 * static_cast<double>(equal) / static_cast<double>(a.values.size());
}

class ScaleInvarianceTest : public ::testing::TestWithParam<double> {};

TEST_P(ScaleInvarianceTest, RendersTheSameImageAsAtUnitScale) {
  RenderSettings settings;
  settings.width = 96;
  settings.height = 72;
  const Image8 unit = quantise(renderScene(sceneAtScale(1.0), settings));
  const Image8 scaled = quantise(renderScene(sceneAtScale(GetParam()), settings));
  // Rounding differs at other scales, so a value may move by one step at an edge pixel;
  // anything like a shadow-acne speckle or a lost contact shadow would cost far more.
  EXPECT_GE(equalPercent(unit, scaled), 99.9);
}

INSTANTIATE_TEST_SUITE_P(Scales, ScaleInvarianceTest,
                         ::testing::Values(1e-20, 1e-10, 1e-4, 1e4, 1e6, 1e10, 1e20),
                         [](const auto& info) {
                           const int exponent = int(std::lround(std::log10(info.param)));
                           return (exponent < 0 ? "tenToMinus" : "tenTo") + std::to_string(std::abs(exponent));
                         });

}  // namespace
}  // namespace hillray
