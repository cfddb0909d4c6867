#pragma once
// Source text and positions in it. Every AST node carries a SourceLocation; the SourceFile it
// points into is owned by the ast::Program, so locations stay valid as long as the program.

#include <cstdint>
#include <string>
#include <string_view>

namespace hillray {

struct SourceFile {
  std::string name;  // as given by the user (shown in diagnostics)
  std::string text;

  // The text of 1-based line `line` without its line end ("\n" or "\r\n"); empty past the end.
  std::string_view lineText(std::uint32_t line) const;
};

struct SourceLocation {
  const SourceFile* file = nullptr;
  std::uint32_t line = 0;    // 1-based
  std::uint32_t column = 0;  // 1-based, in bytes
};

}  // namespace hillray
