#pragma once
// Parse a scene script into an ast::Program. Errors throw SourceError with the position of
// each: the parser recovers after an error and reports every one in the file (up to 20;
// grammar/recovery.hpp). A UTF-8 byte order mark at the start of the text is dropped.

#include "grammar/ast.hpp"
#include "grammar/diagnostic.hpp"  // SourceError

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

namespace hillray {

// `name` is what diagnostics call the text (usually its path).
ast::Program parseText(std::string text, std::string name);

// One expression alone, as written after `let NAME =` (the VALUE of `-D NAME=VALUE` on the
// command line); `name` is what diagnostics call the text. The file is returned with the
// expression, whose locations point into it.
struct ParsedExpression {
  std::shared_ptr<const SourceFile> file;
  ast::Expression expression;
};
ParsedExpression parseExpressionText(std::string text, std::string name);

// Larger scene files are refused before they are read (a 10 MB scene is a very large one).
inline constexpr std::size_t maxSceneFileBytes = std::size_t{256} << 20;

// Reads the file (an unreadable file, or one that is not a regular file: a FIFO, a device, a
// directory, is a SourceError without a location) and parses it.
ast::Program parseFile(const std::filesystem::path& path);

}  // namespace hillray
