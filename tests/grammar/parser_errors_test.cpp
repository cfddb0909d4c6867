// Syntax errors: each kind, with the exact location and message a user sees.

#include "grammar/parser.hpp"
#include "tests/grammar/grammar_test_support.hpp"

#include <gtest/gtest.h>

#include <string>

namespace hillray {
namespace {

using grammar_test::errorOf;
using grammar_test::expectError;

// Formatted while the error is alive: its diagnostic points into the source file, which
// the SourceError keeps alive (the Program that owned it is gone).
std::string formattedErrorOf(const std::string& text) {
  try {
    parseText(text, "scene.sdl");
  } catch (const SourceError& failure) {
    return formatDiagnostic(failure.diagnostic());
  }
  ADD_FAILURE() << "expected a SourceError for: " << text;
  return {};
}

TEST(ParserErrors, TooFewNumbers) {
  expectError("push\ncube\ntranslate cube", 3, 11, "`translate` expects 3 numbers, found `cube`");
  expectError("push\n\n  translate 1 cube", 3, 15, "`translate` expects 3 numbers, found `cube`");
  expectError("exponent }", 1, 10, "`exponent` expects 1 number, found `}`");
  expectError("light 1 2 3 4 5 {", 1, 17, "`light` expects 6 numbers, found `{`");
}

TEST(ParserErrors, TooFewNumbersHasUsageNote) {
  const Diagnostic diagnostic = errorOf("rotate 90 cube");
  ASSERT_EQ(diagnostic.notes.size(), 1u);
  EXPECT_EQ(diagnostic.notes[0], "note: usage: rotate angle ux uy uz");
}

TEST(ParserErrors, NumbersMissingAtEndOfFile) {
  // The caret goes just after the last thing written, not onto an empty line.
  expectError("scale 1 2", 1, 10, "`scale` expects 3 numbers, found end of file");
  expectError("cube\nscale 1 2\n", 2, 10, "`scale` expects 3 numbers, found end of file");
  expectError("cube\r\nscale 1 2\r\n\r\n", 2, 10, "`scale` expects 3 numbers, found end of file");
  expectError("scale 1 2 ! comment\n", 1, 20, "`scale` expects 3 numbers, found end of file");
}

TEST(ParserErrors, UnknownStatement) {
  expectError("push\n\n\n\n\n\ncubez", 7, 1, "unknown statement `cubez`");
  expectError("  teapots\n", 1, 3, "unknown statement `teapots`");
  expectError("def a {\n\tfoo 1 2\n}", 2, 2, "unknown statement `foo`");
  expectError("cube@", 1, 5, "unexpected `@`, expected a statement");
}

TEST(ParserErrors, UnknownStatementSuggestsAKeyword) {
  const Diagnostic close = errorOf("cubez");
  ASSERT_EQ(close.notes.size(), 1u);
  EXPECT_EQ(close.notes[0], "note: did you mean `cube`?");
  const Diagnostic far = errorOf("kettle");
  EXPECT_TRUE(far.notes.empty());
  const Diagnostic translat = errorOf("translat 1 2 3");
  ASSERT_EQ(translat.notes.size(), 1u);
  EXPECT_EQ(translat.notes[0], "note: did you mean `translate`?");
}

TEST(ParserErrors, TooManyNumbers) {
  const Diagnostic diagnostic = errorOf("cube\ntranslate 1 2 3 4");
  EXPECT_EQ(diagnostic.location.line, 2u);
  EXPECT_EQ(diagnostic.location.column, 17u);
  EXPECT_EQ(diagnostic.message, "unexpected number `4`, expected a statement");
  ASSERT_EQ(diagnostic.notes.size(), 1u);
  EXPECT_EQ(diagnostic.notes[0], "note: `translate` at line 2 takes exactly 3 numbers");
  expectError("-.5", 1, 1, "unexpected number `-.5`, expected a statement");
}

TEST(ParserErrors, UnclosedBraceNamesTheBrace) {
  expectError("cube\ndef table {\n  push\n  cube\n", 2, 11, "`{` opened here is never closed");
  expectError("def a\n{ cube", 2, 1, "`{` opened here is never closed");
  expectError("camera {\n eye 0 0 1\n", 1, 8, "`{` opened here is never closed");
  const Diagnostic diagnostic = errorOf("def table {\n  push\n");
  ASSERT_EQ(diagnostic.notes.size(), 1u);
  EXPECT_EQ(diagnostic.notes[0],
            "note: the file ends at line 2 inside `def table`; add a `}` to close it");
}

TEST(ParserErrors, UnclosedInnermostBraceIsReported) {
  expectError("def a {\n def b {\n  cube\n}\n", 1, 7, "`{` opened here is never closed");
  expectError("def a {\n def b {\n  cube\n", 2, 8, "`{` opened here is never closed");
}

TEST(ParserErrors, UnmatchedCloseBrace) {
  expectError("cube\n}", 2, 1, "unexpected `}` with no open `{`");
  expectError("def a { cube }}", 1, 15, "unexpected `}` with no open `{`");
}

TEST(ParserErrors, StrayOpenBrace) {
  const Diagnostic diagnostic = errorOf("cube {");
  EXPECT_EQ(diagnostic.location.column, 6u);
  EXPECT_EQ(diagnostic.message, "unexpected `{`, expected a statement");
}

TEST(ParserErrors, DefExpectsAName) {
  expectError("def {", 1, 5, "`def` expects a name, found `{`");
  expectError("def 3 {}", 1, 5, "`def` expects a name, found `3`");
  expectError("def", 1, 4, "`def` expects a name, found end of file");
  expectError("def\n\n", 1, 4, "`def` expects a name, found end of file");
}

TEST(ParserErrors, UseExpectsAName) {
  expectError("use 12", 1, 5, "`use` expects a name, found `12`");
  expectError("def a {use}", 1, 11, "`use` expects a name, found `}`");
}

TEST(ParserErrors, DefExpectsABrace) {
  expectError("def table push", 1, 11, "expected `{` after `def table`, found `push`");
  expectError("def table\n", 1, 10, "expected `{` after `def table`, found end of file");
}

TEST(ParserErrors, Camera) {
  expectError("camera eye 1 2 3", 1, 8, "expected `{` after `camera`, found `eye`");
  expectError("camera {\n  eye 0 0 5\n  foo 1\n}", 3, 3,
              "unknown camera setting `foo` (expected eye, look, up or viewAngle)");
  expectError("camera { 3 }", 1, 10,
              "expected a camera setting (eye, look, up or viewAngle), found `3`");
  expectError("camera { eye 0 0 }", 1, 18, "`eye` expects 3 numbers, found `}`");
  expectError("camera { viewAngle cube }", 1, 20, "`viewAngle` expects 1 number, found `cube`");
}

TEST(ParserErrors, CameraSuggestsASetting) {
  const Diagnostic diagnostic = errorOf("camera { viewangle 40 }");
  ASSERT_EQ(diagnostic.notes.size(), 1u);
  EXPECT_EQ(diagnostic.notes[0],
            "note: did you mean `viewAngle`? (keywords are case-sensitive)");
}

TEST(ParserErrors, ForgottenCameraBraceIsExplained) {
  const Diagnostic diagnostic = errorOf("camera { eye 0 0 5\ncube");
  EXPECT_EQ(diagnostic.location.line, 2u);
  EXPECT_EQ(diagnostic.message,
            "unknown camera setting `cube` (expected eye, look, up or viewAngle)");
  ASSERT_EQ(diagnostic.notes.size(), 1u);
  EXPECT_EQ(diagnostic.notes[0],
            "note: `cube` is a statement: is the `}` missing for the camera's `{` at line 1?");
  EXPECT_TRUE(errorOf("camera { fov 40 }").notes.empty());
}

TEST(ParserErrors, UnprintableBytesAreEscaped) {
  expectError(std::string("cube \x01\xe9", 7), 1, 6, "unexpected `\\x01\\xE9`, expected a statement");
  expectError("scale \xe9", 1, 7, "`scale` expects 3 numbers, found `\\xE9`");
}

TEST(ParserErrors, LongTokensAreShortened) {
  const Diagnostic diagnostic = errorOf("scale " + std::string(100, '9') + "x");
  EXPECT_EQ(diagnostic.message,
            "`scale` expects 3 numbers, found `" + std::string(40, '9') + "...`");
}

TEST(ParserErrors, FullFormattedMessage) {
  EXPECT_EQ(formattedErrorOf("push\r\n\ttranslate 1 cube\r\npop\r\n"),
            "scene.sdl:2:14: error: `translate` expects 3 numbers, found `cube`\n"
            "\ttranslate 1 cube\n"
            "\t            ^\n"
            "note: usage: translate dx dy dz\n");
  EXPECT_EQ(formattedErrorOf("def leg {\r\n  cube\r\n"),
            "scene.sdl:1:9: error: `{` opened here is never closed\n"
            "def leg {\n"
            "        ^\n"
            "note: the file ends at line 2 inside `def leg`; add a `}` to close it\n");
}

TEST(ParserErrors, WhatIsTheFormattedDiagnostic) {
  try {
    parseText("cubez", "w.sdl");
    FAIL();
  } catch (const SourceError& failure) {
    EXPECT_EQ(std::string(failure.what()), formatDiagnostic(failure.diagnostic()));
    EXPECT_EQ(failure.diagnostic().location.file->name, "w.sdl");
  }
}

}  // namespace
}  // namespace hillray
