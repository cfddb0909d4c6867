// Hard cases, family "exponential ray trees": materials whose mirror and refracted rays both
// keep weights above Hill's 1/255 cut-off make a tree that doubles at each level. Each camera
// ray's tree is held to maxRaysPerCameraRay (render/ray_tree_budget.hpp), shared by weight; the
// cut rays are counted, and the interpreter warns where the material is made.
// Issue 15 defect 5: reflectivity 1 and transparency 1 on nested glass at depth 64 did not
// finish an 8x6 render in 30 s.

#include "render/ray_tree_budget.hpp"
#include "render/render_statistics.hpp"
#include "render/renderer.hpp"
#include "tests/interpreter/interpreter_test_support.hpp"

#include <gtest/gtest.h>

#include <string>

namespace hillray {
namespace {

std::string nestedGlass(double reflectivity, double transparency, int depth) {
  return "camera { eye 0 0 4 look 0 0 0 up 0 1 0 viewAngle 30 }\n"
         "light 3 4 5 1 1 1\n"
         "maxRecursionDepth " + std::to_string(depth) + "\n"
         "reflectivity " + std::to_string(reflectivity) + "\n"
         "transparency " + std::to_string(transparency) + " speedOfLight 0.7\n"
         "sphere\n"
         "push scale .7 .7 .7 sphere pop\n"
         "push scale .4 .4 .4 sphere pop\n";
}

TEST(RayTreeBudget, TheTreeSizeCountsPathsAboveTheCutoff) {
  EXPECT_EQ(rayTreeSize(0.0, 0.0, 64), 1);                  // no secondary rays
  EXPECT_EQ(rayTreeSize(0.9, 0.0, 10), 11);                 // one chain, 0.9^10 > 1/255
  EXPECT_EQ(rayTreeSize(0.5, 0.5, 64), 255);                // halving: 7 levels above 1/255
  EXPECT_EQ(rayTreeSize(1.0, 1.0, 20), (1 << 21) - 1);      // a full binary tree
  EXPECT_EQ(rayTreeSize(1.0, 1.0, 64), std::int64_t(1) << 62);  // saturated
}

TEST(RayTreeBudget, AnExponentialTreeFinishesWithinItsBudgetAndIsCounted) {
  const testing_support::Evaluated scene = testing_support::run(nestedGlass(1.0, 1.0, 64));
  // The warning names the material's statement (the later of the two: transparency, line 5).
  bool warned = false;
  for (const Diagnostic& warning : scene.evaluation.warnings) {
    if (warning.message.find("ray tree") != std::string::npos) {
      warned = true;
      EXPECT_EQ(warning.location.line, 5u);
      EXPECT_NE(warning.message.find("65536"), std::string::npos) << warning.message;
    }
  }
  EXPECT_TRUE(warned);
  RenderStatistics statistics;
  RenderSettings settings;
  settings.width = 2;
  settings.height = 2;
  settings.threads = 1;
  settings.statistics = &statistics;
  renderScene(scene.scene(), settings);
  const std::uint64_t primary = statistics.rays(RayKind::primary);
  const std::uint64_t secondary = statistics.rays(RayKind::reflected) + statistics.rays(RayKind::refracted) +
                                  statistics.rays(RayKind::internallyReflected) +
                                  statistics.rays(RayKind::transmitted);
  EXPECT_EQ(primary, 4u);
  EXPECT_LE(primary + secondary, primary * std::uint64_t(maxRaysPerCameraRay));
  EXPECT_GT(statistics.counters.budgetCutoffs, 0u);
  EXPECT_NE(formatStatistics(statistics).find("ray budget"), std::string::npos);
}

TEST(RayTreeBudget, ATreeWithinTheBudgetIsTracedWhole) {
  // Weights that halve: the cut-off ends every path long before the budget.
  const testing_support::Evaluated scene = testing_support::run(nestedGlass(0.55, 0.55, 64));
  for (const Diagnostic& warning : scene.evaluation.warnings) {
    EXPECT_EQ(warning.message.find("ray tree"), std::string::npos) << warning.message;
  }
  RenderStatistics statistics;
  RenderSettings settings;
  settings.width = 8;
  settings.height = 6;
  settings.threads = 1;
  settings.statistics = &statistics;
  renderScene(scene.scene(), settings);
  EXPECT_EQ(statistics.counters.budgetCutoffs, 0u);
  EXPECT_GT(statistics.counters.weightCutoffs, 0u);
}

}  // namespace
}  // namespace hillray
