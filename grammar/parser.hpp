#pragma once
// Parse a scene script into an ast::Program. Errors throw SourceError with the position.

#include "grammar/ast.hpp"
#include "grammar/diagnostic.hpp"  // SourceError

#include <filesystem>
#include <string>

namespace hillray {

// `name` is what diagnostics call the text (usually its path).
ast::Program parseText(std::string text, std::string name);

// Reads the file (an unreadable file is a SourceError without a location) and parses it.
ast::Program parseFile(const std::filesystem::path& path);

}  // namespace hillray
