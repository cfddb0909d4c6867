// Hard cases, family "scales and offsets": every shape, on a mirror floor with a light and the
// camera, the whole scene scaled by 1e-30 ... 1e30 or moved 1e3 ... 1e9 away, renders the image it
// renders at scale 1 at the origin. No tolerance in the tracer is an absolute distance (hit
// points carry their own error bounds), so nothing but rounding may change. Small images (48x36)
// keep the family fast; the shape fills most of the frame.

#include "image/image.hpp"
#include "render/renderer.hpp"
#include "render/shapes/cube.hpp"
#include "tests/hard_cases/hard_case_support.hpp"

#include <gtest/gtest.h>

#include <string>

namespace hillray::hard_cases {
namespace {

// The shape, fitted into the unit ball and tilted, resting above a mirror slab; world = the
// placement of the whole scene.
Scene shapeScene(ShapeKind kind, const Transform& world) {
  const std::shared_ptr<const Shape> shape = testing_support::exampleShape(kind);
  Material surface;
  surface.ambient = Color(0.2, 0.1, 0.1);
  surface.diffuse = Color(0.7, 0.3, 0.2);
  surface.specular = Color(0.5);
  surface.specularExponent = 30;
  Material floor;
  floor.diffuse = Color(0.4, 0.5, 0.4);
  floor.reflectivity = 0.6;  // above minReflectivity: mirror rays are traced
  Transform fit;
  if (kind == ShapeKind::plane) {
    fit = Transform::translate({0, -0.5, 0}) * Transform::rotate(-80, {1, 0.1, 0});
  } else {
    const Bounds3 bounds = shape->objectBounds();
    const Vec3 half = 0.5 * (bounds.upper - bounds.lower);
    const double size = std::max({half.x, half.y, half.z});
    fit = Transform::rotate(25, {1, 2, 0.5}) * Transform::scale(Vec3(1.0 / size)) *
          Transform::translate(-0.5 * (bounds.lower + bounds.upper));
  }
  Scene scene;
  scene.settings.globalAmbient = Color(0.3);
  scene.objects.push_back(placed(shape, world * fit));
  scene.objects.back().material = surface;
  scene.objects.push_back(placed(std::make_shared<Cube>(), world * Transform::translate({0, -1.2, 0}) *
                                                               Transform::scale({3, 0.1, 3})));
  scene.objects.back().material = floor;
  scene.lights.push_back({world.applyToPoint({4, 5, 3}), Color(0.9)});
  scene.camera = CameraSpec{world.applyToPoint({2.2, 1.6, 3.4}), world.applyToPoint({0, -0.2, 0}),
                            Vec3(0, 1, 0), 45};
  return scene;
}

double equalPercent(const Image8& a, const Image8& b) {
  std::size_t equal = 0;
  for (std::size_t i = 0; i < a.values.size(); ++i) equal += a.values[i] == b.values[i];
  return 100.0 * double(equal) / double(a.values.size());
}

struct Placement {
  std::string name;
  double scale;
  double offset;
};

class ScalesAndOffsets : public ::testing::TestWithParam<ShapeKind> {};

TEST_P(ScalesAndOffsets, RenderTheImageOfScaleOne) {
  RenderSettings settings;
  settings.width = 48;
  settings.height = 36;
  settings.threads = 1;
  const Image8 unit = quantise(renderScene(shapeScene(GetParam(), Transform()), settings));
  const Placement placements[] = {
      {"scale 1e-30", 1e-30, 0}, {"scale 1e-20", 1e-20, 0}, {"scale 1e-6", 1e-6, 0},
      {"scale 1e-3", 1e-3, 0},   {"scale 1e3", 1e3, 0},     {"scale 1e8", 1e8, 0},
      {"scale 1e20", 1e20, 0},   {"scale 1e30", 1e30, 0},   {"offset 1e3", 1, 1e3},
      {"offset 1e6", 1, 1e6},    {"offset 1e9", 1, 1e9}};
  for (const Placement& placement : placements) {
    const Transform world = Transform::translate(Vec3(placement.offset, -0.5 * placement.offset, 0.25 * placement.offset)) *
                            Transform::scale(Vec3(placement.scale));
    const Image8 moved = quantise(renderScene(shapeScene(GetParam(), world), settings));
    // Rounding differs elsewhere, so a value may move by a step where a pixel's centre lies
    // within rounding of an edge; a speckle, a lost shadow or reflection costs far more.
    EXPECT_GE(equalPercent(unit, moved), 99.5) << placement.name;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryShape, ScalesAndOffsets, ::testing::ValuesIn(allShapeKinds),
                         [](const auto& info) { return std::string(shapeKindName(info.param)); });

}  // namespace
}  // namespace hillray::hard_cases
