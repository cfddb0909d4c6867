// End-to-end: scenes built in code, exported, rendered by the installed POV-Ray, and
// checked against Hill's shading model evaluated by hand (sdl.md). Renders are tiny.

#include "povray/pov_export.hpp"
#include "povray/povray_runner.hpp"
#include "render/shapes/cube.hpp"
#include "render/shapes/sphere.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scene_objects.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <unistd.h>

namespace hillray {
namespace {

namespace fs = std::filesystem;
using testing_support::object;
using testing_support::writeFile;

constexpr int kWidth = 64;
constexpr int kHeight = 48;

#define SKIP_WITHOUT_POVRAY()                                                     \
  do {                                                                            \
    if (!povrayAvailable()) GTEST_SKIP() << "POV-Ray ('povray') is not on PATH"; \
  } while (false)

// Every directory the tests write to is new and is removed afterwards.
class ScratchDirectory : public testing_support::ScratchDirectory {
 public:
  ScratchDirectory() : testing_support::ScratchDirectory("hillray-povray-test") {}
};

// The primary ray through the centre of pixel (i, j), row 0 at the top: gluLookAt +
// gluPerspective (povray-reference.md 1.2), the camera both tracers must share.
Ray primaryRay(const CameraSpec& camera, int i, int j) {
  const Vec3 d = glm::normalize(camera.look - camera.eye);
  const Vec3 right = (double(kWidth) / kHeight) * glm::normalize(glm::cross(d, camera.up));
  const Vec3 up = glm::normalize(camera.up - glm::dot(camera.up, d) * d);
  const double focal = 1.0 / (2.0 * std::tan(0.5 * camera.viewAngleDegrees * M_PI / 180.0));
  const double x0 = (i + 0.5) / kWidth - 0.5;
  const double y0 = 0.5 - (j + 0.5) / kHeight;
  return Ray{camera.eye, glm::normalize(focal * d + x0 * right + y0 * up)};
}

// Nearest hit of `ray` with the sphere (centre, radius), if any.
std::optional<double> hitSphere(const Ray& ray, const Point3& centre, double radius) {
  const Vec3 oc = ray.origin - centre;
  const double b = glm::dot(oc, ray.direction);
  const double c = glm::dot(oc, oc) - radius * radius;
  const double discriminant = b * b - c;
  if (discriminant < 0.0) return std::nullopt;
  const double t = -b - std::sqrt(discriminant);
  if (t > 0.0) return t;
  return std::nullopt;
}

// Hill's local shading for one light, unshadowed except for `shadowFactor`:
// emissive + ambient*globalAmbient + S*light*(diffuse*(n.l) + specular*max(0, n.h)^exponent).
Color hillShade(const Material& m, const SceneSettings& s, const PointLight& light,
                const Point3& point, const Vec3& normal, const Point3& eye,
                double shadowFactor = 1.0) {
  Color colour = m.emissive + m.ambient * s.globalAmbient;
  const Vec3 l = glm::normalize(light.position - point);
  const Vec3 v = glm::normalize(eye - point);
  const double nl = glm::dot(normal, l);
  if (nl > 0.0) {
    const Vec3 h = glm::normalize(l + v);
    const double highlight = std::pow(std::max(0.0, glm::dot(normal, h)), m.specularExponent);
    colour += shadowFactor * light.color * (m.diffuse * nl + m.specular * highlight);
  }
  return colour;
}

void expectPixel(const Image8& image, int i, int j, const Color& expected) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(int(image.value(i, j, c)), int(quantise8(expected[c])), 1)
        << "pixel (" << i << ", " << j << ") channel " << c << ": expected linear "
        << expected[c];
  }
}

Image8 exportAndRender(const Scene& scene, const CameraSpec& camera, const fs::path& dir) {
  const fs::path pov = dir / "scene.pov";
  writeFile(pov, exportPov(scene, camera, kWidth, kHeight));
  return renderWithPovray(pov, kWidth, kHeight, dir / "pov.png");
}

