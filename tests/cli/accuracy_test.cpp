// `hillray accuracy`: the files it writes, that supersampling lowers the error, and that the
// filtered jitter rows are measured against a reference with their own filter.
#include "tests/cli/accuracy_csv.hpp"
#include "tests/support/command_runner.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace hillray {
namespace {

namespace fs = std::filesystem;

using testing_support::CommandResult;
using testing_support::readFile;
using testing_support::runHillray;
using testing_support::writeFile;

struct CsvRows {
  std::map<std::string, double> rmse;  // "method setting" -> RMSE
  std::map<std::string, double> samples;
  std::map<std::string, double> seconds;
  std::map<std::string, std::string> dial;  // "method setting" -> its dial
  std::vector<std::string> order;           // the keys in the file's order
  int rows = 0;
};

// Reads DIR/accuracy.csv, checking its header and that each method and setting has one row.
CsvRows readCsv(const fs::path& path) {
  CsvRows result;
  const cli_test::AccuracyCsv csv = cli_test::readAccuracyCsv(path);
  EXPECT_EQ(csv.header.rfind(
                "dial,method,setting,samples_per_pixel,seconds,rmse,psnr,max_error,share_off", 0),
            0u)
      << csv.header;
  for (const std::vector<std::string>& fields : csv.rows) {
    ++result.rows;
    const std::string key = fields[1] + " " + fields[2];
    EXPECT_EQ(result.rmse.count(key), 0u) << "one row per method and setting: " << key;
    result.dial[key] = fields[0];
    result.order.push_back(key);
    result.samples[key] = fields[3].empty() ? 0.0 : std::stod(fields[3]);
    result.seconds[key] = std::stod(fields[4]);
    result.rmse[key] = std::stod(fields[5]);
  }
  return result;
}

// Runs `hillray accuracy` on a small scene of silhouettes in a fresh directory (removed by the
// destructor) and keeps what it wrote: out/accuracy.*, and its stdout and stderr.
struct AccuracyRun {
  explicit AccuracyRun(const std::string& name) : scratch("hillray-accuracy-" + name) {
    // A cube and a sphere against the black background: silhouettes everywhere.
    writeFile(directory / "edges.sdl",
              "camera { eye 0 0 6 look 0 0 0 }\n"
              "light 4 5 6 1 1 1\n"
              "push translate -1.5 0 0 cube pop\n"
              "push translate 1.5 0 0 sphere pop\n");
    result = runHillray(
        "accuracy edges.sdl -o out --width 24 --height 18 --runs 1 "
        "--reference-samples 8 --time-budget 10 --no-povray",
        testing_support::CommandOptions(directory));
  }
  bool succeeded() const { return result.status == 0; }
  std::string file(const std::string& name) const { return readFile(directory / name); }

