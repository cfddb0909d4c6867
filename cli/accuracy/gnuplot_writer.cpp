#include "cli/accuracy/gnuplot_writer.hpp"

#include "cli/accuracy/number_text.hpp"
#include "platform/process.hpp"
#include "platform/temporary_directory.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <system_error>

namespace hillray::cli::accuracy {
namespace {

namespace fs = std::filesystem;

// The plot's curve for the row: its method, with its filter when not box ("jitter+tent").
std::string curveName(const Row& row) {
  return row.filter == "box" ? row.method : row.method + "+" + row.filter;
}

}  // namespace

std::string plotData(const std::vector<Row>& rows, std::vector<std::string>& curves) {
  std::string text;
  for (const Row& row : rows) {
    if (std::find(curves.begin(), curves.end(), curveName(row)) == curves.end()) {
      curves.push_back(curveName(row));
    }
  }
  for (const std::string& curve : curves) {
    text += "# " + curve + "\n";
    // In order of time, so each curve's line runs left to right.
    std::vector<const Row*> points;
    for (const Row& row : rows) {
      if (curveName(row) == curve) points.push_back(&row);
    }
    std::stable_sort(points.begin(), points.end(),
                     [](const Row* a, const Row* b) { return a->seconds < b->seconds; });
    for (const Row* row : points) {
      // A perfect row has no place on a log axis; gnuplot skips non-positive values. The label
      // is the setting without the filter (the curve names it): "a=0.1,r=4", "n=3".
      std::string label = row->filter == "box" ? row->setting
                                               : row->setting.substr(0, row->setting.find(' '));
      std::replace(label.begin(), label.end(), ' ', ',');
      text += number(row->seconds, 6) + " " + number(row->error.all.rmse, 4) + " \"" +
              (label == "-" ? "" : label) + "\"\n";
    }
    text += "\n\n";
  }
  return text;
}

std::string plotScript(const std::vector<std::string>& curves, const std::string& title) {
  std::string script =
      "# Written by hillray accuracy: run `gnuplot accuracy.gp` in this directory.\n"
      "set terminal pngcairo size 1100,750 font \"sans,10\"\n"
      "set output \"accuracy.png.tmp\"\n"
      "set title \"" + title + "\"\n"
      "set logscale xy\n"
      "set xlabel \"seconds (median)\"\n"
      "set ylabel \"RMSE against the reference (8-bit steps; dotted: their filter's)\"\n"
      "set grid\n"
      "set key outside right top\n"
      "set offsets graph 0.05, graph 0.15, graph 0.05, graph 0.05\n"
      "plot ";
  // Distinct colours and point shapes for up to twelve curves; POV-Ray's own rows dashed,
  // the filtered rows (measured against references of their own) dotted.
  static const char* const colours[] = {"#000000", "#0072b2", "#e69f00", "#009e73",
                                        "#cc79a7", "#d55e00", "#56b4e9", "#f0e442",
                                        "#8c564b", "#7f7f7f", "#17becf", "#bcbd22"};
  constexpr size_t kStyles = std::size(colours);
  for (size_t i = 0; i < curves.size(); ++i) {
    if (i > 0) script += ", \\\n     ";
    const bool povray = curves[i].rfind("povray", 0) == 0;
    const bool filtered = curves[i].find('+') != std::string::npos;
    script += "\"accuracy-plot.dat\" index " + std::to_string(i) +
              " using 1:2 with linespoints lw 2 pt " +
              std::to_string(4 + static_cast<int>(i % kStyles)) + " ps 1.2 lc rgb \"" +
              colours[i % kStyles] + "\"" + (povray ? " dt 2" : filtered ? " dt 3" : "") +
              " title \"" + curves[i] + "\"";
    script += ", \"\" index " + std::to_string(i) +
              " using 1:2:3 with labels offset char 0.6,0.6 left font \",8\" notitle";
  }
  return script + "\n";
}

std::string runGnuplot(const fs::path& directory) {
  const std::optional<fs::path> gnuplot = platform::findExecutable("gnuplot");
  if (!gnuplot) return "gnuplot is not installed (scripts/install-deps adds gnuplot-nox)";
  const platform::TemporaryDirectory scratch(directory, ".hillray-gnuplot-");
  platform::ProcessSpec run;
  run.executable = *gnuplot;
  run.arguments = {"gnuplot", "accuracy.gp"};
  run.workingDirectory = directory;
  run.outputFile = scratch.path() / "gnuplot.log";
  platform::ProcessExit ended;
  try {
    ended = platform::runProcess(run);
  } catch (const std::runtime_error& error) {
    return std::string("gnuplot could not be run: ") + error.what();
  }
  std::ifstream in(run.outputFile);
  std::string output((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path made = directory / "accuracy.png.tmp";
  std::error_code error;
  if (!ended.succeeded() || !fs::exists(made)) {
    fs::remove(made, error);
    while (!output.empty() && output.back() == '\n') output.pop_back();
    return "gnuplot failed" + (output.empty() ? std::string() : ": " + output);
  }
  fs::rename(made, directory / "accuracy.png", error);
  if (error) {
    fs::remove(made, error);
    return "cannot rename gnuplot's accuracy.png.tmp onto accuracy.png: " + error.message();
  }
  return "";
}

}  // namespace hillray::cli::accuracy
