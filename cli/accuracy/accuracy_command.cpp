#include "cli/accuracy/accuracy_command.hpp"

#include "cli/error_reporting.hpp"

#include "cli/accuracy/csv_writer.hpp"
#include "cli/accuracy/error_map_writer.hpp"
#include "cli/accuracy/gnuplot_writer.hpp"
#include "cli/accuracy/markdown_writer.hpp"
#include "cli/accuracy/measurement.hpp"
#include "cli/accuracy/summary.hpp"
#include "cli/accuracy/scene_variants.hpp"
#include "grammar/diagnostic.hpp"
#include "platform/atomic_file.hpp"

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace hillray::cli {
namespace {

namespace fs = std::filesystem;

int run(const AccuracyOptions& options) {
  const fs::path& directory = options.outputDirectory;
  fs::create_directories(directory);
  accuracy::SceneVariants scenes(options.input);
  const accuracy::Measurements measurements = accuracy::measure(scenes, options);
  const std::vector<accuracy::Row>& rows = measurements.rows;

  platform::writeTextFileAtomically(directory / "accuracy.csv", accuracy::csvText(rows));
  accuracy::writeErrorMaps(directory, rows);
  std::vector<accuracy::PlotCurve> curves;
  platform::writeTextFileAtomically(directory / "accuracy-plot.dat",
                                    accuracy::plotData(rows, curves));
  const std::string title = "hillray accuracy: " + options.input.scene.filename().string() + " " +
                            std::to_string(options.size.width) + "x" +
                            std::to_string(options.size.height);
  platform::writeTextFileAtomically(directory / "accuracy.gp", accuracy::plotScript(curves, title));
  const std::string plotProblem = accuracy::runGnuplot(directory);
  const std::vector<std::string> best = accuracy::bestSettings(rows, options);
  platform::writeTextFileAtomically(
      directory / "accuracy.md", accuracy::markdownText(options, measurements, best, plotProblem));
  accuracy::printSummary(measurements, best, plotProblem, directory / "accuracy.md");
  return 0;
}

}  // namespace

int accuracyCommand(const AccuracyOptions& options) {
  return reportingErrors(options.input.messages, [&] { return run(options); });
}

}  // namespace hillray::cli
