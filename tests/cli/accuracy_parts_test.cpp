// The parts of `hillray accuracy` (cli/accuracy/): the trial catalogue, the best settings and
// the CSV, Markdown and gnuplot writers, each on rows made up here. accuracy_test.cpp runs the
// whole command.
#include "cli/accuracy/csv_writer.hpp"
#include "cli/accuracy/gnuplot_writer.hpp"
#include "cli/accuracy/markdown_writer.hpp"
#include "cli/accuracy/summary.hpp"
#include "cli/accuracy/trials.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hillray::cli::accuracy {
namespace {

Row row(std::string method, std::string setting, std::string filter, double samples,
        double seconds, double rmse) {
  Row result{std::move(method), std::move(setting), std::move(filter), samples, seconds, {}};
  result.error.all = {100, rmse, rmse > 0 ? 40.0 : std::numeric_limits<double>::infinity(),
                      2 * rmse, 0.125};
  result.error.edges = {10, 2 * rmse, 30.0, 4 * rmse, 0.5};
  return result;
}

TEST(AccuracyTrials, EachTrialIsNamedByItsMethodOnceWithItsFilter) {
  const std::vector<Trial> list = trials();
  ASSERT_FALSE(list.empty());
  EXPECT_EQ(list.front().method, "none");
  EXPECT_EQ(list.front().setting, "-");
  std::set<std::string> names;
  for (const Trial& trial : list) {
    SCOPED_TRACE(trial.method + " " + trial.setting);
    EXPECT_TRUE(names.insert(trial.method + " " + trial.setting).second) << "listed twice";
    EXPECT_EQ(parseAntialiasingMethod(trial.method), trial.antialiasing.method);
    if (trial.antialiasing.filter != ReconstructionFilter{}) {
      EXPECT_EQ(trial.method, "jitter");
      EXPECT_NE(trial.setting.find(" " + filterText(trial.antialiasing.filter)), std::string::npos);
    }
  }
  for (const FilterKind filter : kFilters) {
    const std::string_view name = filterKindInfo(filter).name;
    EXPECT_EQ(names.count("jitter n=3 " + std::string(name)), 1u) << name;
  }
}

TEST(AccuracyTrials, TheReferenceHasASeedOfItsOwnAndTheRowsFilter) {
  const Trial reference = referenceTrial(16);
  EXPECT_EQ(reference.method, "jitter");
  EXPECT_EQ(reference.setting, "n=16");
  EXPECT_EQ(reference.antialiasing.samplesPerAxis, 16);
  for (const Trial& trial : trials()) {
    EXPECT_NE(trial.antialiasing.seed, reference.antialiasing.seed) << trial.method;
  }
  const Trial tent = referenceTrial(8, defaultFilter(FilterKind::tent));
  EXPECT_EQ(tent.setting, "n=8 tent");
  EXPECT_EQ(tent.antialiasing.filter, defaultFilter(FilterKind::tent));
  EXPECT_EQ(referenceTrial(8, {FilterKind::mitchell, 1.25}).setting, "n=8 mitchell:1.25");
  EXPECT_EQ(tent.antialiasing.seed, reference.antialiasing.seed);
}

TEST(AccuracyTrials, PovrayRunsMatchHillraysPovMethods) {
  const std::vector<PovrayTrial> povray = povrayTrials();
  std::vector<std::string> hillrays;
  for (const Trial& trial : trials()) {
    if (trial.method == "pov1" || trial.method == "pov2") {
      hillrays.push_back(trial.method.substr(3) + " " + trial.setting);
    }
  }
  ASSERT_EQ(povray.size(), hillrays.size());
  for (size_t i = 0; i < povray.size(); ++i) {
    EXPECT_EQ(povray[i].method.substr(0, 9), "povray-am");
    EXPECT_EQ(povray[i].method.substr(9) + " " + povray[i].setting, hillrays[i]);
  }
  EXPECT_EQ(povray.front().options,
            (std::vector<std::string>{"+A0.3", "+AM1", "+R3", "-J"}));
  EXPECT_EQ(povray.back().options, (std::vector<std::string>{"+A0.1", "+AM2", "+R4", "-J"}));
}

TEST(AccuracyBestSettings, ChooseOnlyAmongRowsAgainstTheBoxReference) {
  const std::vector<Row> rows = {
      row("none", "-", "box", 1, 0.001, 9.0),
      row("grid", "n=4", "box", 16, 0.020, 0.8),
      row("jitter", "n=3", "box", 9, 0.010, 0.9),
      row("jitter", "n=2 tent", "tent", 4, 0.005, 0.1),  // faster and better, but its own reference
  };
  AccuracyOptions options;
  options.targetRmse = 1.0;
  options.timeBudget = 0.015;
  EXPECT_EQ(bestSettings(rows, options),
            (std::vector<std::string>{"target RMSE 1.000: jitter n=3 (RMSE 0.900, 0.0100 s)",
                                      "time budget 0.0150 s: jitter n=3 (RMSE 0.900, 0.0100 s)"}));
  options.targetRmse = 0.5;
  options.timeBudget = 0.0001;
  EXPECT_EQ(bestSettings(rows, options),
            (std::vector<std::string>{"target RMSE 0.500: no setting reaches it",
                                      "time budget 0.0001 s: no setting is that fast"}));
  options.timeBudget.reset();
  EXPECT_EQ(bestSettings(rows, options).size(), 1u);
  EXPECT_EQ(describeRow(rows[0]), "none");
  EXPECT_EQ(describeRow(rows[3]), "jitter n=2 tent");
}

TEST(AccuracyCsv, OneLinePerRowWithUnknownSamplesEmptyAndInfinitePsnr) {
  const std::string csv =
      csvText({row("none", "-", "box", 1, 0.25, 3.5),
               row("povray-am1", "a=0.3 r=3", "box", 0, 1.5, 0)});
  EXPECT_EQ(csv,
            "dial,method,setting,samples_per_pixel,seconds,rmse,psnr,max_error,share_off,"
            "edge_rmse,edge_max_error,edge_share_off\n"
            "aa,none,-,1.000,0.250000,3.5000,40.00,7.00,0.12500,7.0000,14.00,0.50000\n"
            "aa,povray-am1,a=0.3 r=3,,1.500000,0.0000,inf,0.00,0.12500,0.0000,0.00,0.50000\n");
}

TEST(AccuracyGnuplot, OneCurvePerMethodAndFilterInOrderOfTime) {
  const std::vector<Row> rows = {
      row("none", "-", "box", 1, 0.5, 9.0),         row("grid", "n=3", "box", 9, 0.3, 2.0),
      row("grid", "n=2", "box", 4, 0.2, 3.0),       row("jitter", "n=3 tent", "tent", 9, 0.4, 1.5),
      row("povray-am1", "a=0.1 r=4", "box", 0, 2.0, 1.0),
  };
  std::vector<PlotCurve> curves;
  const std::string data = plotData(rows, curves);
  EXPECT_EQ(curves, (std::vector<PlotCurve>{
                        {"none", "aa"}, {"grid", "aa"}, {"jitter+tent", "aa"}, {"povray-am1", "aa"}}));
  EXPECT_EQ(data,
            "# none\n0.500000 9.0000 \"\"\n\n\n"
            "# grid\n0.200000 3.0000 \"n=2\"\n0.300000 2.0000 \"n=3\"\n\n\n"
            "# jitter+tent\n0.400000 1.5000 \"n=3\"\n\n\n"
            "# povray-am1\n2.000000 1.0000 \"a=0.1,r=4\"\n\n\n");
  const std::string script = plotScript(curves, "the title");
  EXPECT_NE(script.find("set output \"accuracy.png.tmp\"\n"), std::string::npos);
  EXPECT_NE(script.find("set title \"the title\"\n"), std::string::npos);
  EXPECT_NE(script.find("index 2 using 1:2 with linespoints lw 2 pt 6 ps 1.2 lc rgb \"#e69f00\" "
                        "dt 3 title \"jitter+tent\""),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("dt 2 title \"povray-am1\""), std::string::npos) << "POV-Ray dashed";
  EXPECT_EQ(script.find("multiplot"), std::string::npos) << "one dial, one plot";
}

// With several dials, one plot per dial: each dial's curves in its own panel.
TEST(AccuracyGnuplot, OnePlotPerDial) {
  std::vector<Row> rows = {row("none", "-", "box", 1, 0.5, 9.0), row("grid", "n=2", "box", 4, 0.2, 3.0),
                           row("depth", "1", "box", 1, 0.1, 4.0), row("depth", "2", "box", 1, 0.2, 1.0),
                           row("tessellation", "4", "box", 1, 0.1, 2.0)};
  rows[2].dial = rows[3].dial = "depth";
  rows[4].dial = "tessellation";
  std::vector<PlotCurve> curves;
  const std::string data = plotData(rows, curves);
  ASSERT_EQ(curves.size(), 4u);
  EXPECT_EQ(curves[2], (PlotCurve{"depth", "depth"}));
  EXPECT_NE(data.find("# depth\n0.100000 4.0000 \"1\"\n0.200000 1.0000 \"2\"\n"), std::string::npos)
      << data;
  const std::string script = plotScript(curves, "t");
  EXPECT_NE(script.find("set multiplot layout 2,2 title \"t\"\n"), std::string::npos) << script;
  const size_t aa = script.find("plot \"accuracy-plot.dat\" index 0 ");
  const size_t depth = script.find("set title \"dial depth\"\nplot \"accuracy-plot.dat\" index 2 ");
  const size_t tessellation =
      script.find("set title \"dial tessellation\"\nplot \"accuracy-plot.dat\" index 3 ");
  EXPECT_NE(aa, std::string::npos) << script;
  EXPECT_NE(depth, std::string::npos) << script;
  EXPECT_NE(tessellation, std::string::npos) << script;
  EXPECT_LT(aa, depth);
  EXPECT_LT(depth, tessellation);
  EXPECT_NE(script.find("unset multiplot\n"), std::string::npos);
}

TEST(AccuracyMarkdown, SaysHowItWasMeasuredAndWhyThePlotIsMissing) {
  AccuracyOptions options;
  options.input.scene = "scenes/edges.sdl";
  options.size = {24, 18};
  options.runs = 1;
  options.referenceSamples = 8;
  Measurements measurements;
  measurements.rows = {row("grid", "n=2", "box", 4, 0.002, 1.25),
                       row("povray-am2", "a=0.3 r=3", "box", 0, 0.5, 2.0)};
  measurements.notes = {"First note.", "Second note."};
  measurements.dials = {{Dial::aa, "", referenceTrial(8), 0.0421},
                        {Dial::tessellation, "the scene has no teapot", {}, 0}};
  const std::string md =
      markdownText(options, measurements, {"target RMSE 1.000: no setting reaches it"},
                   "gnuplot is not installed");
  EXPECT_EQ(md.rfind("# What accuracy costs: edges.sdl\n\nScene `scenes/edges.sdl` at 24x18. "
                     "Seconds: the median of 1 in-process render (threads: one per core).",
                     0),
            0u)
      << md;
  EXPECT_NE(md.find("## Dial aa: antialiasing: method and setting\n\nReference: jitter 8x8 samples "
                    "per pixel with a seed of its own, box filter (0.042 s).\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("## Dial tessellation: the teapot's quads per patch side\n\nSkipped: the scene "
                    "has no teapot.\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("; 10 pixels here)."), std::string::npos) << md;
  EXPECT_NE(md.find("| grid | n=2 | 4.00 | 0.0020 | 1.250 | 40.00 | 2.5 | 12.50 % | 2.500 | "
                    "5.0 | 50.00 % |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| povray-am2 | a=0.3 r=3 | ? |"), std::string::npos) << md;
  EXPECT_NE(md.find("\n\n## Notes\n\nFirst note.\n\nSecond note.\n\n## Best settings\n\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- target RMSE 1.000: no setting reaches it\n"), std::string::npos) << md;
  EXPECT_NE(md.find("The plot (accuracy.png) was not made: gnuplot is not installed. Its data "
                    "and script are accuracy-plot.dat and accuracy.gp.\n"),
            std::string::npos)
      << md;
  EXPECT_NE(markdownText(options, measurements, {}, "").find("![RMSE against time, log-log, one plot per dial](accuracy.png)"),
            std::string::npos);
}

}  // namespace
}  // namespace hillray::cli::accuracy
