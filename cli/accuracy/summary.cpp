#include "cli/accuracy/summary.hpp"

#include "cli/accuracy/number_text.hpp"

#include <algorithm>
#include <cstdio>

namespace hillray::cli::accuracy {
namespace {

// Whether the row is measured against the box-filtered reference, which every method but the
// filtered jitter rows shares: only those rows' errors can be compared with each other.
bool againstBoxReference(const Row& row) { return row.filter == "box"; }

// Of the rows against the box reference: the fastest within the target error, and the most
// accurate within the budget.
const Row* fastestWithin(const std::vector<Row>& rows, double targetRmse) {
  const Row* best = nullptr;
  for (const Row& row : rows) {
    if (!againstBoxReference(row)) continue;
    if (row.error.all.rmse <= targetRmse && (!best || row.seconds < best->seconds)) best = &row;
  }
  return best;
}
const Row* mostAccurateWithin(const std::vector<Row>& rows, double budget) {
  const Row* best = nullptr;
  for (const Row& row : rows) {
    if (!againstBoxReference(row)) continue;
    if (row.seconds <= budget && (!best || row.error.all.rmse < best->error.all.rmse)) best = &row;
  }
  return best;
}

}  // namespace

std::string describeRow(const Row& row) {
  return row.method + (row.setting == "-" ? "" : " " + row.setting);
}

std::vector<std::string> bestSettings(const std::vector<Row>& allRows,
                                      const AccuracyOptions& options) {
  std::vector<std::string> dialsSeen;
  for (const Row& row : allRows) {
    if (std::find(dialsSeen.begin(), dialsSeen.end(), row.dial) == dialsSeen.end()) {
      dialsSeen.push_back(row.dial);
    }
  }
  std::vector<std::string> lines;
  for (const std::string& dial : dialsSeen) {
    std::vector<Row> rows;
    for (const Row& row : allRows) {
      if (row.dial == dial) rows.push_back(row);
    }
    const std::string prefix = dial == "aa" ? "" : dial + ": ";
    if (const Row* row = fastestWithin(rows, options.targetRmse)) {
      lines.push_back(prefix + "target RMSE " + number(options.targetRmse, 3) + ": " +
                      describeRow(*row) + " (RMSE " + number(row->error.all.rmse, 3) + ", " +
                      number(row->seconds, 4) + " s)");
    } else {
      lines.push_back(prefix + "target RMSE " + number(options.targetRmse, 3) +
                      ": no setting reaches it");
    }
    if (options.timeBudget) {
      if (const Row* row = mostAccurateWithin(rows, *options.timeBudget)) {
        lines.push_back(prefix + "time budget " + number(*options.timeBudget, 4) + " s: " +
                        describeRow(*row) + " (RMSE " + number(row->error.all.rmse, 3) + ", " +
                        number(row->seconds, 4) + " s)");
      } else {
        lines.push_back(prefix + "time budget " + number(*options.timeBudget, 4) +
                        " s: no setting is that fast");
      }
    }
  }
  return lines;
}

void printSummary(const Measurements& measurements, const std::vector<std::string>& best,
                  const std::string& plotProblem, const std::filesystem::path& markdownFile) {
  std::printf("%-12s %-13s %8s %10s %9s %8s\n", "method", "setting", "spp", "seconds", "RMSE",
              "PSNR");
  for (const Row& row : measurements.rows) {
    const std::string samples = row.samplesPerPixel > 0 ? number(row.samplesPerPixel, 2) : "?";
    std::printf("%-12s %-13s %8s %10.4f %9.3f %8.2f\n", row.method.c_str(), row.setting.c_str(),
                samples.c_str(), row.seconds, row.error.all.rmse, row.error.all.psnr);
  }
  for (const DialResult& dial : measurements.dials) {
    if (dial.mootReason.empty()) continue;
    std::printf("dial %s skipped: %s\n", std::string(dialInfo(dial.dial).name).c_str(),
                dial.mootReason.c_str());
  }
  std::printf("%s\n", kBestSettingsScope);
  for (const std::string& line : best) std::printf("%s\n", line.c_str());
  if (!plotProblem.empty()) std::printf("plot not made: %s\n", plotProblem.c_str());
  std::printf("wrote %s\n", markdownFile.string().c_str());
}

}  // namespace hillray::cli::accuracy
