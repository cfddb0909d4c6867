// Golden images: every example, the held-out scene, and the small scenes of each shape kind
// and each effect, rendered by hillray and compared with POV-Ray's reference render of the
// same scene (scripts/make-references regenerates them). At least 99.9 % of 8-bit channel
// values must be equal.
#include "grammar/parser.hpp"
#include "image/image_compare.hpp"
#include "image/image_io.hpp"
#include "interpreter/interpreter.hpp"
#include "render/renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace hillray {
namespace {

namespace fs = std::filesystem;

constexpr double requiredMatchPercent = 99.9;

// The examples and the held-out scene at 320x240; the per-shape and per-effect scenes are
// small (160x120) so that the suite stays fast.
constexpr int exampleWidth = 320;
constexpr int exampleHeight = 240;
constexpr int smallWidth = 160;
constexpr int smallHeight = 120;

// tests/golden/<dir>/NAME.sdl is compared with tests/golden/references/<dir>_NAME.png.
constexpr const char* smallSceneDirectories[] = {"shapes", "effects", "booleans", "textures"};

struct GoldenCase {
  std::string name;
  fs::path scene;
  fs::path reference;
  int width = exampleWidth;
  int height = exampleHeight;
};

std::vector<GoldenCase> goldenCases() {
  const fs::path root = HILLRAY_SOURCE_DIR;
  std::vector<GoldenCase> cases;
  for (const auto& entry : fs::directory_iterator(root / "examples")) {
    if (entry.path().extension() != ".sdl") continue;
    const std::string name = entry.path().stem().string();
    cases.push_back({"example_" + name, entry.path(),
                     root / "tests/golden/references" / (name + ".png")});
  }
  for (const auto& entry : fs::directory_iterator(root / "tests/golden/heldout")) {
    if (entry.path().extension() != ".sdl") continue;
    fs::path reference = entry.path();
    reference.replace_extension(".png");
    cases.push_back({"heldout_" + entry.path().stem().string(), entry.path(), reference});
  }
  for (const char* directory : smallSceneDirectories) {
    const fs::path folder = root / "tests/golden" / directory;
    if (!fs::is_directory(folder)) continue;
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.path().extension() != ".sdl") continue;
      const std::string name = std::string(directory) + "_" + entry.path().stem().string();
      cases.push_back({name, entry.path(), root / "tests/golden/references" / (name + ".png"),
                       smallWidth, smallHeight});
    }
  }
  std::sort(cases.begin(), cases.end(),
            [](const GoldenCase& a, const GoldenCase& b) { return a.name < b.name; });
  return cases;
}

void PrintTo(const GoldenCase& golden, std::ostream* out) { *out << golden.scene; }

class GoldenImageTest : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenImageTest, MatchesPovRayReference) {
  const GoldenCase& golden = GetParam();
  ASSERT_TRUE(fs::exists(golden.reference))
      << "no reference image " << golden.reference << ": run scripts/make-references";
  const ast::Program program = parseFile(golden.scene);
  const Evaluation evaluation = evaluate(program);
  RenderSettings settings;
  settings.width = golden.width;
  settings.height = golden.height;
  const Image8 ours = quantise(renderScene(evaluation.scene, settings));
  const Image8 reference = readImage8(golden.reference);
  const ImageDifference difference = compareImages(ours, reference);
  EXPECT_GE(difference.exactMatchPercent, requiredMatchPercent)
      << golden.scene << ": max difference " << difference.maxDifference << ", RMSE "
      << difference.rmse << " (hillray compare " << golden.scene.filename() << " --width "
      << golden.width << " --height " << golden.height << " shows where)";
  RecordProperty("exact_match_percent", std::to_string(difference.exactMatchPercent));
}

INSTANTIATE_TEST_SUITE_P(Golden, GoldenImageTest, ::testing::ValuesIn(goldenCases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace hillray
