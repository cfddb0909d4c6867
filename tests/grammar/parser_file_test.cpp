// parseFile: reading scene files, and refusing ones no scene can be.
#include "grammar/parser.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace hillray {
namespace {

namespace fs = std::filesystem;

fs::path temporaryFile(const std::string& name) {
  return fs::temp_directory_path() / ("hillray-parser-file-" + std::to_string(::getpid()) + "-" + name);
}

TEST(ParserFileTest, ReadsCrlfFilesByteForByte) {
  const fs::path path = temporaryFile("crlf.sdl");
  std::ofstream(path, std::ios::binary) << "cube\r\nsphere\r\n";
  const ast::Program program = parseFile(path);
  EXPECT_EQ(program.statements.size(), 2u);
  EXPECT_EQ(program.files.at(0)->text, "cube\r\nsphere\r\n");
  fs::remove(path);
}

TEST(ParserFileTest, AHugeFileIsRefusedBeforeItIsRead) {
  // A sparse file: its size is all that matters, nothing is written to disk.
  const fs::path path = temporaryFile("huge.sdl");
  std::ofstream(path, std::ios::binary) << "cube\n";
  fs::resize_file(path, maxSceneFileBytes + 1);
  try {
    parseFile(path);
    ADD_FAILURE() << "a file over the limit was read";
  } catch (const SourceError& error) {
    EXPECT_NE(error.diagnostic().message.find("at most"), std::string::npos) << error.what();
  }
  fs::remove(path);
}

}  // namespace
}  // namespace hillray
