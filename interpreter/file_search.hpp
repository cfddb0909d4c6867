#pragma once
// Finding a file a scene names: the one way every statement that names a file (`include`,
// `mesh`, `makePixmap`, `backgroundImage`, and each added later: fileRoles below) turns the
// name into a path, and so the one place the rule of which files a scene may read is applied
// (interpreter/read_policy.hpp).
//
// A relative name is looked for first in the directory of the file that names it, then in
// each search directory in turn (-I options, then the HILLRAY_PATH entries); an absolute name
// is the one place. Each place looked is checked against the rule before anything is asked
// about it: a place outside the allowed directories is refused at once, without opening the
// file or looking whether it exists. Of the places allowed, the first that is a regular file
// is the one found; one that is a directory, a FIFO, a device or a socket is passed over, and
// refused by kind if no regular file is found (a FIFO would block, /dev/zero never ends).
// Errors are SourceErrors at `where` naming the statement: refused (with the allowed
// directories and the flags that widen them), or not found (every place looked).
//
// The reader then opens the path with platform::RegularFile, which checks its kind again on
// the open descriptor (so a path swapped for a FIFO after the search is refused, not waited on).

#include "grammar/source.hpp"
#include "interpreter/read_policy.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hillray {

// Longer names are refused before the file system is asked (no path is this long).
inline constexpr std::size_t maxFileNameBytes = 4096;

// A statement that names a file, as messages call it: its keyword and the file's role.
struct FileRole {
  std::string_view statement;  // "include"
  std::string_view what;       // "included file"
};

inline constexpr FileRole includedFile{"include", "included file"};
inline constexpr FileRole meshFile{"mesh", "mesh file"};
inline constexpr FileRole pixmapFile{"makePixmap", "pixmap file"};
inline constexpr FileRole backgroundImageFile{"backgroundImage", "backgroundImage file"};
inline constexpr FileRole extrudeFile{"extrude", "extrude file"};

// Every statement that names a file. A statement added here is held to the rule by
// tests/interpreter/read_policy_test.cpp, which fails until it knows how to write one.
inline constexpr std::array fileRoles{includedFile, meshFile, pixmapFile, backgroundImageFile, extrudeFile};

// Where a scene's files are looked for, and which of them it may read.
struct FileSearch {
  std::vector<std::filesystem::path> directories;  // -I options, then HILLRAY_PATH
  ReadPolicy policy;
};

// The search directories for a run: `includeDirectories` (the -I options) followed by the
// entries of the HILLRAY_PATH environment variable, split at ':' (empty entries skipped).
std::vector<std::filesystem::path> searchPath(const std::vector<std::filesystem::path>& includeDirectories);

// The path of the file `name` names, as found (firstDirectory or a search directory joined
// with the name: what diagnostics show). Throws SourceError at `where`.
std::filesystem::path findFile(const std::string& name, const std::filesystem::path& firstDirectory,
                               const FileSearch& search, const SourceLocation& where, const FileRole& role);

}  // namespace hillray
