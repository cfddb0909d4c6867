// hillray's pov1 and pov2 against POV-Ray 3.7's own +AM1 / +AM2 renders (with -J) of the
// exported scene, adaptive and forced (threshold 0), at 100x75 (povray-reference.md 4.6).
// Also counts the supersampled pixels from the primary-ray total, to show that the adaptive
// modes spend their samples on a small fraction of the image.
#include "grammar/parser.hpp"
#include "image/image_compare.hpp"
#include "interpreter/interpreter.hpp"
#include "povray/pov_export.hpp"
#include "povray/povray_runner.hpp"
#include "render/default_camera.hpp"
#include "render/renderer.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <ios>
#include <sstream>
#include <string>
#include <vector>

namespace hillray {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 100;
constexpr int kHeight = 75;
// Per block, the reference row above and column left: 3 block rows x 100 + 4 block columns x 75
// (POV-Ray's "Pixels" 8100 = 7500 + 600 for +AM1).
constexpr int kMethod1References = 3 * kWidth + 4 * kHeight;

struct PovCase {
  const char* name;
  AntialiasingMethod method;
  double threshold;
  int depth;
};

std::string povThreshold(double threshold) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(4);
  out << threshold;
  return out.str();
}

void PrintTo(const PovCase& c, std::ostream* out) { *out << c.name; }

class PovrayAntialiasingTest : public ::testing::TestWithParam<PovCase> {};

TEST_P(PovrayAntialiasingTest, MatchesPovRay) {
  if (!povrayAvailable()) GTEST_SKIP() << "POV-Ray ('povray') is not on PATH: cannot compare";
  const PovCase& c = GetParam();
  const fs::path sceneFile = fs::path(HILLRAY_SOURCE_DIR) / "tests/golden/heldout/cubes_and_spheres.sdl";
  const Evaluation evaluation = evaluate(parseFile(sceneFile));
  const Scene& scene = evaluation.scene;

  RenderSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  settings.antialiasing.method = c.method;
  settings.antialiasing.threshold = c.threshold;
  settings.antialiasing.depth = c.depth;
  RenderStatistics statistics;
  settings.statistics = &statistics;
  const Image8 ours = quantise(renderScene(scene, settings));

  testing_support::ScratchDirectory scratch("hillray-pov-aa-test");
  const fs::path pov = scratch.path() / "scene.pov";
  std::ofstream(pov) << exportPov(scene, cameraFor(scene), kWidth, kHeight);
  const std::vector<std::string> options = {
      "+A" + povThreshold(c.threshold), c.method == AntialiasingMethod::pov1 ? "+AM1" : "+AM2",
      "+R" + std::to_string(c.depth), "-J"};
  const Image8 theirs = renderWithPovray(pov, kWidth, kHeight, scratch.path() / "pov.png", options);

  const ImageDifference difference = compareImages(ours, theirs);
  // Every case matches 100 %: POV-Ray sums and divides its samples in 32-bit float and so
  // does hillray (render/antialiasing/pov_method1.cpp), which matters where a value lies on a
  // half-step of the 8-bit encoding (this scene's background 0.1 is 25.5 exactly).
  EXPECT_EQ(difference.equalValues, difference.values)
      << c.name << ": " << difference.exactMatchPercent << " % of values equal, max difference "
      << difference.maxDifference;
  EXPECT_LE(difference.maxDifference, 1) << c.name;
  RecordProperty("exact_match_percent", std::to_string(difference.exactMatchPercent));

  const long long pixels = kWidth * kHeight;
  const long long primary = static_cast<long long>(statistics.rays(RayKind::primary));
  if (c.method == AntialiasingMethod::pov1) {
    const long long extra = primary - pixels - kMethod1References;
    ASSERT_EQ(extra % (c.depth * c.depth), 0) << primary;
    const long long supersampled = extra / (c.depth * c.depth);
    RecordProperty("supersampled_pixels", std::to_string(supersampled));
    if (c.threshold == 0.0) {
      EXPECT_EQ(supersampled, pixels);
    } else {
      EXPECT_GT(supersampled, 0);
      EXPECT_LT(supersampled, pixels / 4) << "adaptive +AM1 should supersample edges only";
    }
  } else {
    long long cornerSamples = 0;
    for (int y0 = 0; y0 < kHeight; y0 += tileSize) {
      for (int x0 = 0; x0 < kWidth; x0 += tileSize) {
        cornerSamples += (std::min(tileSize, kWidth - x0) + 1LL) * (std::min(tileSize, kHeight - y0) + 1LL);
      }
    }
    EXPECT_EQ(cornerSamples, 8112);  // POV-Ray's "Pixels" for +AM2
    const long long extra = primary - cornerSamples;
    RecordProperty("subdivision_samples", std::to_string(extra));
    if (c.threshold == 0.0 && c.depth == 3) {
      EXPECT_EQ(extra, pixels * 21);  // POV-Ray's "Samples": 157 500
    }
    if (c.threshold > 0.0) {
      EXPECT_LT(extra, pixels * 21 / 4) << "adaptive +AM2 should subdivide edges only";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Methods, PovrayAntialiasingTest,
    ::testing::Values(PovCase{"AM1_R3_T0_3", AntialiasingMethod::pov1, 0.3, 3},
                      PovCase{"AM1_R2_T0_1", AntialiasingMethod::pov1, 0.1, 2},
                      PovCase{"AM2_R3_T0_1", AntialiasingMethod::pov2, 0.1, 3},
                      PovCase{"AM2_R4_T0_3", AntialiasingMethod::pov2, 0.3, 4},
                      PovCase{"AM1_R3_forced", AntialiasingMethod::pov1, 0.0, 3},
                      PovCase{"AM1_R2_forced", AntialiasingMethod::pov1, 0.0, 2},
                      PovCase{"AM2_R3_forced", AntialiasingMethod::pov2, 0.0, 3},
                      PovCase{"AM2_R1_forced", AntialiasingMethod::pov2, 0.0, 1}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace hillray
