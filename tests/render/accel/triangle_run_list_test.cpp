// The small meshes' run list (render/accel/triangle_run_list.hpp): its box tests four runs at a
// time are RayBoxTest's one by one, which member of the family a mesh takes, and that a small
// mesh, used however often, never builds an Embree structure. (Every mesh test of
// triangle_mesh_test.cpp is asked of both members: TriangleMeshBothAccelerators.)
#include "render/accel/triangle_accelerator.hpp"

#include "grammar/parser.hpp"
#include "interpreter/interpreter.hpp"
#include "render/renderer.hpp"
#include "render/shapes/extrusion.hpp"
#include "render/shapes/teapot.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace hillray {
namespace {

namespace fs = std::filesystem;

// A grid of `count` separate small triangles, in runs of up to four (each triangle a run of its
// own when `spread`, the next one too far away to join it).
MeshData triangleRow(std::uint32_t count, float spacing) {
  MeshData m;
  for (std::uint32_t i = 0; i < count; ++i) {
    const float x = spacing * float(i % 16), y = spacing * float(i / 16);
    const auto first = static_cast<std::uint32_t>(m.positions.size());
    m.positions.insert(m.positions.end(), {{x, y, 0.0f}, {x + 0.5f, y, 0.25f}, {x, y + 0.5f, -0.25f}});
    m.triangles.push_back({{first, first + 1, first + 2}, {-1, -1, -1}});
  }
  return m;
}

// Every run's box test four at a time against RayBoxTest::meets run by run, bit for bit, over
// rays of every kind: from afar and from inside boxes, along the axes, with 0 and -0 direction
// components, origins exactly in a box's planes, subnormal and huge components, NaN origins.
TEST(TriangleRunList, FourRunsAtATimeAreEachRunsOwnBoxTest) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const MeshData data = triangleRow(150, 1.25f);  // 150 runs: three masks, the last part full
  const TriangleMesh mesh(data, ShapeKind::mesh, TriangleAcceleratorChoice::runList);
  const TriangleRunList& list = std::get<TriangleRunList>(mesh.accelerator());
  ASSERT_EQ(list.groupCount(), 150u);
  ASSERT_EQ(list.maskCount(), 3u);
  const Bounds3 box = mesh.objectBounds();
  const Vec3 centre = box.centre();
  const double size = glm::length(box.upper - box.lower);
  long met = 0, missed = 0;
  for (int i = 0; i < 30000; ++i) {
    Ray r{centre + 1.2 * size * Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng))};
    const MeshData::Triangle& t = mesh.triangles()[std::size_t(rng() % mesh.triangleCount())];
    const Vec3 corner(mesh.positions()[t.vertex[rng() % 3]]);
    switch (i % 8) {
      case 0: break;
      case 1: r.direction = corner - r.origin; break;  // at a corner (inside its run's box)
      case 2: r.origin = corner; break;  // from a corner: in the box's planes, widened or not
      case 3: r.direction[i / 8 % 3] = (i & 8) != 0 ? 0.0 : -0.0; break;  // parallel to a slab
      case 4: {  // along an axis, through a corner's coordinates
        r.origin = corner;
        r.origin[i / 8 % 3] -= 30.0;
        r.direction = Vec3(0.0);
        r.direction[i / 8 % 3] = 1.0;
        break;
      }
      case 5: r.direction[i / 8 % 3] = 1e-310 * u(rng); break;  // a reciprocal that overflows
      case 6: r.direction *= 1e300; break;
      default: if (i % 64 == 7) r.origin.x = std::numeric_limits<double>::quiet_NaN(); break;
    }
    const TriangleRunList::RayRuns runs = list.rayRuns(r);
    if (runs.kind != TriangleRunList::RayRuns::Kind::boxes) continue;
    for (std::size_t mask = 0; mask < list.maskCount(); ++mask) {
      const std::uint64_t fourAtATime = list.runsMet(runs, mask);
      ASSERT_EQ(fourAtATime, list.runsMetOneByOne(runs.boxTest, mask)) << "ray " << i << " mask " << mask;
      met += std::popcount(fourAtATime);
      missed += (mask + 1 < list.maskCount() ? 64 : 150 - 128) - std::popcount(fourAtATime);
    }
  }
  EXPECT_GT(met, 30000);
  EXPECT_GT(missed, 30000 * 100);
}

// A ray without a direction meets no run; one whose own error reach is past an eighth of the
// margin is tested against every run (Embree's path tests every primitive for it).
TEST(TriangleRunList, RaysThatCannotUseTheBoxesMeetNoneOrEvery) {
  const TriangleMesh mesh(triangleRow(70, 2.0f), ShapeKind::mesh, TriangleAcceleratorChoice::runList);
  const TriangleRunList& list = std::get<TriangleRunList>(mesh.accelerator());
  ASSERT_EQ(list.groupCount(), 70u);
  EXPECT_EQ(list.rayRuns(Ray{Point3(0.0), Vec3(0.0)}).kind, TriangleRunList::RayRuns::Kind::none);
  Ray wide{Point3(-5.0, -5.0, 5.0), Vec3(0.0, 0.0, 1.0)};  // away from every triangle
  EXPECT_EQ(list.runsMet(list.rayRuns(wide), 0) | list.runsMet(list.rayRuns(wide), 1), 0u);
  wide.originError = Vec3(0.125 * mesh.margin() * 1.01);
  const TriangleRunList::RayRuns every = list.rayRuns(wide);
  EXPECT_EQ(every.kind, TriangleRunList::RayRuns::Kind::every);
  EXPECT_EQ(list.runsMet(every, 0), ~std::uint64_t(0));
  EXPECT_EQ(list.runsMet(every, 1), (std::uint64_t(1) << 6) - 1);
  wide.originError = Vec3(0.125 * mesh.margin() * 0.99);
  EXPECT_EQ(list.rayRuns(wide).kind, TriangleRunList::RayRuns::Kind::boxes);
}

