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

std::string plotData(const std::vector<Row>& rows, std::vector<PlotCurve>& curves) {
  std::string text;
  for (const Row& row : rows) {
    const PlotCurve curve{curveName(row), row.dial};
    if (std::find(curves.begin(), curves.end(), curve) == curves.end()) curves.push_back(curve);
  }
  for (const PlotCurve& curve : curves) {
    text += "# " + curve.name + "\n";
    // In order of time, so each curve's line runs left to right.
    std::vector<const Row*> points;
    for (const Row& row : rows) {
      if (curveName(row) == curve.name && row.dial == curve.dial) points.push_back(&row);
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

std::string plotScript(const std::vector<PlotCurve>& curves, const std::string& title) {
  std::vector<std::string> panels;  // the dials, in order of first appearance
  for (const PlotCurve& curve : curves) {
    if (std::find(panels.begin(), panels.end(), curve.dial) == panels.end()) {
      panels.push_back(curve.dial);
    }
  }
  const bool several = panels.size() > 1;
  const size_t columns = several ? 2 : 1;
  const size_t panelRows = std::max<size_t>(1, (panels.size() + columns - 1) / columns);
  std::string script =
      "# Written by hillray accuracy: run `gnuplot accuracy.gp` in this directory.\n"
      "set terminal pngcairo size " + std::to_string(several ? 1800 : 1100) + "," +
      std::to_string(several ? 640 * panelRows : 750) + " font \"sans,10\"\n"
      "set output \"accuracy.png.tmp\"\n";
  script += several ? "set multiplot layout " + std::to_string(panelRows) + "," +
                          std::to_string(columns) + " title \"" + title + "\"\n"
                    : "set title \"" + title + "\"\n";
  script +=
      "set logscale xy\n"
      "set xlabel \"seconds (median)\"\n"
      "set ylabel \"RMSE against the reference (8-bit steps; dotted: their filter's)\"\n"
      "set grid\n"
      "set key outside right top\n"
      "set offsets graph 0.05, graph 0.15, graph 0.05, graph 0.05\n";
  // Distinct colours and point shapes for up to twelve curves a panel; POV-Ray's own rows
  // dashed, the filtered rows (measured against references of their own) dotted.
  static const char* const colours[] = {"#000000", "#0072b2", "#e69f00", "#009e73",
                                        "#cc79a7", "#d55e00", "#56b4e9", "#f0e442",
                                        "#8c564b", "#7f7f7f", "#17becf", "#bcbd22"};
  constexpr size_t kStyles = std::size(colours);
  for (const std::string& panel : panels) {
    if (several) script += "set title \"dial " + panel + "\"\n";
    script += "plot ";
    size_t inPanel = 0;
    for (size_t i = 0; i < curves.size(); ++i) {
      if (curves[i].dial != panel) continue;
      if (inPanel > 0) script += ", \\\n     ";
      const std::string& name = curves[i].name;
      const bool povray = name.rfind("povray", 0) == 0;
      const bool filtered = name.find('+') != std::string::npos;
      const size_t style = inPanel % kStyles;
      script += "\"accuracy-plot.dat\" index " + std::to_string(i) +
                " using 1:2 with linespoints lw 2 pt " + std::to_string(4 + static_cast<int>(style)) +
                " ps 1.2 lc rgb \"" + colours[style] + "\"" +
                (povray ? " dt 2" : filtered ? " dt 3" : "") + " title \"" + name + "\"";
      script += ", \"\" index " + std::to_string(i) +
                " using 1:2:3 with labels offset char 0.6,0.6 left font \",8\" notitle";
      ++inPanel;
    }
    script += "\n";
  }
  if (several) script += "unset multiplot\n";
  return script;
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
