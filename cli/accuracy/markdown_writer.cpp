#include "cli/accuracy/markdown_writer.hpp"

#include "cli/accuracy/error_map_writer.hpp"
#include "cli/accuracy/number_text.hpp"
#include "cli/accuracy/summary.hpp"

#include <sstream>

namespace hillray::cli::accuracy {
namespace {

void table(std::ostringstream& md, const std::vector<Row>& rows, const std::string& dial) {
  md << "| method | setting | samples/pixel | seconds | RMSE | PSNR dB | max | off | edge RMSE | "
        "edge max | edge off |\n";
  md << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& row : rows) {
    if (row.dial != dial) continue;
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
}

// What the dial's rows are measured against.
void referenceSentence(std::ostringstream& md, const AccuracyOptions& options,
                       const DialResult& dial) {
  const Trial& reference = dial.reference;
  if (dial.dial == Dial::aa) {
    md << "Reference: " << reference.method << " " << options.referenceSamples << "x"
       << options.referenceSamples << " samples per pixel with a seed of its own, box filter ("
       << number(dial.referenceSeconds, 3) << " s).";
  } else {
    md << "Reference: " << reference.method << " " << reference.setting << " ("
       << number(dial.referenceSeconds, 3) << " s). Every row and the reference render with `"
       << dialInfo(Dial::aa).howToSet(reference) << "`; the other dials keep the scene's values.";
  }
  md << "\n\n";
}

// The dial's error maps, six to a line of a table, each captioned with its setting.
void errorMaps(std::ostringstream& md, const std::vector<Row>& rows, const std::string& dial) {
  constexpr int kPerLine = 6;
  std::vector<std::string> cells;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].dial != dial) continue;
    const std::string file = errorMapFile(rows, i);
    if (file.empty()) continue;
    const std::string name = describeRow(rows[i]);
    cells.push_back("![" + name + "](" + file + ")<br>" + name);
  }
  if (cells.empty()) return;
  md << "Where each setting's error lies: per pixel the largest channel error, black up to "
     << number(kErrorMapFloor, 1) << " step, then from dark blue (1 step) to pale yellow ("
     << number(kErrorMapFullScale, 0) << " steps and more), logarithmically: ![the scale]("
     << kErrorMapLegendFile << ")\n\n";
  for (size_t i = 0; i < cells.size(); i += kPerLine) {
    md << "|";
    for (size_t j = i; j < i + kPerLine; ++j) md << " " << (j < cells.size() ? cells[j] : "") << " |";
    md << "\n";
    if (i == 0) {
      md << "|";
      for (int j = 0; j < kPerLine; ++j) md << "---|";
      md << "\n";
    }
  }
  md << "\n";
}

}  // namespace

std::string markdownText(const AccuracyOptions& options, const Measurements& measurements,
                         const std::vector<std::string>& best, const std::string& plotProblem) {
  const std::vector<Row>& rows = measurements.rows;
  std::ostringstream md;
  md << "# What accuracy costs: " << options.input.scene.filename().string() << "\n\n";
  md << "Scene `" << options.input.scene.string() << "` at " << options.size.width << "x"
     << options.size.height << ". Seconds: the median of " << options.runs
     << " in-process render" << (options.runs == 1 ? "" : "s") << " (threads: "
     << (options.threads == 0 ? std::string("one per core") : std::to_string(options.threads))
     << "). Samples per pixel: primary rays over pixels.\n\n";
  md << "Errors are in 8-bit steps (1/255) on colours clamped to [0, 1], over R, G and B. "
        "*Off*: the share of pixels with a channel more than one 8-bit step from the "
        "reference. *Edge* columns: the same on the reference's edge pixels only (a channel "
        "differs from a 4-neighbour's by more than "
     << kEdgeThreshold8 << " steps";
  if (!rows.empty()) md << "; " << rows.front().error.edges.pixels << " pixels here";
  md << ").\n\n";
  for (const DialResult& dial : measurements.dials) {
    const DialInfo& info = dialInfo(dial.dial);
    md << "## Dial " << info.name << ": " << info.summary << "\n\n";
    if (!dial.mootReason.empty()) {
      md << "Skipped: " << dial.mootReason << ".\n\n";
      continue;
    }
    referenceSentence(md, options, dial);
    table(md, rows, std::string(info.name));
    errorMaps(md, rows, std::string(info.name));
  }
  if (!measurements.notes.empty()) md << "## Notes\n\n";
  for (const std::string& note : measurements.notes) md << note << "\n\n";
  md << "## Best settings\n\n" << kBestSettingsScope << "\n\n";
  for (const std::string& line : best) md << "- " << line << "\n";
  md << "\n## Plot\n\n";
  if (plotProblem.empty()) {
    md << "![RMSE against time, log-log, one plot per dial](accuracy.png)\n";
  } else {
    md << "The plot (accuracy.png) was not made: " << plotProblem
       << ". Its data and script are accuracy-plot.dat and accuracy.gp.\n";
  }
  return md.str();
}

}  // namespace hillray::cli::accuracy
