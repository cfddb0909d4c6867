// The tutorial (docs/tutorial.md): each step's scene in examples/tutorial/ still evaluates with
// the warnings the text says it gives, and still renders as the picture committed beside the
// text shows (docs/tutorial/, made by scripts/make-tutorial-images), to 99.9 % of the channel
// values, as the golden images are held.
#include "grammar/parser.hpp"
#include "image/image_compare.hpp"
#include "image/image_io.hpp"
#include "interpreter/interpreter.hpp"
#include "render/renderer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace hillray {
namespace {

namespace fs = std::filesystem;

struct TutorialStep {
  const char* scene;
  const char* picture;
  AntialiasingMethod antialiasing;
};

// step7.png and heat-map.png are compare's side-by-side images (POV-Ray's render in them): the
// CLI tests check compare itself.
constexpr TutorialStep kSteps[] = {
    {"step1.sdl", "step1.png", AntialiasingMethod::none},
    {"step2.sdl", "step2.png", AntialiasingMethod::none},
    {"step3.sdl", "step3.png", AntialiasingMethod::none},
    {"step4.sdl", "step4.png", AntialiasingMethod::none},
    {"step5.sdl", "step5.png", AntialiasingMethod::none},
    {"step5.sdl", "step6.png", AntialiasingMethod::pov1},
};

TEST(Tutorial, EachStepRendersAsItsPicture) {
  const fs::path root = HILLRAY_SOURCE_DIR;
  for (const TutorialStep& step : kSteps) {
    const ast::Program program = parseFile(root / "examples/tutorial" / step.scene);
    const Evaluation evaluation = evaluate(program);
    EXPECT_TRUE(evaluation.warnings.empty()) << step.scene;
    RenderSettings settings;
    settings.width = 320;
    settings.height = 240;
    settings.antialiasing.method = step.antialiasing;
    const Image8 ours = quantise(renderScene(evaluation.scene, settings));
    const fs::path picture = root / "docs/tutorial" / step.picture;
    ASSERT_TRUE(fs::exists(picture)) << picture << ": run scripts/make-tutorial-images";
    const ImageDifference difference = compareImages(ours, readImage8(picture));
    EXPECT_GE(difference.exactMatchPercent, 99.9)
        << step.picture << ": run scripts/make-tutorial-images if the change is meant";
  }
  // The text's pictures all exist, the comparisons too.
  for (const char* picture : {"step7.png", "heat-map.png"}) {
    EXPECT_TRUE(fs::exists(root / "docs/tutorial" / picture)) << picture;
  }
  // Step 1 has no light: the scene-wide warning is the command line's (cli/scene_loading.cpp),
  // checked by the CLI tests; here its scene simply has none.
  EXPECT_TRUE(evaluate(parseFile(root / "examples/tutorial/step1.sdl")).scene.lights.empty());
}

}  // namespace
}  // namespace hillray
