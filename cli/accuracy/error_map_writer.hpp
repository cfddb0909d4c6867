#pragma once
// DIR/maps/: each row's false-colour error map (image/error_map.hpp) as a PNG, and the scale's
// legend, for accuracy.md to show where each setting's error lies.

#include "cli/accuracy/measurement.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hillray::cli::accuracy {

// The map's file for rows[index], relative to DIR: "maps/depth-03.png" (the row's place in its
// dial, from 1); "" when the row has no map.
std::string errorMapFile(const std::vector<Row>& rows, size_t index);
inline constexpr const char* kErrorMapLegendFile = "maps/legend.png";

// Writes every row's map and the legend under `directory` (each file atomically).
void writeErrorMaps(const std::filesystem::path& directory, const std::vector<Row>& rows);

}  // namespace hillray::cli::accuracy
