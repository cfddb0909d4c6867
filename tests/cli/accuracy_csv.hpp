#pragma once
// accuracy.csv as `hillray accuracy` writes it, read back for the tests of that command.

#include "tests/support/files.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace hillray::cli_test {

// How many cells a row has: dial, method, setting, samples_per_pixel, seconds, rmse, psnr,
// max_error, share_off.
inline constexpr std::size_t accuracyCsvColumns = 9;

struct AccuracyCsv {
  std::string header;                          // the first line
  std::vector<std::vector<std::string>> rows;  // each later line's cells, split at commas
};

// Reads the file; a line of fewer than accuracyCsvColumns cells is a test failure (not fatal)
// and is left out of `rows`.
inline AccuracyCsv readAccuracyCsv(const std::filesystem::path& path) {
  AccuracyCsv csv;
  std::istringstream lines(testing_support::readFile(path));
  std::getline(lines, csv.header);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> cells;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    if (cells.size() < accuracyCsvColumns) {
      ADD_FAILURE() << "fewer than " << accuracyCsvColumns << " cells: " << line;
      continue;
    }
    csv.rows.push_back(cells);
  }
  return csv;
}

}  // namespace hillray::cli_test
