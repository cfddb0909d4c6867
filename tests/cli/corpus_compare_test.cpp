// Each corpus file that renders, rendered by `hillray compare` (hillray and POV-Ray, through
// the export) as a user runs it, small so that CI stays fast: stacked_cubes2.dat with -I for
// the published hlArch.dat it extrudes, and room2.dat with -I for stand-ins of its two
// unpublished bitmaps (tests/support/stand_in_pictures.hpp). The other scenes' outcomes are
// tests/interpreter/corpus_test.cpp's.
#include "tests/support/command_runner.hpp"
#include "tests/support/scratch_directory.hpp"
#include "tests/support/stand_in_pictures.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace hillray {
namespace {

namespace fs = std::filesystem;

const fs::path corpus = fs::path(HILLRAY_SHARED_DIR) / "corpus/hill";

// What the CI checks, at the size it renders: the golden tests' 99.9 % (measured: 100 % and
// 99.99 %, docs/povray.md).
constexpr double requiredMatchPercent = 99.9;

// Runs `hillray compare SCENE -I DATA --width 160 --height 120` in `work` and returns the share
// of equal channel values it prints; a failed run or a report without it fails the test.
double compareShare(const fs::path& work, const fs::path& scene, const fs::path& data) {
  const testing_support::CommandResult run = testing_support::runHillray(
      "compare '" + scene.string() + "' -I '" + data.string() + "' --width 160 --height 120 --diff d.png",
      testing_support::CommandOptions(work));
  const std::string& out = run.out;
  EXPECT_EQ(run.status, 0) << out << run.err;
  const std::size_t at = out.find("exact match: ");
  EXPECT_NE(at, std::string::npos) << out;
  return at == std::string::npos ? -1.0 : std::stod(out.substr(at + 13));
}

class CorpusCompare : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::is_directory(corpus / "scenes")) GTEST_SKIP() << "../shared/corpus/hill is absent";
    if (!testing_support::programInstalled("povray")) GTEST_SKIP() << "povray is not installed";
  }
  testing_support::ScratchDirectory work_{"hillray-corpus-compare"};
};

TEST_F(CorpusCompare, StackedCubes2AgreesWithPovRay) {
  EXPECT_GE(compareShare(work_.path(), corpus / "scenes/stacked_cubes2.dat", corpus / "data"),
            requiredMatchPercent);
}

TEST_F(CorpusCompare, Room2WithStandInPicturesAgreesWithPovRay) {
  // Its wood tubes, marble octo and base and checkered wall are in the layered recipe (the
  // file's first material has the coloured `specular 1 0 0`); its pictures on a square and
  // two cubes; its three tapered tubes.
  const fs::path pictures = work_.path() / "pictures";
  fs::create_directories(pictures);
  testing_support::writeRoom2StandIns(pictures);
  EXPECT_GE(compareShare(work_.path(), corpus / "scenes/room2.dat", pictures),
            requiredMatchPercent);
}

}  // namespace
}  // namespace hillray
