// room2.dat (../shared/corpus/hill/scenes) with stand-ins for its two bitmaps, neat.bmp and
// cool.bmp, which were never published: made here as 24-bit BMP files and found through a
// search directory (-I), the scene renders completely, and its pictures show.
#include "grammar/parser.hpp"
#include "image/image_io.hpp"
#include "interpreter/interpreter.hpp"
#include "render/renderer.hpp"
#include "render/shapes/shape.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"
#include "tests/support/stand_in_pictures.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace hillray {
namespace {

namespace fs = std::filesystem;

const fs::path room2 = fs::path(HILLRAY_SHARED_DIR) / "corpus/hill/scenes/room2.dat";

Image8 renderRoom2(const fs::path& pictures) {
  // room2.dat's text, whole (its three taperedTubes included).
  const ast::Program program = parseText(testing_support::readFile(room2), room2.string());
  EvaluationOptions options;
  options.searchDirectories = {pictures};
  const Evaluation evaluation = evaluate(program, options);
  EXPECT_EQ(evaluation.scene.pixmaps.size(), 2u);
  size_t tubes = 0;
  for (const SceneObject& object : evaluation.scene.objects) {
    tubes += !object.isBoolean() && object.shape->kind() == ShapeKind::taperedTube;
  }
  EXPECT_EQ(tubes, 3u);
  for (const Diagnostic& warning : evaluation.warnings) {
    EXPECT_EQ(warning.message.find("picture"), std::string::npos) << warning.message;
    EXPECT_EQ(warning.message.find("pixmap"), std::string::npos) << warning.message;
  }
  RenderSettings settings;
  settings.width = 96;
  settings.height = 72;
  return quantise(renderScene(evaluation.scene, settings));
}

TEST(Room2Pictures, RendersWithStandInBitmapsFoundThroughASearchDirectory) {
  if (!fs::exists(room2)) GTEST_SKIP() << "../shared/corpus/hill is absent: the corpus tests run in CI";
  testing_support::ScratchDirectory first("hillray-room2");
  testing_support::ScratchDirectory second("hillray-room2");
  testing_support::writeRoom2StandIns(first.path());
  testing_support::writeRoom2StandIns(second.path());
  // Another wall picture, the same cube picture.
  testing_support::writeStandInPicture(second.path() / "neat.bmp", 50);
  const Image8 a = renderRoom2(first.path());
  const Image8 b = renderRoom2(second.path());
  ASSERT_EQ(a.values.size(), b.values.size());
  // The wall (texture 1, neat.bmp) shows its picture: changing the picture changes the image.
  size_t differing = 0;
  for (size_t i = 0; i < a.values.size(); ++i) differing += a.values[i] != b.values[i];
  EXPECT_GT(differing, a.values.size() / 50) << "the wall's picture does not show";
}

}  // namespace
}  // namespace hillray
