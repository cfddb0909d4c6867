#pragma once
// Helpers shared by the grammar tests.

#include "grammar/ast.hpp"
#include "grammar/parser.hpp"

#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

namespace hillray::grammar_test {

inline Diagnostic errorOf(const std::string& text, const std::string& name = "scene.sdl") {
  try {
    parseText(text, name);
  } catch (const SourceError& failure) {
    return failure.diagnostic();
  }
  ADD_FAILURE() << "expected a SourceError for: " << text.substr(0, 200);
  return {};
}

inline void expectError(const std::string& text, unsigned line, unsigned column,
                        const std::string& message) {
  const Diagnostic diagnostic = errorOf(text);
  EXPECT_EQ(diagnostic.severity, Severity::error);
  EXPECT_NE(diagnostic.location.file, nullptr) << text;
  EXPECT_EQ(diagnostic.location.line, line) << text;
  EXPECT_EQ(diagnostic.location.column, column) << text;
  EXPECT_EQ(diagnostic.message, message) << text;
}

inline void expectAt(const SourceLocation& location, unsigned line, unsigned column) {
  EXPECT_EQ(location.line, line);
  EXPECT_EQ(location.column, column);
}

template <typename Node>
const Node& nodeAt(const std::vector<ast::Statement>& statements, std::size_t index) {
  return ast::get<Node>(statements.at(index));
}

inline const ast::Command& commandAt(const std::vector<ast::Statement>& statements,
                                     std::size_t index) {
  return nodeAt<ast::Command>(statements, index);
}

// The value of an argument that must be a number literal.
inline double numberOf(const ast::Expression& expression) {
  const auto* literal = std::get_if<ast::NumberLiteral>(&expression.node);
  EXPECT_NE(literal, nullptr) << ast::formatExpression(expression);
  return literal != nullptr ? literal->value : 0.0;
}

// The arguments of a statement written back, space-separated: "1 (2 * i) x".
inline std::string formatted(const std::vector<ast::Expression>& expressions) {
  std::string text;
  for (const ast::Expression& expression : expressions) {
    if (!text.empty()) text += ' ';
    text += ast::formatExpression(expression);
  }
  return text;
}

// The value of `let x = <text>`, parsed and written back.
inline std::string letValue(const std::string& text) {
  const ast::Program program = parseText("let x = " + text, "e.sdl");
  EXPECT_EQ(program.statements.size(), 1u) << text;
  return ast::formatExpression(nodeAt<ast::Let>(program.statements, 0).value);
}

}  // namespace hillray::grammar_test
