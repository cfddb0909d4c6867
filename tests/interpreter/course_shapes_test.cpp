// The course's statements `taperedTube s w` and `extrude FILE`: the shapes they make, the
// point file read through the search path, and located errors in the scene and in the file.
#include "interpreter/strip_file_reader.hpp"
#include "render/shapes/tapered_tube.hpp"
#include "render/shapes/triangle_mesh.hpp"
#include "tests/interpreter/interpreter_test_support.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace hillray {
namespace {

namespace fs = std::filesystem;
using testing_support::errorOf;
using testing_support::run;

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

const char* const uStrip = "8\n1 0  2 0\n1 1  2 2\n-1 1  -2 2\n-1 0  -2 0\n";

TEST(TaperedTubeStatement, MakesTheTubeWithItsRadiusAndThickness) {
  const auto evaluated = run("taperedTube .75 .15");
  ASSERT_EQ(evaluated.scene().objects.size(), 1u);
  const auto& tube = dynamic_cast<const TaperedTube&>(*evaluated.scene().objects[0].shape);
  EXPECT_EQ(tube.smallRadius(), 0.75);
  EXPECT_EQ(tube.thickness(), 0.15);
}

TEST(TaperedTubeStatement, ThicknessOutOfRangeIsAnErrorAtIt) {
  const auto tooThick = errorOf("taperedTube .5 .6");
  EXPECT_EQ(tooThick.line, 1u);
  EXPECT_EQ(tooThick.column, 16u);
  EXPECT_NE(tooThick.message.find("thickness must lie strictly between 0 and the smaller of its radii"),
            std::string::npos) << tooThick.message;
  EXPECT_EQ(errorOf("taperedTube 1 0").column, 15u);
  const auto noRadius = errorOf("taperedTube 0 .1");
  EXPECT_EQ(noRadius.column, 13u);
  EXPECT_NE(noRadius.message.find("small radius of a taperedTube must be positive"), std::string::npos);
}

TEST(ExtrudeStatement, FindsThePointsThroughTheSearchPathAndReadsThemOnce) {
  testing_support::ScratchDirectory directory("hillray-extrude-test");
  fs::create_directories(directory.path() / "data");
  writeText(directory.path() / "data/u.pts", uStrip);
  EvaluationOptions options;
  options.searchDirectories.push_back(directory.path() / "data");
  const auto evaluated = run("extrude u.pts push translate 1 0 0 extrude u.pts pop", options);
  ASSERT_EQ(evaluated.scene().objects.size(), 2u);
  const Shape& first = *evaluated.scene().objects[0].shape;
  EXPECT_EQ(first.kind(), ShapeKind::extrude);
  EXPECT_EQ(&first, evaluated.scene().objects[1].shape.get());
  EXPECT_EQ(static_cast<const TriangleMesh&>(first).triangleCount(), 28u);
  EXPECT_TRUE(evaluated.evaluation.warnings.empty());
  // Recorded once among the files read (what `watch` watches).
  int recorded = 0;
  for (const fs::path& file : evaluated.evaluation.filesRead) recorded += file.filename() == "u.pts";
  EXPECT_EQ(recorded, 1);
  // Without the directory: not found, naming every place looked.
  const auto missing = errorOf("\n  extrude u.pts");
  EXPECT_EQ(missing.message, "extrude file `u.pts` not found");
  EXPECT_EQ(missing.line, 2u);
  EXPECT_EQ(missing.column, 11u);
  ASSERT_FALSE(missing.notes.empty());
  EXPECT_NE(missing.notes[0].find("looked for"), std::string::npos);
}

// The error reading `text` as a point file, formatted, or a test failure.
Diagnostic fileErrorOf(const std::string& text) {
  auto file = std::make_shared<SourceFile>();
  file->name = "p.pts";
  file->text = text;
  try {
    readExtrusion(file);
  } catch (const SourceError& error) {
    return error.diagnostic();
  }
  ADD_FAILURE() << "no error for: " << text;
  return {};
}

TEST(StripFile, ErrorsAreLocatedInTheFile) {
  const Diagnostic notCount = fileErrorOf("four\n0 0\n");
  EXPECT_EQ(notCount.message, "expected the number of points (a whole number), found 'four'");
  EXPECT_EQ(notCount.location.line, 1u);
  const Diagnostic short_ = fileErrorOf("4\n0 0\n1 0\n0 1\n");
  EXPECT_EQ(short_.message, "expected the x of point 4, the file ends");
  EXPECT_EQ(short_.location.line, 4u);
  EXPECT_EQ(short_.location.column, 4u);
  const Diagnostic badNumber = fileErrorOf("4\n0 0\n1 zero\n");
  EXPECT_EQ(badNumber.message, "expected a number, found 'zero' (the y of point 2)");
  EXPECT_EQ(badNumber.location.line, 3u);
  EXPECT_EQ(badNumber.location.column, 3u);
  EXPECT_NE(fileErrorOf("3\n0 0\n1 0\n0 1\n").message.find("an even number of points"), std::string::npos);
  const Diagnostic lying = fileErrorOf("1000000\n0 0\n");
  EXPECT_EQ(lying.message, "expected the x of point 2, the file ends");
  const Diagnostic tooMany = fileErrorOf("2000002\n0 0\n");
  EXPECT_NE(tooMany.message.find("above the limit of 2000000 points"), std::string::npos) << tooMany.message;
}

TEST(StripFile, AStripThatMakesNoSolidIsLocatedAtItsPoint) {
  // uStrip with the second waist's points swapped (lines 3): a bow tie at point 4.
  const Diagnostic swapped = fileErrorOf("8\n1 0  2 0\n2 2  1 1\n-1 1  -2 2\n-1 0  -2 0\n");
  EXPECT_EQ(swapped.location.line, 3u);
  EXPECT_EQ(swapped.location.column, 6u);
  EXPECT_NE(swapped.message.find("these points make no solid: segment 1 (points 1 to 4) crosses itself"),
            std::string::npos) << swapped.message;
  ASSERT_EQ(swapped.notes.size(), 3u);
  EXPECT_EQ(swapped.notes[0], "note: point 1 is at line 2, column 1");
}

TEST(StripFile, TextAfterTheLastPointIsAWarning) {
  auto file = std::make_shared<SourceFile>();
  file->name = "p.pts";
  file->text = std::string(uStrip) + "  9 9\n";
  const ExtrusionFile read = readExtrusion(file);
  ASSERT_EQ(read.warnings.size(), 1u);
  EXPECT_EQ(read.warnings[0].location.line, 6u);
  EXPECT_EQ(read.warnings[0].location.column, 3u);
  EXPECT_NE(read.warnings[0].message.find("text after the last point is ignored"), std::string::npos);
}

TEST(StripFile, AnErrorInTheFileNotesTheStatement) {
  testing_support::ScratchDirectory directory("hillray-extrude-test");
  writeText(directory.path() / "bad.pts", "4\n0 0\n");
  const fs::path scene = directory.path() / "scene.sdl";
  writeText(scene, "extrude bad.pts\n");
  try {
    const ast::Program program = parseFile(scene);
    evaluate(program);
    ADD_FAILURE() << "bad.pts read";
  } catch (const SourceError& error) {
    EXPECT_EQ(fs::path(error.diagnostic().location.file->name).filename(), "bad.pts");
    ASSERT_FALSE(error.diagnostic().notes.empty());
    EXPECT_NE(error.diagnostic().notes.back().find("the points were named at"), std::string::npos);
    EXPECT_NE(error.diagnostic().notes.back().find("scene.sdl:1:9"), std::string::npos);
  }
}

}  // namespace
}  // namespace hillray
