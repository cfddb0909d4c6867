// The real-world corpus (../shared/corpus/hill): every scene and mesh file loads into the
// scene graph with a known outcome, or fails with the located error it must give.
#include "grammar/parser.hpp"
#include "interpreter/interpreter.hpp"
#include "render/shapes/triangle_mesh.hpp"
#include "tests/support/files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string>

namespace hillray {
namespace {

namespace fs = std::filesystem;

const fs::path corpus = fs::path(HILLRAY_SHARED_DIR) / "corpus/hill";

struct Outcome {
  std::optional<size_t> objects;  // loads, with this many top-level objects
  std::string errorAt;            // or fails: "file:line:col" of the error
  std::string errorText;          // and a piece of its message
};

// What each file must give. A new file in the corpus without an entry fails the test below.
const std::map<std::string, Outcome> sceneOutcomes = {
    {"bookScene.dat", {19, "", ""}},
    {"myScene.dat", {7, "", ""}},
    {"scene1.txt", {8, "", ""}},
    // Its bitmaps neat.bmp and cool.bmp were never published.
    {"room2.dat", {std::nullopt, "room2.dat:3:14", "pixmap file `neat.bmp` not found"}},
    // hlArch2.dat was never published (only hlArch.dat, in data/).
    {"stacked_cubes.dat", {std::nullopt, "stacked_cubes.dat:176:10", "extrude file `hlArch2.dat` not found"}},
    {"stacked_cubes2.dat", {220, "", ""}},
    {"testscene2.dat", {std::nullopt, "testscene2.dat:8:8", "`texture` expects 1 number"}},
};

struct MeshOutcome {
  size_t triangles = 0;  // after fan triangulation, degenerate triangles dropped
                         // (column.3vn: 4800 vertices, 4770 quads, 2010 of 9540 triangles degenerate)
  std::string errorAt;
};

const std::map<std::string, MeshOutcome> meshOutcomes = {
    {"Dodeca.3vn", {36, ""}},     {"arch.3vn", {320, ""}},     {"base.3vn", {12, ""}},
    {"column.3vn", {7530, ""}},   {"dome1.3vn", {6090, ""}},   {"dome2.3vn", {5880, ""}},
    {"pillar.3vn", {1650, ""}},   {"sideArch.3vn", {202, ""}}, {"tetra.3vn", {4, ""}},
    {"house.3vn", {0, "house.3vn:11:22"}},
};

std::string located(const Diagnostic& d) {
  return (d.location.file ? fs::path(d.location.file->name).filename().string() : std::string()) +
         ":" + std::to_string(d.location.line) + ":" + std::to_string(d.location.column);
}

bool corpusPresent() { return fs::is_directory(corpus / "scenes"); }

// As a user runs the corpus: `-I data -I meshes`, and the default rule of which files a scene
// may read (interpreter/read_policy.hpp), which must let every corpus file be read.
EvaluationOptions corpusOptions() {
  EvaluationOptions options;
  options.searchDirectories = {corpus / "data", corpus / "meshes"};
  return options;
}

TEST(CorpusTest, EverySceneHasTheKnownOutcome) {
  if (!corpusPresent()) GTEST_SKIP() << "../shared/corpus/hill is absent: the corpus tests run in CI";
  size_t seen = 0;
  for (const auto& entry : fs::directory_iterator(corpus / "scenes")) {
    const std::string name = entry.path().filename().string();
    const auto expected = sceneOutcomes.find(name);
    ASSERT_NE(expected, sceneOutcomes.end()) << "no expected outcome for the new corpus file " << name;
    ++seen;
    std::optional<ast::Program> program;  // outlives the error, which points into its text
    try {
      program = parseFile(entry.path());
      const Evaluation evaluation = evaluate(*program, corpusOptions());
      ASSERT_TRUE(expected->second.objects) << name << " loads, but should fail at "
                                            << expected->second.errorAt;
      EXPECT_EQ(evaluation.scene.objects.size(), *expected->second.objects) << name;
    } catch (const SourceError& error) {
      ASSERT_FALSE(expected->second.objects) << name << " fails: " << error.what();
      EXPECT_EQ(located(error.diagnostic()), expected->second.errorAt) << error.what();
      EXPECT_NE(error.diagnostic().message.find(expected->second.errorText), std::string::npos)
          << error.what();
    }
  }
  EXPECT_EQ(seen, sceneOutcomes.size());
}

TEST(CorpusTest, BookSceneWarnsAboutExponentAndKeepsItsTeapot) {
  if (!corpusPresent()) GTEST_SKIP() << "../shared/corpus/hill is absent: the corpus tests run in CI";
  const ast::Program program = parseFile(corpus / "scenes/bookScene.dat");
  const Evaluation evaluation = evaluate(program);
  const auto counts = evaluation.scene.objectCountsByKind();
  EXPECT_EQ(counts.at("teapot"), 1);
  EXPECT_EQ(counts.at("sphere"), 10);  // one ball and the jack's 9
  ASSERT_FALSE(evaluation.warnings.empty());
  EXPECT_NE(evaluation.warnings[0].message.find("`exponent`"), std::string::npos);
}

TEST(CorpusTest, MySceneWarnsAboutItsUnpoppedPush) {
  if (!corpusPresent()) GTEST_SKIP() << "../shared/corpus/hill is absent: the corpus tests run in CI";
  const ast::Program program = parseFile(corpus / "scenes/myScene.dat");
  const Evaluation evaluation = evaluate(program);
  bool warned = false;
  for (const Diagnostic& warning : evaluation.warnings) {
    warned = warned || warning.message.find("never popped") != std::string::npos;
  }
  EXPECT_TRUE(warned);
}

TEST(CorpusTest, Room2MakesItsTaperedTubes) {
  // Without its two makePixmap lines (the bitmaps were never published), room2.dat loads,
  // with the three tapered tubes of its lines 171, 175 and 241.
  if (!corpusPresent()) GTEST_SKIP() << "../shared/corpus/hill is absent: the corpus tests run in CI";
  std::istringstream text(testing_support::readFile(corpus / "scenes/room2.dat"));
  std::string withoutPixmaps;
  std::string line;
  while (std::getline(text, line)) {
    withoutPixmaps += (line.find("makePixmap") == std::string::npos ? line : std::string()) + "\n";
  }
  const ast::Program program = parseText(withoutPixmaps, (corpus / "scenes/room2.dat").string());
  const Evaluation evaluation = evaluate(program);
  EXPECT_EQ(evaluation.scene.objectCountsByKind().at("taperedTube"), 3);
}

TEST(CorpusTest, StackedCubesNamesTheMissingArchAndWhereItLooked) {
  if (!corpusPresent()) GTEST_SKIP() << "../shared/corpus/hill is absent: the corpus tests run in CI";
  const ast::Program program = parseFile(corpus / "scenes/stacked_cubes.dat");
  EvaluationOptions options;
  options.searchDirectories.push_back(corpus / "data");
  try {
    evaluate(program, options);
    ADD_FAILURE() << "stacked_cubes.dat loads although hlArch2.dat was never published";
  } catch (const SourceError& error) {
    const std::vector<std::string>& notes = error.diagnostic().notes;
    ASSERT_GE(notes.size(), 2u) << error.what();
    EXPECT_EQ(notes[0], "note: looked for " + (corpus / "scenes/hlArch2.dat").string());
    EXPECT_EQ(notes[1], "note: looked for " + (corpus / "data/hlArch2.dat").string());
  }
}

TEST(CorpusTest, StackedCubes2ExtrudesItsArchTwice) {
  // archWall is used for the front and the back: two extrusions of the one hlArch.dat.
  if (!corpusPresent()) GTEST_SKIP() << "../shared/corpus/hill is absent: the corpus tests run in CI";
  const ast::Program program = parseFile(corpus / "scenes/stacked_cubes2.dat");
  EvaluationOptions options;
  options.searchDirectories.push_back(corpus / "data");
  const Evaluation evaluation = evaluate(program, options);
  EXPECT_EQ(evaluation.scene.objectCountsByKind().at("extrude"), 2);
  const Shape* first = nullptr;
  for (const SceneObject& object : evaluation.scene.objects) {
    if (object.shape->kind() != ShapeKind::extrude) continue;
    if (first == nullptr) first = object.shape.get();
    EXPECT_EQ(object.shape.get(), first) << "the file is read once";
  }
  // 17 segments of four quadrilaterals and two end faces: 70 rectangles, 140 triangles.
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(static_cast<const TriangleMesh*>(first)->triangleCount(), 140u);
  // Without -I it stops at the arch, naming the file.
  try {
    evaluate(program);
    ADD_FAILURE() << "stacked_cubes2.dat loads without -I data";
  } catch (const SourceError& error) {
    EXPECT_EQ(located(error.diagnostic()), "stacked_cubes2.dat:206:10") << error.what();
    EXPECT_NE(error.diagnostic().message.find("extrude file `hlArch.dat` not found"), std::string::npos);
  }
}

TEST(CorpusTest, EveryMeshHasTheKnownOutcome) {
  if (!corpusPresent()) GTEST_SKIP() << "../shared/corpus/hill is absent: the corpus tests run in CI";
  size_t seen = 0;
  for (const auto& entry : fs::directory_iterator(corpus / "meshes")) {
    const std::string name = entry.path().filename().string();
    const auto expected = meshOutcomes.find(name);
    ASSERT_NE(expected, meshOutcomes.end()) << "no expected outcome for the new corpus mesh " << name;
    ++seen;
    // Named bare, found through -I meshes, from a scene in scenes/.
    const std::string scene = "mesh \"" + name + "\"\n";
    try {
      const ast::Program program = parseText(scene, (corpus / "scenes" / "meshes.sdl").string());
      const Evaluation evaluation = evaluate(program, corpusOptions());
      ASSERT_TRUE(expected->second.errorAt.empty()) << name << " loads, but should fail";
      ASSERT_EQ(evaluation.scene.objects.size(), 1u);
      const auto& mesh = dynamic_cast<const TriangleMesh&>(*evaluation.scene.objects[0].shape);
      EXPECT_EQ(mesh.triangleCount(), expected->second.triangles) << name;
    } catch (const SourceError& error) {
      ASSERT_FALSE(expected->second.errorAt.empty()) << name << " fails: " << error.what();
      EXPECT_EQ(located(error.diagnostic()), expected->second.errorAt) << error.what();
      EXPECT_NE(std::string(error.what()).find("meshes.sdl:1:6"), std::string::npos)
          << "the error should say which statement named the mesh: " << error.what();
    }
  }
  EXPECT_EQ(seen, meshOutcomes.size());
}

}  // namespace
}  // namespace hillray
