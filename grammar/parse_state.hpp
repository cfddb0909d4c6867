#pragma once
// The AST under construction while the grammar runs: the program's statements and a stack of
// the braced blocks that are open (innermost last), each holding the node it will become.

#include "grammar/ast.hpp"
#include "grammar/source.hpp"

#include <cstddef>
#include <string>
#include <variant>
#include <vector>

namespace hillray::grammar {

// Deeper nesting than this is refused with an error rather than risking the stack: the
// grammar recurses once per open block.
inline constexpr std::size_t maxBlockNesting = 256;

struct OpenBlock {
  SourceLocation brace;     // where its `{` is
  std::string description;  // what it belongs to, for messages: "def table", "camera"
  std::variant<ast::Definition, ast::Camera> node;
};

struct ParseState {
  const SourceFile* file = nullptr;
  std::vector<ast::Statement> program;
  std::vector<OpenBlock> openBlocks;

  // The statement being read, between its keyword and its `{` or last number.
  std::vector<ast::Number> numbers;
  ast::Definition pendingDefinition;
  std::string pendingName;  // of `use NAME`
  SourceLocation pendingCameraLocation;

  // Where statements go now: the innermost open definition's body, or the program. (Only
  // definitions hold statements so far; a new kind of block that does must be added here.)
  std::vector<ast::Statement>& currentStatements() {
    if (openBlocks.empty()) return program;
    return std::get<ast::Definition>(openBlocks.back().node).body;
  }
};

}  // namespace hillray::grammar
