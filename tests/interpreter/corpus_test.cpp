// The real-world corpus (../shared/corpus/hill): every scene and mesh file loads into the
// scene graph with a known outcome, or fails with the located error it must give.
#include "grammar/parser.hpp"
#include "interpreter/interpreter.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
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
    // `taperedTube` (line 171) is no statement of Hill's or hillray's; the file's other problem,
    // the absent neat.bmp, is checked separately below.
    {"room2.dat", {std::nullopt, "room2.dat:171:3", "unknown statement `taperedTube`"}},
    {"stacked_cubes.dat", {std::nullopt, "stacked_cubes.dat:176:2", "unknown statement `extrude`"}},
    {"stacked_cubes2.dat", {std::nullopt, "stacked_cubes2.dat:206:2", "unknown statement `extrude`"}},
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
    try {
      const ast::Program program = parseFile(entry.path());
      const Evaluation evaluation = evaluate(program, corpusOptions());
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

TEST(CorpusTest, Room2IsMissingItsPixmap) {
  // Without the unknown `taperedTube` lines, room2.dat's first problem in execution order is
  // the absent neat.bmp of its line 3.
  if (!corpusPresent()) GTEST_SKIP() << "../shared/corpus/hill is absent: the corpus tests run in CI";
  std::ifstream in(corpus / "scenes/room2.dat", std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  std::string withoutTubes;
  std::string line;
  while (std::getline(text, line)) {
    if (line.find("taperedTube") == std::string::npos) withoutTubes += line + "\n";
  }
  const ast::Program program = parseText(withoutTubes, (corpus / "scenes/room2.dat").string());
  try {
    evaluate(program);
    ADD_FAILURE() << "room2.dat loads although neat.bmp is absent";
  } catch (const SourceError& error) {
    EXPECT_EQ(located(error.diagnostic()), "room2.dat:3:14") << error.what();
    EXPECT_NE(error.diagnostic().message.find("pixmap file `neat.bmp` not found"), std::string::npos)
        << error.what();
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
