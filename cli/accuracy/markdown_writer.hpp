#pragma once
// accuracy.md: the report a person reads: how the rows were measured, each dial's table and
// error maps (error_map_writer.hpp), the notes, the best settings and the plot.

#include "cli/accuracy/accuracy_command.hpp"
#include "cli/accuracy/measurement.hpp"

#include <string>
#include <vector>

namespace hillray::cli::accuracy {

// `best`: bestSettings' lines; `plotProblem`: "" when accuracy.png was made, else why not.
std::string markdownText(const AccuracyOptions& options, const Measurements& measurements,
                         const std::vector<std::string>& best, const std::string& plotProblem);

}  // namespace hillray::cli::accuracy
