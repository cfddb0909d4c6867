// Evaluation::filesRead: every file a scene read, each once, as `watch` and `--continue` need.
#include "grammar/parser.hpp"
#include "interpreter/interpreter.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace hillray {
namespace {

namespace fs = std::filesystem;

class FilesReadTest : public ::testing::Test {
 protected:
  void SetUp() override { fs::create_directories(directory_ / "parts"); }
  fs::path write(const std::string& name, const std::string& text) {
    return testing_support::writeFile(directory_ / name, text);
  }
  testing_support::ScratchDirectory scratch_{"hillray-files-read-test"};
  const fs::path directory_ = scratch_.path();
};

fs::path normal(const fs::path& path) { return fs::absolute(path).lexically_normal(); }

TEST_F(FilesReadTest, TheSceneThenEachIncludeMeshAndPixmapOnceInTheOrderMet) {
  write("parts/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  write("parts/look.sdl", "diffuse 0 1 0\n");
  write("parts/shapes.sdl", "include \"look.sdl\"\nmesh tri.obj\n");
  write("neat.bmp", std::string("P6\n1 1\n255\n") + "abc");  // a picture: makePixmap reads it
  const fs::path scene = write("scene.sdl",
                               "include \"parts/shapes.sdl\"\n"
                               "makePixmap 1 neat.bmp\n"
                               "include \"parts/look.sdl\"\n"   // again: listed once
                               "include \"parts/shapes.sdl\"\n"
                               "sphere\n");
  const ast::Program program = parseFile(scene);
  const Evaluation evaluation = evaluate(program);
  std::vector<fs::path> read;
  for (const fs::path& file : evaluation.filesRead) read.push_back(normal(file));
  const std::vector<fs::path> expected{normal(scene), normal(directory_ / "parts/shapes.sdl"),
                                       normal(directory_ / "parts/look.sdl"), normal(directory_ / "parts/tri.obj"),
                                       normal(directory_ / "neat.bmp")};
  EXPECT_EQ(read, expected);
}

TEST_F(FilesReadTest, AProgramFromTextReadsNoFile) {
  const ast::Program program = parseText("sphere\n", "not-a-file.sdl");
  EXPECT_TRUE(evaluate(program).filesRead.empty());
}

}  // namespace
}  // namespace hillray
