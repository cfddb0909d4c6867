// parseFile: reading scene files, and refusing ones no scene can be.
#include "grammar/parser.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace hillray {
namespace {

namespace fs = std::filesystem;

TEST(ParserFileTest, ReadsCrlfFilesByteForByte) {
  const testing_support::ScratchDirectory directory("hillray-parser-file");
  const fs::path path = testing_support::writeFile(directory.path() / "crlf.sdl", "cube\r\nsphere\r\n");
  const ast::Program program = parseFile(path);
  EXPECT_EQ(program.statements.size(), 2u);
  EXPECT_EQ(program.files.at(0)->text, "cube\r\nsphere\r\n");
}

TEST(ParserFileTest, AHugeFileIsRefusedBeforeItIsRead) {
  // A sparse file: its size is all that matters, nothing is written to disk.
  const testing_support::ScratchDirectory directory("hillray-parser-file");
  const fs::path path = testing_support::writeFile(directory.path() / "huge.sdl", "cube\n");
  fs::resize_file(path, maxSceneFileBytes + 1);
  try {
    parseFile(path);
    ADD_FAILURE() << "a file over the limit was read";
  } catch (const SourceError& error) {
    EXPECT_NE(error.diagnostic().message.find("at most"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace hillray
