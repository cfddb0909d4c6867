// Errors in the statements hillray adds: each kind, with the exact location and message.

#include "grammar/parser.hpp"
#include "tests/grammar/grammar_test_support.hpp"

#include <gtest/gtest.h>

#include <string>

namespace hillray {
namespace {

using grammar_test::errorOf;
using grammar_test::expectError;

TEST(ParserStatementErrors, Let) {
  expectError("let x 3", 1, 7, "expected `=` after `let x`, found `3`");
  expectError("let x", 1, 6, "expected `=` after `let x`, found end of file");
  expectError("let = 3", 1, 5, "`let` expects a variable name, found `=`");
  expectError("let x =\n", 1, 8, "expected an expression after `=`, found end of file");
  expectError("let x = }", 1, 9, "expected an expression after `=`, found `}`");
  expectError("let x == 3", 1, 8, "expected an expression after `=`, found `=`");
  EXPECT_EQ(errorOf("let x 3").notes.at(0), "note: usage: let NAME = EXPRESSION");
}

TEST(ParserStatementErrors, KeywordAsVariableOrParameterName) {
  const Diagnostic diagnostic = errorOf("cube\nlet cube = 3");
  EXPECT_EQ(diagnostic.message, "`cube` is a keyword and cannot be a variable name");
  EXPECT_EQ(diagnostic.location.line, 2u);
  EXPECT_EQ(diagnostic.location.column, 5u);
  ASSERT_EQ(diagnostic.notes.size(), 1u);
  EXPECT_EQ(diagnostic.notes[0], "note: keywords are reserved; choose another name");
  expectError("let if = 3", 1, 5, "`if` is a keyword and cannot be a variable name");
  expectError("repeat union from 1 to 2 {}", 1, 8,
              "`union` is a keyword and cannot be a variable name");
  expectError("def f(a, scale) {}", 1, 10, "`scale` is a keyword and cannot be a parameter name");
  // A keyword prefix is an ordinary name.
  EXPECT_NO_THROW(parseText("let cubes = 3 let if2 = 1", "k.sdl"));
}

TEST(ParserStatementErrors, Repeat) {
  expectError("repeat i 0 to 3 {}", 1, 10, "expected `from` after `repeat i`, found `0`");
  expectError("repeat i fron 0 to 3 {}", 1, 10, "expected `from` after `repeat i`, found `fron`");
  EXPECT_EQ(errorOf("repeat i fron 0 to 3 {}").notes.back(), "note: did you mean `from`?");
  expectError("repeat i from 0 3 {}", 1, 17,
              "expected `to` after the start value of `repeat`, found `3`");
  expectError("repeat i from { }", 1, 15, "`repeat` expects a number after `from`, found `{`");
  // `to` is a clause word, not reserved: here it is the start value's name.
  expectError("repeat i from to 3 {}", 1, 18,
              "expected `to` after the start value of `repeat`, found `3`");
  expectError("repeat i from 0 to {}", 1, 20, "`repeat` expects a number after `to`, found `{`");
  expectError("repeat i from 0 to n-1 {}", 1, 20, "`repeat` expects a number after `to`, found `n-1`");
  expectError("repeat i from 0 to 3 step {}", 1, 27,
              "`repeat` expects a number after `step`, found `{`");
  expectError("repeat {}", 1, 8, "`repeat` expects a variable name, found `{`");
}

TEST(ParserStatementErrors, MissingOpenBrace) {
  expectError("repeat i from 0 to 3 cube", 1, 22,
              "expected `step` or `{` after the end value of `repeat`, found `cube`");
  expectError("repeat i from 0 to 3 step 1 cube", 1, 29,
              "expected `{` after `repeat ... step`, found `cube`");
  expectError("if (a) cube", 1, 8, "expected `{` after `if (...)`, found `cube`");
  expectError("if (a) {} else cube", 1, 16, "expected `{` or `if` after `else`, found `cube`");
  expectError("if (a) {} else if (b) cube", 1, 23, "expected `{` after `if (...)`, found `cube`");
  expectError("def f(a) cube", 1, 10, "expected `{` after `def f`, found `cube`");
  expectError("polyhedron face", 1, 12, "expected `{` after `polyhedron`, found `face`");
}

TEST(ParserStatementErrors, If) {
  expectError("if a < 1 {}", 1, 4, "expected `(` after `if`, found `a`");
  expectError("if\n", 1, 3, "expected `(` after `if`, found end of file");
  expectError("if () {}", 1, 5, "expected an expression after `if (`, found `)`");
  expectError("if (a b) {}", 1, 7, "expected `)` in the condition of `if`, found `b`");
  EXPECT_EQ(errorOf("if a {}").notes.at(0),
            "note: usage: if (CONDITION) { statements } [else if (CONDITION) { ... }] "
            "[else { statements }]");
}

TEST(ParserStatementErrors, ElseWithoutIf) {
  const Diagnostic diagnostic = errorOf("cube\nelse { sphere }");
  EXPECT_EQ(diagnostic.message, "`else` without `if`");
  EXPECT_EQ(diagnostic.location.line, 2u);
  EXPECT_EQ(diagnostic.location.column, 1u);
  ASSERT_EQ(diagnostic.notes.size(), 1u);
  EXPECT_EQ(diagnostic.notes[0], "note: an `else` must follow the `}` of an `if (...) { ... }` block");
  expectError("if (a) {} else {} else {}", 1, 19, "`else` without `if`");
  expectError("if (a) { cube else {} }", 1, 15, "`else` without `if`");
}

TEST(ParserStatementErrors, UnclosedBraceForEveryBlockKind) {
  const std::string never = "`{` opened here is never closed";
  expectError("repeat i from 0 to 1 {\n cube\n", 1, 22, never);
  expectError("if (a) {\n cube\n", 1, 8, never);
  expectError("if (a) { } else {\n cube\n", 1, 17, never);
  expectError("if (a) { } else if (b) {\n cube\n", 1, 24, never);
  expectError("union {\n cube\n", 1, 7, never);
  expectError("intersection{", 1, 13, never);
  expectError("difference {", 1, 12, never);
  expectError("polyhedron {\n face 1 0 0 1 0 0\n", 1, 12, never);
  expectError("def f(a) {\n", 1, 10, never);
  EXPECT_EQ(errorOf("if (a) { } else if (b) {\n cube\n").notes.at(0),
            "note: the file ends at line 2 inside `else if`; add a `}` to close it");
  EXPECT_EQ(errorOf("repeat k from 0 to 1 {\n").notes.at(0),
            "note: the file ends at line 1 inside `repeat k`; add a `}` to close it");
  EXPECT_EQ(errorOf("if (a) { } else {\n").notes.at(0),
            "note: the file ends at line 1 inside `else`; add a `}` to close it");
}

TEST(ParserStatementErrors, DefinitionParameters) {
  expectError("def f(a b) {}", 1, 9, "expected `,` or `)` in the parameters of `def f`, found `b`");
  expectError("def f(a,) {}", 1, 9, "`def f` expects a parameter name, found `)`");
  expectError("def f(1) {}", 1, 7, "`def f` expects a parameter name, found `1`");
  expectError("def f(a,\n", 1, 6, "`(` opened here is never closed");
  const Diagnostic duplicate = errorOf("def f(a, b, a) {}");
  EXPECT_EQ(duplicate.message, "parameter `a` of `def f` is declared twice");
  EXPECT_EQ(duplicate.location.column, 13u);
  ASSERT_EQ(duplicate.notes.size(), 1u);
  EXPECT_EQ(duplicate.notes[0], "note: first declared at line 1, column 7");
}

TEST(ParserStatementErrors, UseArguments) {
  expectError("use f(1 2)", 1, 9, "expected `,` or `)` in the arguments of `use f`, found `2`");
  expectError("use f(1,)", 1, 9, "expected an expression in the arguments of `use`, found `)`");
  expectError("use f(cube)", 1, 7, "`cube` is a keyword, not a name");
  expectError("use (1)", 1, 5, "`use` expects a name, found `(1)`");
}

TEST(ParserStatementErrors, FileNames) {
  expectError("include file.sdl", 1, 9, "`include` expects a quoted file name, found `file.sdl`");
  expectError("include", 1, 8, "`include` expects a quoted file name, found end of file");
  expectError("mesh\n", 1, 5, "`mesh` expects a file name, found end of file");
  expectError("mesh {", 1, 6, "`mesh` expects a file name, found `{`");
  expectError("mesh\ncube", 2, 1, "`mesh` expects a file name, found `cube`");
  EXPECT_EQ(errorOf("mesh cube").notes.back(),
            "note: `cube` is a keyword; a file of that name must be quoted: \"cube\"");
  expectError("makePixmap {", 1, 12, "`makePixmap` expects a pixmap index, found `{`");
  // A file name is also a name: with the index forgotten it is read as the index.
  const Diagnostic forgotten = errorOf("makePixmap neat.bmp");
  EXPECT_EQ(forgotten.message, "`makePixmap` expects a file name, found end of file");
  EXPECT_EQ(forgotten.notes.back(),
            "note: `neat.bmp` at line 1, column 12 was read as the pixmap index; is the index "
            "missing?");
  expectError("makePixmap 1\n", 1, 13, "`makePixmap` expects a file name, found end of file");
}

TEST(ParserStatementErrors, UnterminatedString) {
  const Diagnostic diagnostic = errorOf("cube\ninclude \"parts.sdl\ncube\n");
  EXPECT_EQ(diagnostic.message, "unterminated string: the `\"` has no closing `\"` on its line");
  EXPECT_EQ(diagnostic.location.line, 2u);
  EXPECT_EQ(diagnostic.location.column, 9u);  // the opening quote
  expectError("mesh \"a.obj", 1, 6, "unterminated string: the `\"` has no closing `\"` on its line");
  expectError("mesh \"a.obj\\\"\r\n", 1, 6,
              "unterminated string: the `\"` has no closing `\"` on its line");
}

TEST(ParserStatementErrors, Polyhedron) {
  expectError("polyhedron { face 1 0 0 1 0 }", 1, 29, "`face` expects 6 numbers, found `}`");
  const Diagnostic unknown = errorOf("polyhedron {\n  face 1 0 0 1 0 0\n  fase 0 1 0 0 1 0\n}");
  EXPECT_EQ(unknown.message, "unknown polyhedron item `fase` (expected `face`)");
  EXPECT_EQ(unknown.location.line, 3u);
  EXPECT_EQ(unknown.location.column, 3u);
  ASSERT_EQ(unknown.notes.size(), 2u);
  EXPECT_EQ(unknown.notes[1], "note: did you mean `face`?");
  const Diagnostic forgotten = errorOf("polyhedron { face 1 0 0 1 0 0\ncube");
  EXPECT_EQ(forgotten.notes.back(),
            "note: `cube` is a statement: is the `}` missing for the polyhedron's `{` at line 1?");
  expectError("polyhedron { face 1 0 0 1 0 0 1 }", 1, 31,
              "expected `face` or `}` in the polyhedron, found `1`");
}

TEST(ParserStatementErrors, ADanglingKeywordBeforeTheNextStatement) {
  // testscene2.dat: `texture` with its number forgotten, then the next statement.
  const Diagnostic diagnostic = errorOf("texture \r\nlight 1 2 3 1 1 1\r\n");
  EXPECT_EQ(diagnostic.message, "`texture` expects 1 number, found `light`");
  EXPECT_EQ(diagnostic.location.line, 2u);
  EXPECT_EQ(diagnostic.location.column, 1u);
  EXPECT_EQ(diagnostic.notes.at(0), "note: usage: texture n");
}

TEST(ParserStatementErrors, UnknownStatementsOfOtherDialects) {
  expectError("push\n\textrudes hlArch2.dat\npop", 2, 2, "unknown statement `extrudes`");
  EXPECT_EQ(errorOf("taperedTub 1.0 .05").notes.at(0), "note: did you mean `taperedTube`?");
  EXPECT_EQ(errorOf("repaet i from 0 to 1 {}").notes.at(0), "note: did you mean `repeat`?");
  EXPECT_EQ(errorOf("incude \"a\"").notes.at(0), "note: did you mean `include`?");
  EXPECT_EQ(errorOf("Union { }").notes.at(0),
            "note: did you mean `union`? (keywords are case-sensitive)");
}

TEST(ParserStatementErrors, StrayParenthesisAfterACommand) {
  const Diagnostic diagnostic = errorOf("scale 1 2 3 (4)");
  EXPECT_EQ(diagnostic.message, "unexpected `(`, expected a statement");
  EXPECT_EQ(diagnostic.location.column, 13u);
  ASSERT_EQ(diagnostic.notes.size(), 1u);
  EXPECT_EQ(diagnostic.notes[0], "note: `scale` at line 1 takes exactly 3 numbers");
}

TEST(ParserStatementErrors, FullFormattedMessage) {
  try {
    parseText("repeat i from 0 to 10 {\r\n  translate (i * 2 0 0\r\n}\r\n", "scene.sdl");
    FAIL() << "expected a SourceError";
  } catch (const SourceError& failure) {
    EXPECT_EQ(formatDiagnostic(failure.diagnostic()),
              "scene.sdl:2:20: error: expected `)`, found `0`\n"
              "  translate (i * 2 0 0\n"
              "                   ^\n"
              "note: to close the `(` at line 2, column 13\n"
              "note: parentheses hold one expression: write (1 - 2) for a difference, or "
              "separate arguments as 1 -2 without parentheses\n");
  }
}

}  // namespace
}  // namespace hillray
