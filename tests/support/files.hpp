#pragma once
// Whole files as the tests read and write them: the bytes as they are, no newline translation.

#include <filesystem>
#include <string>

namespace hillray::testing_support {

// The file's bytes; empty when it cannot be read (a test compares what it expected with it).
std::string readFile(const std::filesystem::path& path);

// Writes `text` as `path`, making its parent directories first; returns `path`.
std::filesystem::path writeFile(const std::filesystem::path& path, const std::string& text);

}  // namespace hillray::testing_support
