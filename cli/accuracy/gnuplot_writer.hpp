#pragma once
// accuracy-plot.dat, accuracy.gp and accuracy.png: RMSE against time, one plot per dial, one
// curve per method (and per filter for the filtered jitter rows; a tracer dial is one curve),
// drawn by gnuplot when it is installed.

#include "cli/accuracy/measurement.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hillray::cli::accuracy {

// A curve of the plot: its name ("grid", "jitter+tent", "depth") and the dial whose plot it is in.
struct PlotCurve {
  std::string name;
  std::string dial;
  bool operator==(const PlotCurve&) const = default;
};

// The data: one block per curve, in the rows' order of first appearance, each point
// (seconds, RMSE, setting) in order of time. Appends the curves to `curves`.
std::string plotData(const std::vector<Row>& rows, std::vector<PlotCurve>& curves);

// The gnuplot script drawing plotData's `curves` into accuracy.png.tmp (renamed by runGnuplot):
// one plot, or with several dials one plot per dial, two to a row.
std::string plotScript(const std::vector<PlotCurve>& curves, const std::string& title);

// Runs gnuplot on DIR/accuracy.gp; returns "" when DIR/accuracy.png was made, else why not.
std::string runGnuplot(const std::filesystem::path& directory);

}  // namespace hillray::cli::accuracy
