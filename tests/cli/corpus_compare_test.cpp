// The corpus file that extrudes a course point file, rendered by `hillray compare` (hillray
// and POV-Ray, through the export) as a user runs it, with -I for the published hlArch.dat.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

TEST(CorpusCompare, StackedCubes2AgreesWithPovRay) {
  const fs::path corpus = fs::path(HILLRAY_SHARED_DIR) / "corpus/hill";
  if (!fs::is_directory(corpus / "scenes")) GTEST_SKIP() << "../shared/corpus/hill is absent";
  if (std::system("command -v povray >/dev/null 2>&1") != 0) GTEST_SKIP() << "povray is not installed";
  const fs::path work = fs::temp_directory_path() / ("hillray-corpus-compare-" + std::to_string(getpid()));
  fs::create_directories(work);
  const std::string command = "cd '" + work.string() + "' && '" HILLRAY_BINARY "' compare '" +
                              (corpus / "scenes/stacked_cubes2.dat").string() + "' -I '" +
                              (corpus / "data").string() +
                              "' --width 160 --height 120 --diff d.png >out.txt 2>err.txt";
  const int raw = std::system(command.c_str());
  std::ifstream in(work / "out.txt");
  std::stringstream out;
  out << in.rdbuf();
  fs::remove_all(work);
  ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << out.str();
  const std::string text = out.str();
  const std::size_t at = text.find("exact match: ");
  ASSERT_NE(at, std::string::npos) << text;
  EXPECT_GE(std::stod(text.substr(at + 13)), 99.9) << text;
}

}  // namespace
