#pragma once
// accuracy.csv: one line per row, every measure, for other tools.

#include "cli/accuracy/measurement.hpp"

#include <string>
#include <vector>

namespace hillray::cli::accuracy {

// The header line, then one line per row: dial (dials.hpp's name), method, setting, samples
// per pixel (empty when not known), seconds, and the error measures over all pixels and over edge pixels.
std::string csvText(const std::vector<Row>& rows);

}  // namespace hillray::cli::accuracy
