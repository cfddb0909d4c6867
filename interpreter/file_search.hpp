#pragma once
// Finding a file a scene names (`include`, `mesh`, `makePixmap`): first in the directory of
// the file that names it, then in each search directory in turn (-I options, then the
// HILLRAY_PATH entries). A name that is not found is an error at `where` naming every place
// that was searched.

#include "grammar/source.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hillray {

// Longer names are refused before the file system is asked (no path is this long).
inline constexpr std::size_t maxFileNameBytes = 4096;

// The search directories for a run: `includeDirectories` (the -I options) followed by the
// entries of the HILLRAY_PATH environment variable, split at ':' (empty entries skipped).
std::vector<std::filesystem::path> searchPath(const std::vector<std::filesystem::path>& includeDirectories);

// Throws SourceError at `where`; `what` names the kind of file in the message ("mesh file").
std::filesystem::path findFile(const std::string& name, const std::filesystem::path& firstDirectory,
                               const std::vector<std::filesystem::path>& searchDirectories,
                               const SourceLocation& where, const std::string& what);

}  // namespace hillray
