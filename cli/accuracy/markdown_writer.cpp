#include "cli/accuracy/markdown_writer.hpp"

#include "cli/accuracy/number_text.hpp"
#include "cli/accuracy/summary.hpp"

#include <sstream>

namespace hillray::cli::accuracy {

std::string markdownText(const AccuracyOptions& options, const Measurements& measurements,
                         const std::vector<std::string>& best, const std::string& plotProblem) {
  const Trial& reference = measurements.reference;
  const std::vector<Row>& rows = measurements.rows;
  std::ostringstream md;
  md << "# What accuracy costs: " << options.input.scene.filename().string() << "\n\n";
  md << "Scene `" << options.input.scene.string() << "` at " << options.size.width << "x"
     << options.size.height << ". Reference: " << reference.method << " "
     << options.referenceSamples << "x" << options.referenceSamples
     << " samples per pixel with a seed of its own, box filter ("
     << number(measurements.referenceSeconds, 3) << " s). Seconds: the median of "
     << options.runs << " in-process render" << (options.runs == 1 ? "" : "s") << " (threads: "
     << (options.threads == 0 ? std::string("one per core") : std::to_string(options.threads))
     << "). Samples per pixel: primary rays over pixels.\n\n";
  md << "Errors are in 8-bit steps (1/255) on colours clamped to [0, 1], over R, G and B. "
        "*Off*: the share of pixels with a channel more than one 8-bit step from the "
        "reference. *Edge* columns: the same on the reference's edge pixels only (a channel "
        "differs from a 4-neighbour's by more than "
     << kEdgeThreshold8 << " steps";
  if (!rows.empty()) md << "; " << rows.front().error.edges.pixels << " pixels here";
  md << ").\n\n";
  md << "| method | setting | samples/pixel | seconds | RMSE | PSNR dB | max | off | edge RMSE | "
        "edge max | edge off |\n";
  md << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& row : rows) {
    const ErrorMeasures& a = row.error.all;
    const ErrorMeasures& e = row.error.edges;
    md << "| " << row.method << " | " << row.setting << " | "
       << (row.samplesPerPixel > 0 ? number(row.samplesPerPixel, 2) : std::string("?"))
       << " | " << number(row.seconds, 4) << " | " << number(a.rmse, 3) << " | "
       << number(a.psnr, 2) << " | " << number(a.maxError, 1) << " | "
       << number(100.0 * a.shareOff, 2) << " % | " << number(e.rmse, 3) << " | "
       << number(e.maxError, 1) << " | " << number(100.0 * e.shareOff, 2) << " % |\n";
  }
  md << "\n";
  for (const std::string& note : measurements.notes) md << note << "\n\n";
  md << "## Best settings\n\n" << kBestSettingsScope << "\n\n";
  for (const std::string& line : best) md << "- " << line << "\n";
  md << "\n## Plot\n\n";
  if (plotProblem.empty()) {
    md << "![RMSE against time, log-log](accuracy.png)\n";
  } else {
    md << "The plot (accuracy.png) was not made: " << plotProblem
       << ". Its data and script are accuracy-plot.dat and accuracy.gp.\n";
  }
  return md.str();
}

}  // namespace hillray::cli::accuracy
