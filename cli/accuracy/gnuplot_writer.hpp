#pragma once
// accuracy-plot.dat, accuracy.gp and accuracy.png: RMSE against time, one curve per method
// (and per filter for the filtered jitter rows), drawn by gnuplot when it is installed.

#include "cli/accuracy/measurement.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hillray::cli::accuracy {

// The data: one block per curve, in the rows' order of first appearance, each point
// (seconds, RMSE, setting) in order of time. Appends the curves' names to `curves`.
std::string plotData(const std::vector<Row>& rows, std::vector<std::string>& curves);

// The gnuplot script drawing plotData's `curves` into accuracy.png.tmp (renamed by runGnuplot).
std::string plotScript(const std::vector<std::string>& curves, const std::string& title);

// Runs gnuplot on DIR/accuracy.gp; returns "" when DIR/accuracy.png was made, else why not.
std::string runGnuplot(const std::filesystem::path& directory);

}  // namespace hillray::cli::accuracy