TEST(PovrayRunnerEndToEnd, SphereCentreMatchesHillShading) {
  SKIP_WITHOUT_POVRAY();
  const Point3 sphereCentre(0.0, 0.0, 0.0);
  const double sphereRadius = 1.2;

  Scene scene;
  scene.settings.globalAmbient = Color(0.2);
  Material sphereMaterial;
  sphereMaterial.ambient = Color(0.5, 0.4, 0.3);
  sphereMaterial.diffuse = Color(0.7, 0.4, 0.2);
  sphereMaterial.specular = Color(0.3);
  sphereMaterial.specularExponent = 10.0;
  scene.objects.push_back(object(std::make_shared<Sphere>(),
                                 Transform::translate(sphereCentre) * Transform::scale(Vec3(sphereRadius)),
                                 sphereMaterial));
  Material cubeMaterial;
  cubeMaterial.diffuse = Color(0.2, 0.8, 0.3);
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate(Vec3(-2.2, 1.2, -1.0)) *
                                     Transform::rotate(30.0, Vec3(1, 1, 0)) * Transform::scale(Vec3(0.4)),
                                 cubeMaterial));
  const PointLight light{Point3(5.0, 5.0, 8.0), Color(1.0, 0.9, 0.8)};
  scene.lights.push_back(light);
  CameraSpec camera;
  camera.eye = Point3(0.0, 0.0, 6.0);
  camera.look = sphereCentre;
  camera.up = Vec3(0.0, 1.0, 0.0);
  camera.viewAngleDegrees = 40.0;

  ScratchDirectory dir;
  const Image8 image = exportAndRender(scene, camera, dir.path());
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  ASSERT_EQ(image.channels, 3);

  // The corner is background; the image is not.
  expectPixel(image, 0, kHeight - 1, scene.settings.background);
  int backgroundPixels = 0;
  for (int j = 0; j < kHeight; ++j) {
    for (int i = 0; i < kWidth; ++i) {
      bool isBackground = true;
      for (int c = 0; c < 3; ++c) {
        isBackground = isBackground &&
                       image.value(i, j, c) == quantise8(scene.settings.background[c]);
      }
      backgroundPixels += isBackground;
    }
  }
  // The sphere alone covers about pi * 13^2 pixels (radius 1.2 at distance 6, 24 pixels
  // per tan(20 degrees) * 6).
  const int sphereArea = 500;
  EXPECT_LT(backgroundPixels, kWidth * kHeight - sphereArea);

  // The pixel at the sphere's projected centre (the image centre, rounded to a pixel).
  const int i = kWidth / 2;
  const int j = kHeight / 2;
  const Ray ray = primaryRay(camera, i, j);
  const std::optional<double> t = hitSphere(ray, sphereCentre, sphereRadius);
  ASSERT_TRUE(t.has_value());
  const Point3 point = ray.at(*t);
  const Vec3 normal = glm::normalize(point - sphereCentre);
  expectPixel(image, i, j,
              hillShade(sphereMaterial, scene.settings, light, point, normal, camera.eye));

  // The cube is drawn somewhere up and to the left: its green dominates there.
  bool sawCube = false;
  for (int y = 0; y < kHeight / 2 && !sawCube; ++y) {
    for (int x = 0; x < kWidth / 3 && !sawCube; ++x) {
      sawCube = image.value(x, y, 1) > image.value(x, y, 0) + 20 &&
                image.value(x, y, 1) > image.value(x, y, 2);
    }
  }
  EXPECT_TRUE(sawCube);
}

