#pragma once
// The AST under construction while the grammar runs: the program's statements, a stack of
// the braced blocks that are open (innermost last), each holding the node it will become, and
// the stacks of the expression being read.

#include "grammar/ast.hpp"
#include "grammar/diagnostic.hpp"
#include "grammar/source.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace hillray::grammar {

// Deeper nesting than this is refused with an error rather than risking the stack: the
// grammar recurses once per open block (an `else if` nests one level, as it does in the AST).
inline constexpr std::size_t maxBlockNesting = 256;
// The grammar recurses once per `(` (of a parenthesis or a call), unary operator and `^`
// open at the same time; more than this is refused.
inline constexpr std::size_t maxExpressionNesting = 256;
// The depth of an expression's tree (a number is 1, `1 + 2` is 2): bounded so that whatever
// walks the tree recursively (evaluation, destruction) cannot overflow the stack either.
// A chain of 1000 additions is the longest `a + b + ...`.
inline constexpr std::size_t maxExpressionDepth = 1000;

enum class IfPart { then, otherwise };

struct OpenBlock {
  SourceLocation brace;     // where its `{` is
  std::string description;  // what it belongs to, for messages: "def table", "camera"
  std::variant<ast::Definition, ast::Camera, ast::Repeat, ast::If, ast::BooleanBlock,
               ast::Polyhedron>
      node;
  // For an If: which body is being read, and whether it is an `else if` (it goes into the
  // elseBody of the If below it when the whole statement ends).
  IfPart ifPart = IfPart::then;
  bool elseIf = false;
};

// An operator read, waiting for its right operand.
struct PendingOperator {
  std::variant<ast::UnaryOperator, ast::BinaryOperator, std::monostate> op;  // monostate: unary +
  std::string_view spelling;
  SourceLocation location;
};

// A call whose arguments are being read: they are operands[firstArgument..].
struct PendingCall {
  std::string function;
  SourceLocation location;
  std::size_t firstArgument = 0;
};

struct Operand {
  ast::Expression expression;
  std::size_t depth = 1;  // of its tree
};

struct ParseState {
  const SourceFile* file = nullptr;
  std::vector<ast::Statement> program;
  std::vector<OpenBlock> openBlocks;

  // ---- The expression being read ----
  // Finished operands: between statements this is empty; a statement's arguments are all of
  // it when its last argument has been read.
  std::vector<Operand> operands;
  std::vector<PendingOperator> operators;
  std::vector<PendingCall> calls;
  std::vector<SourceLocation> openParentheses;  // every `(` not yet closed, for messages
  std::size_t expressionNesting = 0;

  // ---- The statement being read, between its keyword and its `{` or last token ----
  SourceLocation keywordLocation;  // of let, include, mesh, makePixmap, camera, polyhedron, if
  ast::Definition pendingDefinition;
  std::string pendingName;  // of `use NAME`, `let NAME`
  SourceLocation pendingNameLocation;
  ast::Repeat pendingRepeat;
  bool pendingRepeatHasStep = false;
  bool pendingElseIf = false;
  std::string pendingPath;
  SourceLocation pendingPathLocation;

  // ---- Error recovery (recovery.hpp) ----
  std::vector<Diagnostic> errors;  // the errors recovered from so far, in the order found

  // The sizes of the stacks when a statement starts: an error in it puts them back.
  struct Checkpoint {
    std::size_t operands = 0, operators = 0, calls = 0, openParentheses = 0, openBlocks = 0;
    std::size_t expressionNesting = 0;
  };
  Checkpoint checkpoint() const {
    return {operands.size(),        operators.size(),  calls.size(),
            openParentheses.size(), openBlocks.size(), expressionNesting};
  }
  // Drops what the failed statement left: its operands and operators, the blocks it opened
  // (with the half-built nodes in them).
  void restore(const Checkpoint& at) {
    truncate(operands, at.operands);
    truncate(operators, at.operators);
    truncate(calls, at.calls);
    truncate(openParentheses, at.openParentheses);
    truncate(openBlocks, at.openBlocks);
    expressionNesting = at.expressionNesting;
  }

  template <typename T>
  static void truncate(std::vector<T>& stack, std::size_t size) {
    if (stack.size() > size) stack.erase(stack.begin() + static_cast<std::ptrdiff_t>(size), stack.end());
  }

  ast::Expression popOperand() {
    ast::Expression expression = std::move(operands.back().expression);
    operands.pop_back();
    return expression;
  }
  std::vector<ast::Expression> takeOperands() {
    std::vector<ast::Expression> expressions;
    expressions.reserve(operands.size());
    for (Operand& operand : operands) expressions.push_back(std::move(operand.expression));
    operands.clear();
    return expressions;
  }

  // The statements of the innermost open block, or of the program; null inside a camera or
  // polyhedron block (which hold no statements).
  std::vector<ast::Statement>* statementsOfInnermostBlock() {
    if (openBlocks.empty()) return &program;
    OpenBlock& open = openBlocks.back();
    if (auto* definition = std::get_if<ast::Definition>(&open.node)) return &definition->body;
    if (auto* repeat = std::get_if<ast::Repeat>(&open.node)) return &repeat->body;
    if (auto* boolean = std::get_if<ast::BooleanBlock>(&open.node)) return &boolean->body;
    if (auto* conditional = std::get_if<ast::If>(&open.node)) {
      return open.ifPart == IfPart::then ? &conditional->thenBody : &conditional->elseBody;
    }
    return nullptr;
  }
  const std::vector<ast::Statement>* statementsOfInnermostBlock() const {
    return const_cast<ParseState*>(this)->statementsOfInnermostBlock();
  }

  // Where statements go now. The grammar reads statements only in blocks that hold them.
  std::vector<ast::Statement>& currentStatements() {
    std::vector<ast::Statement>* statements = statementsOfInnermostBlock();
    if (statements == nullptr) throw std::logic_error("statement inside a camera or polyhedron");
    return *statements;
  }
};

}  // namespace hillray::grammar
