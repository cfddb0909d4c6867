// An evaluation's errors and warnings stay readable after it: each points into a file that the
// caller's program, the error (SourceError::file) or the Evaluation keeps alive. Found by the
// scene_check fuzzer (fuzz/regressions/scene_check/): an error inside an included file, and a
// mesh file's warning, pointed into files freed when evaluate() returned.

#include "grammar/parser.hpp"
#include "interpreter/interpreter.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <optional>

namespace hillray {
namespace {

namespace fs = std::filesystem;
using testing_support::ScratchDirectory;

void write(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// The error evaluating `text` (as a scene file in `directory`) throws, caught after evaluate()
// and the program are gone.
std::optional<SourceError> errorOf(const fs::path& directory, const std::string& text) {
  try {
    const ast::Program program = parseText(text, (directory / "scene.sdl").string());
    evaluate(program);
  } catch (const SourceError& error) {
    return error;
  }
  return std::nullopt;
}

TEST(DiagnosticLifetime, AnErrorInAnIncludedFileKeepsThatFile) {
  const ScratchDirectory directory;
  write(directory.path() / "broken.sdl", "sphere\ntranslate 1 2\n");
  write(directory.path() / "cycle.sdl", "cube\ninclude \"cycle.sdl\"\n");
  write(directory.path() / "nested.sdl", "include \"broken.sdl\"\n");
  write(directory.path() / "defs.sdl", "def bad { pop }\n");
  for (const auto& [scene, file, line] : {std::tuple{"include \"broken.sdl\"", "broken.sdl", 2u},
                                          std::tuple{"include \"cycle.sdl\"", "cycle.sdl", 2u},
                                          std::tuple{"include \"nested.sdl\"", "broken.sdl", 2u},
                                          // raised after the include has returned, by `use`
                                          std::tuple{"include \"defs.sdl\"\nuse bad", "defs.sdl", 1u}}) {
    const std::optional<SourceError> error = errorOf(directory.path(), scene);
    ASSERT_TRUE(error) << scene;
    const SourceLocation& where = error->diagnostic().location;
    ASSERT_NE(error->file(), nullptr) << scene;
    ASSERT_EQ(where.file, error->file().get()) << scene;
    EXPECT_EQ(fs::path(where.file->name).filename(), file) << scene;
    EXPECT_EQ(where.line, line) << scene;
    EXPECT_FALSE(where.file->lineText(where.line).empty()) << scene;
  }
}

TEST(DiagnosticLifetime, AnErrorInTheSceneItselfPointsIntoTheProgram) {
  const ScratchDirectory directory;
  const ast::Program program = parseText("sphere\npop\n", (directory.path() / "scene.sdl").string());
  try {
    evaluate(program);
    ADD_FAILURE() << "no error";
  } catch (const SourceError& error) {
    EXPECT_EQ(error.diagnostic().location.file, program.files.front().get());
    EXPECT_EQ(error.diagnostic().location.line, 2u);
  }
}

TEST(DiagnosticLifetime, AMeshFilesWarningKeepsThatFile) {
  const ScratchDirectory directory;
  write(directory.path() / "trailing.3vn", "3 1 1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2 0 0 0\nleft over\n");
  std::optional<Evaluation> evaluation;
  {
    const ast::Program program = parseText("mesh trailing.3vn", (directory.path() / "scene.sdl").string());
    evaluation = evaluate(program);
  }
  ASSERT_EQ(evaluation->warnings.size(), 1u);
  const SourceLocation& where = evaluation->warnings[0].location;
  const auto& kept = evaluation->dataFiles;
  EXPECT_TRUE(std::any_of(kept.begin(), kept.end(), [&](const auto& file) { return file.get() == where.file; }));
  ASSERT_NE(where.file, nullptr);
  EXPECT_EQ(where.line, 7u);
  EXPECT_EQ(where.file->lineText(where.line), "left over");
  EXPECT_NE(formatDiagnostic(evaluation->warnings[0]).find("left over\n^"), std::string::npos);
}

}  // namespace
}  // namespace hillray
