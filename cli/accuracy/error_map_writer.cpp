#include "cli/accuracy/error_map_writer.hpp"

#include "image/image_io.hpp"

#include <cstdio>

namespace hillray::cli::accuracy {

std::string errorMapFile(const std::vector<Row>& rows, size_t index) {
  const Row& row = rows[index];
  if (row.errorMap.values.empty()) return "";
  int place = 0;
  for (size_t i = 0; i <= index; ++i) place += rows[i].dial == row.dial ? 1 : 0;
  char number[16];
  std::snprintf(number, sizeof number, "%02d", place);
  return "maps/" + row.dial + "-" + number + ".png";
}

void writeErrorMaps(const std::filesystem::path& directory, const std::vector<Row>& rows) {
  std::filesystem::create_directories(directory / "maps");
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::string file = errorMapFile(rows, i);
    if (!file.empty()) writeImage8(directory / file, rows[i].errorMap);
  }
  writeImage8(directory / kErrorMapLegendFile, errorMapLegend(256, 12));
}

}  // namespace hillray::cli::accuracy
