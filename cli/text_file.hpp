#pragma once
// Writing a text file the way images are written: to a temporary name beside it, then
// renamed, so a failed or interrupted write never leaves a half-written file at `path`.

#include <filesystem>
#include <string>

namespace hillray::cli {

// Throws std::runtime_error when the file cannot be written.
void writeTextFileAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace hillray::cli
