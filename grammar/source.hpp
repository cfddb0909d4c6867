#pragma once
// Source text and positions in it. Every AST node carries a SourceLocation; the SourceFile it
// points into is owned by the ast::Program, so locations stay valid as long as the program.

#include <cstdint>
#include <string>
#include <string_view>

namespace hillray {

// What a file is to its diagnostics. A scene script is quoted as code (up to 120 characters of
// a line); any other file a scene names (a mesh, a point file) is data that may not be the
// scene author's to show: a diagnostic quotes at most a short window of it around the caret
// (grammar/diagnostic.hpp). Data is the default, so a reader that forgets to say shows less.
enum class SourceKind { data, scene };

struct SourceFile {
  std::string name;  // as given by the user (shown in diagnostics)
  std::string text;
  SourceKind kind = SourceKind::data;

  // The text of 1-based line `line` without its line end ("\n" or "\r\n"); empty past the end.
  std::string_view lineText(std::uint32_t line) const;
};

struct SourceLocation {
  const SourceFile* file = nullptr;
  std::uint32_t line = 0;    // 1-based
  std::uint32_t column = 0;  // 1-based, in bytes
};

}  // namespace hillray