// Hill's shadow feeler is attenuated by the transparency of every surface it crosses, even
// where no refracted ray is traced (transparency <= minTransparency): the exporter's opaque
// object + shadow-only stand-in must give T^2 behind a sphere, and the sphere itself opaque.
TEST(PovrayRunnerEndToEnd, WeakTransparencyShadowIsAttenuatedTwice) {
  SKIP_WITHOUT_POVRAY();
  const Point3 sphereCentre(0.0, 0.0, 0.0);
  const double sphereRadius = 0.5;
  const double floorTop = -0.9;

  Scene scene;
  scene.settings.globalAmbient = Color(0.2);
  Material sphereMaterial;
  sphereMaterial.diffuse = Color(0.9, 0.2, 0.2);
  sphereMaterial.transparency = 0.3;  // below minTransparency 0.5
  scene.objects.push_back(object(std::make_shared<Sphere>(),
                                 Transform::translate(sphereCentre) * Transform::scale(Vec3(sphereRadius)),
                                 sphereMaterial));
  Material floorMaterial;
  floorMaterial.ambient = Color(0.5);
  floorMaterial.diffuse = Color(0.6, 0.7, 0.8);
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate(Vec3(0.0, floorTop - 0.1, 0.0)) *
                                     Transform::scale(Vec3(3.0, 0.1, 3.0)),
                                 floorMaterial));
  const PointLight light{Point3(0.0, 10.0, 0.0), Color(1.0)};
  scene.lights.push_back(light);
  CameraSpec camera;
  camera.eye = Point3(0.0, 3.0, 6.0);
  camera.look = Point3(0.0, floorTop, 0.0);
  camera.viewAngleDegrees = 40.0;

  ScratchDirectory dir;
  const Image8 image = exportAndRender(scene, camera, dir.path());

  const int i = kWidth / 2;
  const int j = kHeight / 2;
  const Ray ray = primaryRay(camera, i, j);
  ASSERT_FALSE(hitSphere(ray, sphereCentre, sphereRadius).has_value());
  const double t = (floorTop - ray.origin.y) / ray.direction.y;
  const Point3 point = ray.at(t);
  // The shadow feeler goes straight up through the sphere: two crossings.
  ASSERT_LT(std::hypot(point.x, point.z), sphereRadius);
  const double shadowFactor = sphereMaterial.transparency * sphereMaterial.transparency;
  expectPixel(image, i, j,
              hillShade(floorMaterial, scene.settings, light, point, Vec3(0.0, 1.0, 0.0),
                        camera.eye, shadowFactor));

  // The sphere's top, where the camera sees it, is opaque Kd-lit red, not mixed with the floor.
  int topRow = -1;
  for (int y = 0; y < kHeight && topRow < 0; ++y) {
    if (image.value(i, y, 0) > image.value(i, y, 2) + 30) topRow = y;
  }
  ASSERT_GE(topRow, 0) << "sphere not found";
  const int y = topRow + 2;
  const Ray sphereRay = primaryRay(camera, i, y);
  const std::optional<double> sphereT = hitSphere(sphereRay, sphereCentre, sphereRadius);
  ASSERT_TRUE(sphereT.has_value());
  const Point3 spherePoint = sphereRay.at(*sphereT);
  expectPixel(image, i, y,
              hillShade(sphereMaterial, scene.settings, light, spherePoint,
                        glm::normalize(spherePoint - sphereCentre), camera.eye));
}

TEST(PovrayRunner, ParseErrorIsReportedAndNothingIsLeftBehind) {
  SKIP_WITHOUT_POVRAY();
  ScratchDirectory dir;
  const fs::path pov = dir.path() / "broken.pov";
  writeFile(pov, "#version 3.7;\nsphere { 0, 1 bogus_identifier }\n");
  try {
    renderWithPovray(pov, 8, 8, dir.path() / "out.png");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bogus_identifier"), std::string::npos) << e.what();
    // POV-Ray renders a copy; its messages name the caller's file.
    EXPECT_NE(std::string(e.what()).find("'" + pov.string() + "' line 2"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.path() / "out.png"));
  EXPECT_EQ(dir.entryCount(), 1) << "only the scene: the working directory is removed";
}

TEST(PovrayRunner, PathsWithSpacesOutsideTmpWork) {
  SKIP_WITHOUT_POVRAY();
  // Relative to the current directory (not under /tmp), with spaces in the names.
  const fs::path dir = fs::current_path() / ("hillray povray test " + std::to_string(::getpid()));
  fs::create_directories(dir);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  } cleanup{dir};
  const fs::path pov = dir / "my scene.pov";
  writeFile(pov,
            "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
            "background { rgb <0.2, 0.4, 0.6> }\ncamera { location -5*z look_at 0 }\n");
  const Image8 image = renderWithPovray(pov, 4, 3, dir / "my image.png");
  ASSERT_EQ(image.width, 4);
  ASSERT_EQ(image.height, 3);
  EXPECT_EQ(image.value(1, 1, 0), quantise8(0.2));
  EXPECT_EQ(image.value(1, 1, 1), quantise8(0.4));
  EXPECT_EQ(image.value(1, 1, 2), quantise8(0.6));
  EXPECT_TRUE(fs::exists(dir / "my image.png"));
}

TEST(PovrayRunner, MissingSceneFileIsAnError) {
  SKIP_WITHOUT_POVRAY();
  ScratchDirectory dir;
  EXPECT_THROW(renderWithPovray(dir.path() / "absent.pov", 8, 8, dir.path() / "out.png"),
               std::runtime_error);
}

}  // namespace
}  // namespace hillray
