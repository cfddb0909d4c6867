#pragma once
// The point file of `extrude FILE` (the course code's format, sdl.md part 3):
//
//     n
//     x0 y0
//     x1 y1            (n points in the plane z = 0)
//     ...
//
// Free-format white space, as Hill's mesh format; n a whole number, each coordinate a decimal
// number read as the mesh readers read coordinates (interpreter/mesh_files/mesh_numbers.hpp:
// finite, rounded to float). The points are taken in pairs as the waists of a quad strip and
// extruded (render/shapes/extrusion.hpp), which decides, exactly, whether they make a solid.
//
// The file must be a regular file of at most maxStripFileBytes, else a SourceError at `where`
// (the statement's file name). Errors in it throw SourceError located in the point file (line:column of the offending token, of
// the end of the file when it is short, or of the point a geometric error concerns, with notes
// locating the other points it names), keeping the file's SourceFile alive. Text after the
// last point is not an error (the course code's reader stops there): it is reported as a
// warning into `warnings`.

#include "grammar/diagnostic.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <cstddef>
#include <filesystem>
#include <memory>
#include <vector>

namespace hillray {

// More points than this is an error at the count (a strip of a million waists is no scene's).
inline constexpr std::size_t maxStripPoints = 2'000'000;

// Point files larger than this are refused before they are read (2 million points in short
// decimals take about 16 MB).
inline constexpr std::size_t maxStripFileBytes = std::size_t{64} << 20;

struct ExtrusionFile {
  std::shared_ptr<const TriangleMesh> shape;  // of kind `extrude`
  std::vector<Diagnostic> warnings;           // located in `file`
  std::shared_ptr<const SourceFile> file;     // the text the warnings point into
};

// Reads the file at `path` (shown in messages as `path`).
ExtrusionFile readExtrusionFile(const std::filesystem::path& path, const SourceLocation& where);

// Reads the points from text already in memory (the tests).
ExtrusionFile readExtrusion(std::shared_ptr<const SourceFile> file);

}  // namespace hillray
