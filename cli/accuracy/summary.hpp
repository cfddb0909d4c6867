#pragma once
// What `hillray accuracy` concludes from its rows: the best setting for a target error and for
// a time budget, and the summary it prints on stdout.

#include "cli/accuracy/accuracy_command.hpp"
#include "cli/accuracy/measurement.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hillray::cli::accuracy {

// Which rows the best settings choose from, as accuracy.md and stdout say it.
inline constexpr const char* kBestSettingsScope =
    "Best settings consider only the rows measured against the box-filtered reference: every "
    "row but the filtered jitter rows (`n=3 tent` etc.), whose references differ; each dial's "
    "rows apart (a tracer dial's line is headed with its name).";

// "jitter n=3", or the method alone for a row without a setting ("none").
std::string describeRow(const Row& row);

// For each dial in the rows, one line for the target RMSE (the fastest row within it) and, if
// options.timeBudget is set, one for the budget (the most accurate row within it), of the rows
// against the box reference; a tracer dial's lines begin "depth: ".
std::vector<std::string> bestSettings(const std::vector<Row>& rows, const AccuracyOptions& options);

// The table of rows, the dials skipped and why, the best settings, whether the plot was made,
// and where accuracy.md is.
void printSummary(const Measurements& measurements, const std::vector<std::string>& best,
                  const std::string& plotProblem, const std::filesystem::path& markdownFile);

}  // namespace hillray::cli::accuracy
