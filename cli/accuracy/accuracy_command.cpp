#include "cli/accuracy/accuracy_command.hpp"

#include "cli/error_reporting.hpp"

#include "cli/accuracy/csv_writer.hpp"
#include "cli/accuracy/distributed_accuracy.hpp"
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
#include <optional>
#include <string>
#include <vector>

namespace hillray::cli {
namespace {

namespace fs = std::filesystem;

// Writes the files and prints the summary.
void report(const AccuracyOptions& options, const accuracy::Measurements& measurements) {
  const fs::path& directory = options.outputDirectory;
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
}

int run(const AccuracyOptions& options) {
  if (accuracy::accuracyIsDistributed(options)) {
    // Under mpirun: rank 0 reports, the other ranks have done their part.
    if (const std::optional<accuracy::Measurements> measurements = accuracy::measureOnRanks(options)) {
      report(options, *measurements);
    }
    return 0;
  }
  fs::create_directories(options.outputDirectory);
  accuracy::SceneVariants scenes(options.input);
  report(options, accuracy::measure(scenes, options));
  return 0;
}

}  // namespace

int accuracyCommand(const AccuracyOptions& options) {
  return reportingErrors(options.input.messages, [&] { return run(options); });
}

}  // namespace hillray::cli