  testing_support::ScratchDirectory scratch;
  const fs::path directory = scratch.path();
  CommandResult result;
};

TEST(AccuracyCommand, WritesTableWhereSupersamplingLowersTheError) {
  const AccuracyRun run("table");
  const fs::path& directory = run.directory;
  ASSERT_TRUE(run.succeeded()) << run.result.err;

  const CsvRows csv = readCsv(directory / "out/accuracy.csv");
  std::map<std::string, double> rmse = csv.rmse;  // operator[]: a copy
  std::map<std::string, double> samples = csv.samples;
  const int rows = csv.rows;
  ASSERT_EQ(rmse.count("none -"), 1u);
  for (const char* grid : {"grid n=2", "grid n=3", "grid n=4"}) ASSERT_EQ(rmse.count(grid), 1u);
  EXPECT_GE(rows, 4);
  EXPECT_DOUBLE_EQ(samples["none -"], 1.0);
  EXPECT_DOUBLE_EQ(samples["grid n=4"], 16.0);
  EXPECT_GT(rmse["none -"], 0.0);
  EXPECT_LT(rmse["grid n=2"], rmse["none -"]);
  EXPECT_LT(rmse["grid n=4"], rmse["grid n=2"]);

  const std::string md = run.file("out/accuracy.md");
  EXPECT_NE(md.find("| method | setting |"), std::string::npos) << md;
  EXPECT_NE(md.find("| grid | n=4 |"), std::string::npos) << md;
  EXPECT_NE(md.find("## Best settings"), std::string::npos) << md;
  // The plot is there, or accuracy.md says why not.
  EXPECT_TRUE(fs::exists(directory / "out/accuracy.png") ||
              md.find("The plot (accuracy.png) was not made") != std::string::npos);
  const std::string out = run.result.out;
  EXPECT_NE(out.find("target RMSE"), std::string::npos) << out;
  EXPECT_NE(out.find("time budget"), std::string::npos) << out;
  // No temporary files are left behind.
  for (const auto& entry : fs::directory_iterator(directory / "out")) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

// jitter with the tent, gaussian and mitchell filters: each filter's rows are measured against
// a reference rendered with that filter, so they measure sampling error and converge with n.
// Against the box reference they would not: a wider filter's image stays blurrier than it
// (here about 4-5 steps RMSE at n=4, twice box jitter's), however many samples it takes.
TEST(AccuracyCommand, FilteredRowsAreMeasuredAgainstTheirOwnFiltersReference) {
  const AccuracyRun run("filters");
  ASSERT_TRUE(run.succeeded()) << run.result.err;
  const CsvRows csv = readCsv(run.directory / "out/accuracy.csv");
  ASSERT_EQ(csv.rmse.count("jitter n=4"), 1u);
  const double boxJitter4 = csv.rmse.at("jitter n=4");
  for (const std::string filter : {"tent", "gaussian", "mitchell"}) {
    SCOPED_TRACE(filter);
    for (const char* n : {"n=2", "n=3", "n=4"}) {
      const std::string key = std::string("jitter ") + n + " " + filter;
      ASSERT_EQ(csv.rmse.count(key), 1u) << key;
      EXPECT_TRUE(std::isfinite(csv.rmse.at(key))) << key;
      EXPECT_GT(csv.rmse.at(key), 0.0) << key;
    }
    const double rmse2 = csv.rmse.at("jitter n=2 " + filter);
    const double rmse4 = csv.rmse.at("jitter n=4 " + filter);
    // Converges towards its reference: jitter's error falls about as n^-1.5 (0.35 from 2 to 4).
    EXPECT_LT(rmse4, 0.6 * rmse2);
    // Spreading the same samples over a wider support lowers the noise: no worse than box.
    EXPECT_LE(rmse4, boxJitter4);
  }

  // Each filter is its own curve in the plot.
  const std::string data = run.file("out/accuracy-plot.dat");
  const std::string script = run.file("out/accuracy.gp");
  for (const char* curve : {"jitter+tent", "jitter+gaussian", "jitter+mitchell"}) {
    EXPECT_NE(data.find(std::string("# ") + curve + "\n"), std::string::npos) << data;
    EXPECT_NE(script.find(std::string("title \"") + curve + "\""), std::string::npos) << script;
  }

  // accuracy.md says which reference the filtered rows are measured against.
  const std::string md = run.file("out/accuracy.md");
  EXPECT_NE(md.find("| jitter | n=3 tent |"), std::string::npos) << md;
  EXPECT_NE(md.find("measured against a reference rendered with that same filter"),
            std::string::npos)
      << md;

  // The time budget's pick (the most accurate row, all are within 10 s) is the best row against
  // the box reference, though here a filtered row (jitter n=4 gaussian, against its own
  // reference) has a lower RMSE still.
  std::string bestKey;
  for (const auto& [key, rmse] : csv.rmse) {
    const bool filtered = key.find(" tent") != std::string::npos ||
                          key.find(" gaussian") != std::string::npos ||
                          key.find(" mitchell") != std::string::npos;
    if (!filtered && (bestKey.empty() || rmse < csv.rmse.at(bestKey))) bestKey = key;
  }
  const std::string out = run.result.out;
  EXPECT_NE(out.find("Best settings consider only the rows measured against the box-filtered "
                     "reference"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("time budget 10.0000 s: " + bestKey + " ("), std::string::npos)
      << bestKey << "\n" << out;
  EXPECT_NE(md.find("Best settings consider only"), std::string::npos) << md;
}

}  // namespace
}  // namespace hillray
