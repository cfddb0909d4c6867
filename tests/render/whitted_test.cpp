// Hill's local shading: emissive + ambient + diffuse + Blinn specular, shadows.
#include "render/renderer.hpp"
#include "render/shapes/cube.hpp"
#include "render/shapes/sphere.hpp"
#include "render/whitted.hpp"

#include "tests/render/render_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hillray {
namespace {

using testing_support::expectNear;
using testing_support::object;

Material plainMaterial() {
  Material m;
  m.ambient = Color(0.2, 0.1, 0.0);
  m.diffuse = Color(0.5, 0.25, 0.125);
  m.specular = Color(0.3);
  m.specularExponent = 8;
  m.emissive = Color(0.01, 0.02, 0.03);
  return m;
}

TEST(WhittedTest, MissReturnsTheBackground) {
  Scene scene;
  scene.settings.background = Color(0.1, 0.2, 0.3);
  const SceneIntersector intersector(scene);
  const WhittedTracer<allEffects> tracer(scene, intersector);
  EXPECT_EQ(tracer.radiance(Ray{{0, 0, 5}, {0, 0, -1}}), Color(0.1, 0.2, 0.3));
}

TEST(WhittedTest, LocalModelAtAKnownPoint) {
  // Ray straight down onto a sphere at the origin; light on the axis above at an angle.
  Scene scene;
  scene.settings.globalAmbient = Color(0.5);
  const Material m = plainMaterial();
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform(), m));
  const Point3 lightPosition(3, 5, 0);
  scene.lights.push_back(PointLight{lightPosition, Color(0.9, 0.8, 0.7)});
  const SceneIntersector intersector(scene);
  const WhittedTracer<allEffects> tracer(scene, intersector);

  const Point3 p(0, 1, 0);
  const Vec3 n(0, 1, 0);
  const Vec3 l = glm::normalize(lightPosition - p);
  const Vec3 v(0, 1, 0);
  const Vec3 h = glm::normalize(l + v);
  const Color expected = m.emissive + m.ambient * 0.5 +
                         Color(0.9, 0.8, 0.7) * (m.diffuse * glm::dot(n, l) +
                                                 m.specular * std::pow(glm::dot(n, h), 8.0));
  expectNear(tracer.radiance(Ray{{0, 10, 0}, {0, -1, 0}}), expected);
}

TEST(WhittedTest, LightBehindTheSurfaceAddsNothing) {
  Scene scene;
  const Material m = plainMaterial();
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform(), m));
  scene.lights.push_back(PointLight{{0, -5, 0}, Color(1.0)});
  const SceneIntersector intersector(scene);
  const WhittedTracer<allEffects> tracer(scene, intersector);
  expectNear(tracer.radiance(Ray{{0, 10, 0}, {0, -1, 0}}),
             m.emissive + m.ambient * scene.settings.globalAmbient);
}

TEST(WhittedTest, OpaqueBlockerCastsAFullShadow) {
  Scene scene;
  const Material m = plainMaterial();
  // A floor slab with its top at y = 0, a cube hovering between it and the light.
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate({0, -1, 0}) * Transform::scale({10, 1, 10}), m));
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate({0, 2, 0}) * Transform::scale({0.5, 0.5, 0.5}), m));
  scene.lights.push_back(PointLight{{0, 10, 0}, Color(1.0)});
  const SceneIntersector intersector(scene);
  const WhittedTracer<allEffects> tracer(scene, intersector);
  const Color unlit = m.emissive + m.ambient * scene.settings.globalAmbient;
  // Under the blocker: shadowed. Far to the side: lit.
  expectNear(tracer.radiance(Ray{{0.1, 1.0, 0.1}, {0, -1, 0}}), unlit);
  EXPECT_GT(tracer.radiance(Ray{{6, 1.0, 0}, {0, -1, 0}}).r, unlit.r + 0.1);
}

TEST(WhittedTest, TransparentBlockerAttenuatesTheShadowPerSurface) {
  Scene scene;
  Material floor = plainMaterial();
  floor.specular = Color(0.0);
  Material glass = floor;
  glass.transparency = 0.5;
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate({0, -1, 0}) * Transform::scale({10, 1, 10}), floor));
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform::translate({0, 3, 0}), glass));
  scene.lights.push_back(PointLight{{0, 10, 0}, Color(1.0)});
  const SceneIntersector intersector(scene);
  const WhittedTracer<allEffects> tracer(scene, intersector);
  const Color unlit = floor.emissive + floor.ambient * scene.settings.globalAmbient;
  // Straight up from the floor the feeler crosses the sphere twice: 0.5 * 0.5 of the light.
  expectNear(tracer.radiance(Ray{{0, 1.0, 0}, {0, -1, 0}}), unlit + 0.25 * floor.diffuse);
}

TEST(WhittedTest, SurfacesAreTwoSided) {
  // From inside a sphere, the inner surface is lit by a light inside it.
  Scene scene;
  Material m = plainMaterial();
  m.specular = Color(0.0);
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform::scale({4, 4, 4}), m));
  scene.lights.push_back(PointLight{{0, 0, 0}, Color(1.0)});
  const SceneIntersector intersector(scene);
  const WhittedTracer<allEffects> tracer(scene, intersector);
  expectNear(tracer.radiance(Ray{{0, 0, 0}, {0, 0, 1}}),
             m.emissive + m.ambient * scene.settings.globalAmbient + m.diffuse);
}

TEST(RendererTest, ImageIsTheSameForAnyThreadCount) {
  Scene scene;
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform(), plainMaterial()));
  scene.lights.push_back(PointLight{{3, 4, 5}, Color(1.0)});
  scene.camera = CameraSpec{{0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 40};
  RenderSettings settings;
  settings.width = 70;  // not a multiple of the tile size
  settings.height = 45;
  settings.threads = 1;
  const Image one = renderScene(scene, settings);
  settings.threads = 3;
  const Image three = renderScene(scene, settings);
  EXPECT_EQ(one.pixels, three.pixels);
  EXPECT_NE(one.at(35, 22), scene.settings.background);  // the sphere is in the middle
  EXPECT_EQ(one.at(0, 0), scene.settings.background);
}

TEST(RendererTest, GridSupersamplingAveragesAcrossAnEdge) {
  Scene scene;
  scene.settings.background = Color(0.0);
  Material white;
  white.ambient = Color(1.0);
  white.diffuse = Color(0.0);
  scene.settings.globalAmbient = Color(1.0);
  // A cube covering exactly the left half of the view.
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate({-10, 0, 0}) * Transform::scale({10, 10, 1}), white));
  scene.camera = CameraSpec{{0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 40};
  RenderSettings settings;
  settings.width = 5;  // the middle column straddles x = 0
  settings.height = 5;
  settings.antialiasing.method = AntialiasingMethod::grid;
  settings.antialiasing.samplesPerAxis = 4;
  const Image image = renderScene(scene, settings);
  EXPECT_EQ(image.at(0, 2), Color(1.0));
  EXPECT_EQ(image.at(4, 2), Color(0.0));
  EXPECT_DOUBLE_EQ(image.at(2, 2).r, 0.5);
}

}  // namespace
}  // namespace hillray
