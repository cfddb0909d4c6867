// Embree as the triangle engine, at the scene level: a mesh used a thousand times is built
// once; images of mesh scenes are the same for any thread count; a shadow feeler's any-hit
// answer is the nearest-hit answer.
#include "grammar/parser.hpp"
#include "interpreter/interpreter.hpp"
#include "render/accel/embree_triangles.hpp"
#include "render/intersection.hpp"
#include "render/renderer.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

namespace hillray {
namespace {

namespace fs = std::filesystem;

const fs::path goldenShapes = fs::path(HILLRAY_SOURCE_DIR) / "tests/golden/shapes";

Evaluation evaluateText(const std::string& text) {
  static std::vector<ast::Program> programs;  // the scene refers to its program's source
  programs.push_back(parseText(text, "scene.sdl"));
  EvaluationOptions options;
  options.searchDirectories = {goldenShapes};
  return evaluate(programs.back(), options);
}

TEST(EmbreeTriangles, AMeshUsedAThousandTimesIsBuiltOnce) {
  std::string text = "camera { eye 0 4 30 look 0 0 0 up 0 1 0 viewAngle 40 }\nlight 5 8 4 1 1 1\n";
  for (int i = 0; i < 1000; ++i) {
    text += "push translate " + std::to_string(i % 40 - 20) + " " + std::to_string(i / 40 - 12) +
            " 0 scale .4 .4 .4 mesh \"mesh_ball.obj\" pop\n";
  }
  const std::uint64_t before = EmbreeTriangles::buildCount();
  const Evaluation evaluation = evaluateText(text);
  ASSERT_EQ(evaluation.scene.objects.size(), 1000u);
  EXPECT_EQ(EmbreeTriangles::buildCount() - before, 1u);
  for (const SceneObject& object : evaluation.scene.objects)
    EXPECT_EQ(object.shape.get(), evaluation.scene.objects.front().shape.get());
  // Rendering it builds nothing more.
  RenderSettings settings;
  settings.width = 48;
  settings.height = 36;
  settings.threads = 2;
  const Image image = renderScene(evaluation.scene, settings);
  EXPECT_EQ(EmbreeTriangles::buildCount() - before, 1u);
  int lit = 0;
  for (const Color& c : image.pixels) lit += c != evaluation.scene.settings.background;
  EXPECT_GT(lit, 200);
}

TEST(EmbreeTriangles, MeshImagesAreTheSameForAnyThreadCount) {
  for (const char* name : {"teapot.sdl", "mesh.sdl"}) {
    const ast::Program program = parseFile(goldenShapes / name);
    EvaluationOptions options;
    const Evaluation evaluation = evaluate(program, options);
    RenderSettings settings;
    settings.width = 96;
    settings.height = 72;
    settings.threads = 1;
    const Image one = renderScene(evaluation.scene, settings);
    settings.threads = 3;
    const Image three = renderScene(evaluation.scene, settings);
    EXPECT_EQ(one.pixels, three.pixels) << name;
  }
}

// The shadow feeler of an all-opaque scene asks SceneIntersector::occluded, not for the nearest
// hit: for any ray and length, both must agree, meshes and Booleans of meshes included.
TEST(EmbreeTriangles, OccludedAgreesWithTheNearestHit) {
  const Evaluation evaluation = evaluateText(
      "push translate -.5 .7 0 scale .6 .6 .6 mesh \"mesh_ball.obj\" pop\n"
      "push translate .6 .1 -.9 rotate 30 0 1 0 scale .5 .5 .5 mesh \"mesh_prism.obj\" pop\n"
      "difference { push translate 1 .5 1 scale .5 .5 .5 mesh \"mesh_ball.obj\" pop\n"
      "  push translate 1.2 .7 1.2 scale .3 .3 .3 sphere pop }\n"
      "push translate 0 -.25 0 scale 3 .25 3 cube pop\n");
  const SceneIntersector intersector(evaluation.scene);
  ASSERT_TRUE(intersector.allOpaque());
  std::mt19937_64 random(9);
  std::uniform_real_distribution<double> u(-3.0, 3.0), length(0.0, 2.0);
  int blocked = 0, clear = 0;
  for (int i = 0; i < 20000; ++i) {
    const Ray ray{Point3(u(random), u(random), u(random)), Vec3(u(random), u(random), u(random))};
    const double tMax = length(random);
    SurfaceInteraction hit;
    const bool nearest = intersector.intersect(ray, tMax, hit);
    ASSERT_EQ(intersector.occluded(ray, tMax), nearest) << "ray " << i;
    (nearest ? blocked : clear)++;
  }
  EXPECT_GT(blocked, 2000);
  EXPECT_GT(clear, 2000);
}

}  // namespace
}  // namespace hillray
