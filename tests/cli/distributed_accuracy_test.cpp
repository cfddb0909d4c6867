// `hillray accuracy` under mpirun: three ranks share the renders, and every output is the
// single process's but for the times (and for the picks that go by time: the fastest setting
// within the target error). Skipped, saying so, only in a build without MPI.
#include "cluster/mpi_world.hpp"
#include "tests/support/command_runner.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace hillray {
namespace {

namespace fs = std::filesystem;

using testing_support::CommandResult;
using testing_support::readFile;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) result.push_back(line);
  return result;
}

// The text with what depends on time masked: a table's `seconds` column (column `column`,
// cells split at `separator`), every "N s", and the lines that pick by time.
std::string withoutTimes(const std::string& text, char separator, size_t column) {
  static const std::regex seconds("[0-9][0-9.e+-]* s\\b");
  std::string result;
  for (const std::string& line : lines(text)) {
    if (line.find("target RMSE") != std::string::npos) continue;  // the fastest within it: by time
    std::vector<std::string> cells;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, separator);) cells.push_back(cell);
    std::string masked;
    for (size_t i = 0; i < cells.size(); ++i) {
      masked += (i ? std::string(1, separator) : "") + (i == column && cells.size() > column + 2 ? "#" : cells[i]);
    }
    result += std::regex_replace(masked, seconds, "# s") + "\n";
  }
  return result;
}

class DistributedAccuracyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!cluster::builtWithMpi()) GTEST_SKIP() << "this build has no MPI (HILLRAY_MPI, docs/cluster.md)";
    // Mirrors and glass, so the tracer dials are live as well as antialiasing.
    testing_support::writeFile(directory_.path() / "scene.sdl",
                               "camera { eye 0 1 6 look 0 0 0 }\nlight 4 5 6 1 1 1\n"
                               "reflectivity .6 push translate -1.2 0 0 sphere pop\n"
                               "reflectivity 0 transparency .4 speedOfLight .7 push translate 1.2 0 0 cube pop\n"
                               "transparency 0 push translate 0 -1 0 scale 4 .1 4 cube pop\n");
  }

  // `hillray accuracy` writing to folder `out`, started by `launcher` (mpirun, or nothing).
  CommandResult run(const std::string& launcher, const std::string& out) {
    testing_support::CommandOptions options(directory_.path());
    options.stdinFromNull = true;
    return testing_support::runCommand(launcher + testing_support::hillrayCommand() + "accuracy scene.sdl -o " + out +
                                           " --dial aa,depth,cutoff,thresholds --width 40 --height 30 --runs 2"
                                           " --reference-samples 4 --time-budget 1000 --no-povray",
                                       options);
  }

  fs::path path(const std::string& name) const { return directory_.path() / name; }

  testing_support::ScratchDirectory directory_{"hillray-distributed-accuracy-test"};
};

TEST_F(DistributedAccuracyTest, ThreeRanksWriteTheSingleProcessResultsButForTheTimes) {
  const CommandResult single = run("", "single");
  ASSERT_EQ(single.status, 0) << single.err;
  const CommandResult shared = run("mpirun --oversubscribe --allow-run-as-root -np 3 ", "shared");
  ASSERT_EQ(shared.status, 0) << shared.err;
  const std::string err = shared.err;
  EXPECT_NE(err.find("renders shared between 3 ranks"), std::string::npos) << err;
  // Every rank rendered some (the renders are dealt on request; each takes a while here).
  for (const std::string rank : {"(rank 0, ", "(rank 1, ", "(rank 2, "}) {
    EXPECT_NE(err.find(rank), std::string::npos) << rank << "\n" << err;
  }

  // accuracy.csv: dial, method, setting, samples_per_pixel, seconds, rmse, ...
  const std::string csv = readFile(path("single/accuracy.csv"));
  ASSERT_GT(lines(csv).size(), 20u) << csv;
  EXPECT_EQ(withoutTimes(readFile(path("shared/accuracy.csv")), ',', 4), withoutTimes(csv, ',', 4));
  // accuracy.md's tables: | method | setting | samples/pixel | seconds | ...
  EXPECT_EQ(withoutTimes(readFile(path("shared/accuracy.md")), '|', 4),
            withoutTimes(readFile(path("single/accuracy.md")), '|', 4));
  EXPECT_EQ(readFile(path("shared/accuracy-plot.dat")).size() > 0, readFile(path("single/accuracy-plot.dat")).size() > 0);
  EXPECT_EQ(readFile(path("shared/accuracy.gp")), readFile(path("single/accuracy.gp")));
  // The summary on stdout: its seconds are the numbers of 4 decimals (spp and PSNR have 2,
  // RMSE 3), and the picks' times are "N s".
  const auto summary = [&](const std::string& stdoutText) {
    static const std::regex fourDecimals("\\b[0-9]+\\.[0-9]{4}\\b");
    static const std::regex seconds("[0-9][0-9.e+-]* s\\b");
    std::string text;
    for (const std::string& line : lines(stdoutText)) {
      if (line.find("target RMSE") != std::string::npos) continue;
      text += std::regex_replace(std::regex_replace(line, seconds, "# s"), fourDecimals, "#") + "\n";
    }
    return std::regex_replace(text, std::regex("wrote (single|shared)/"), "wrote DIR/");
  };
  EXPECT_EQ(summary(shared.out), summary(single.out));
  EXPECT_NE(shared.out.find("time budget"), std::string::npos);
  // The error maps are the same images: the renders were the same.
  int maps = 0;
  for (const auto& entry : fs::directory_iterator(path("single/maps"))) {
    SCOPED_TRACE(entry.path().filename().string());
    EXPECT_EQ(readFile(path("shared/maps") / entry.path().filename()), readFile(entry.path()));
    ++maps;
  }
  EXPECT_GT(maps, 10);
}

}  // namespace
}  // namespace hillray
