// Golden images: every example, and the held-out scene, rendered by hillray and compared with
// POV-Ray's reference render of the same scene (scripts/make-references regenerates them).
// At least 99.9 % of 8-bit channel values must be equal.
#include "grammar/parser.hpp"
#include "interpreter/interpreter.hpp"
#include "render/image_compare.hpp"
#include "render/image_io.hpp"
#include "render/renderer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace hillray {
namespace {

namespace fs = std::filesystem;

constexpr int goldenWidth = 320;
constexpr int goldenHeight = 240;
constexpr double requiredMatchPercent = 99.9;

struct GoldenCase {
  std::string name;
  fs::path scene;
  fs::path reference;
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
  settings.width = goldenWidth;
  settings.height = goldenHeight;
  const Image8 ours = quantise(renderScene(evaluation.scene, settings));
  const Image8 reference = readImage8(golden.reference);
  const ImageDifference difference = compareImages(ours, reference);
  EXPECT_GE(difference.exactMatchPercent, requiredMatchPercent)
      << golden.scene << ": max difference " << difference.maxDifference << ", RMSE "
      << difference.rmse << " (hillray compare " << golden.scene.filename() << " shows where)";
  RecordProperty("exact_match_percent", std::to_string(difference.exactMatchPercent));
}

INSTANTIATE_TEST_SUITE_P(ExamplesAndHeldOut, GoldenImageTest, ::testing::ValuesIn(goldenCases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace hillray