// By size: up to smallMeshRuns runs the run list, past it Embree. The gate of course_shapes
// and the golden scenes' arch take the list; the teapot and a sphere of 288 triangles Embree.
TEST(TriangleRunList, SmallMeshesTakeTheRunListAndLargeOnesEmbree) {
  const TriangleMesh atTheLine(triangleRow(std::uint32_t(smallMeshRuns), 2.0f));
  EXPECT_EQ(atTheLine.groupCount(), smallMeshRuns);
  EXPECT_FALSE(atTheLine.tracedByEmbree());
  const TriangleMesh pastIt(triangleRow(std::uint32_t(smallMeshRuns) + 1, 2.0f));
  EXPECT_EQ(pastIt.groupCount(), smallMeshRuns + 1);
  EXPECT_TRUE(pastIt.tracedByEmbree());
  const std::vector<glm::vec2> gate{{1, -1},          {1.4f, -1},         {1, 0},           {1.4f, 0},
                                    {0.9239f, 0.3827f}, {1.2934f, 0.5358f}, {0.7071f, 0.7071f}, {0.9899f, 0.9899f},
                                    {0.3827f, 0.9239f}, {0.5358f, 1.2934f}, {0, 1},           {0, 1.4f},
                                    {-0.3827f, 0.9239f}, {-0.5358f, 1.2934f}, {-0.7071f, 0.7071f}, {-0.9899f, 0.9899f},
                                    {-0.9239f, 0.3827f}, {-1.2934f, 0.5358f}, {-1, 0},          {-1.4f, 0},
                                    {-1, -1},         {-1.4f, -1}};
  const std::shared_ptr<const TriangleMesh> extrusion = makeExtrusion(gate);
  EXPECT_EQ(extrusion->triangleCount(), 84u);
  EXPECT_FALSE(extrusion->tracedByEmbree());
  EXPECT_TRUE(makeTeapot()->tracedByEmbree());
  // A forced choice is kept whatever the size.
  EXPECT_TRUE(TriangleMesh(triangleRow(4, 2.0f), ShapeKind::mesh, TriangleAcceleratorChoice::embree).tracedByEmbree());
  EXPECT_FALSE(TriangleMesh(triangleRow(300, 2.0f), ShapeKind::mesh, TriangleAcceleratorChoice::runList).tracedByEmbree());
}

// A small mesh used a thousand times is one shape, and no Embree structure is built for it,
// not at the scene's making nor in its render (EmbreeTriangles::buildCount counts every mesh
// structure Embree builds; the large mesh's test is EmbreeTriangles.AMeshUsedAThousandTimesIsBuiltOnce).
TEST(TriangleRunList, ASmallMeshUsedAThousandTimesBuildsNoEmbreeStructure) {
  std::string text = "camera { eye 0 4 30 look 0 0 0 up 0 1 0 viewAngle 40 }\nlight 5 8 4 1 1 1\n";
  for (int i = 0; i < 1000; ++i) {
    text += "push translate " + std::to_string(i % 40 - 20) + " " + std::to_string(i / 40 - 12) +
            " 0 scale .4 .4 .4 mesh \"mesh_prism.obj\" pop\n";
  }
  static std::vector<ast::Program> programs;  // the scene refers to its program's source
  programs.push_back(parseText(text, "scene.sdl"));
  EvaluationOptions options;
  options.searchDirectories = {fs::path(HILLRAY_SOURCE_DIR) / "tests/golden/shapes"};
  const std::uint64_t before = EmbreeTriangles::buildCount();
  const Evaluation evaluation = evaluate(programs.back(), options);
  ASSERT_EQ(evaluation.scene.objects.size(), 1000u);
  const auto* prism = dynamic_cast<const TriangleMesh*>(evaluation.scene.objects.front().shape.get());
  ASSERT_NE(prism, nullptr);
  EXPECT_FALSE(prism->tracedByEmbree());
  for (const SceneObject& object : evaluation.scene.objects)
    EXPECT_EQ(object.shape.get(), evaluation.scene.objects.front().shape.get());
  RenderSettings settings;
  settings.width = 48;
  settings.height = 36;
  settings.threads = 2;
  const Image image = renderScene(evaluation.scene, settings);
  EXPECT_EQ(EmbreeTriangles::buildCount() - before, 0u);
  int lit = 0;
  for (const Color& c : image.pixels) lit += c != evaluation.scene.settings.background;
  EXPECT_GT(lit, 200);
}

}  // namespace
}  // namespace hillray
