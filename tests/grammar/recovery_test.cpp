// Error recovery: every error of a file reported, resumption points, the error limit; the
// byte order mark, curly quotes, a value alone (-D), and coloured diagnostics.
#include "grammar/diagnostic.hpp"
#include "grammar/parser.hpp"
#include "grammar/recovery.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hillray {
namespace {

std::vector<Diagnostic> errorsOf(const std::string& text) {
  try {
    parseText(text, "scene.sdl");
  } catch (const SourceError& failure) {
    return failure.diagnostics();
  }
  ADD_FAILURE() << "expected errors for: " << text;
  return {};
}

struct Place {
  unsigned line, column;
};

void expectPlaces(const std::vector<Diagnostic>& errors, const std::vector<Place>& places) {
  ASSERT_EQ(errors.size(), places.size());
  for (std::size_t i = 0; i < places.size(); ++i) {
    EXPECT_EQ(errors[i].location.line, places[i].line) << i << ": " << errors[i].message;
    EXPECT_EQ(errors[i].location.column, places[i].column) << i << ": " << errors[i].message;
  }
}

TEST(ParserRecovery, EveryErrorOfAThreeErrorFileIsReported) {
  const std::string text =
      "light 1 2 3 1 1 1\n"
      "translate 1 2\n"      // 1: two numbers, then `cube` at 3:1
      "cube\n"
      "def table {\n"
      "  cubes\n"            // 2: unknown statement inside a block
      "  sphere\n"
      "}\n"
      "use table\n"
      "rotate 30 0 1\n"      // 3: three numbers, then `push` at 10:1
      "push sphere pop\n";
  const std::vector<Diagnostic> errors = errorsOf(text);
  expectPlaces(errors, {{3, 1}, {5, 3}, {10, 1}});
  EXPECT_EQ(errors[0].message, "`translate` expects 3 numbers, found `cube`");
  EXPECT_EQ(errors[1].message, "unknown statement `cubes`");
  EXPECT_EQ(errors[2].message, "`rotate` expects 4 numbers, found `push`");
  // The SourceError's text holds all three, in order.
  try {
    parseText(text, "scene.sdl");
  } catch (const SourceError& failure) {
    const std::string all = failure.what();
    const auto first = all.find("scene.sdl:3:1: error:");
    const auto second = all.find("scene.sdl:5:3: error:");
    const auto third = all.find("scene.sdl:10:1: error:");
    EXPECT_LT(first, second);
    EXPECT_LT(second, third);
    EXPECT_NE(third, std::string::npos) << all;
  }
}

TEST(ParserRecovery, ABlockStillClosesAfterAnErrorInsideIt) {
  // The `}` ends the def although the error skipped the rest of its line; the statement after
  // the block is parsed (its own error found).
  const std::vector<Diagnostic> errors = errorsOf("def a { translate 1 2 }\nscale 1\ncube\n");
  expectPlaces(errors, {{1, 23}, {3, 1}});
}

TEST(ParserRecovery, BracesTheFailedStatementOpenedAreSkippedWhole) {
  // The repeat fails at its `{`; its block, `}` included, is skipped, so no stray `}` follows.
  const std::vector<Diagnostic> errors =
      errorsOf("repeat i from 0 to {\n  cube\n}\nsphere 3\n");
  expectPlaces(errors, {{1, 20}, {4, 8}});
}

TEST(ParserRecovery, CommentsAndStringsDoNotHideOrFakeAResumePoint) {
  // A `}` in a string or a comment does not close the def, so `cube` on the next line is
  // where parsing resumes, and the def's own `}` closes it.
  const std::vector<Diagnostic> errors =
      errorsOf("def a {\n  scale 1 \"}\" ! }\n  cube\n}\nteapot2\n");
  expectPlaces(errors, {{2, 11}, {5, 1}});
}

TEST(ParserRecovery, EachUnclosedBlockIsReportedOnce) {
  const std::vector<Diagnostic> errors = errorsOf("def a {\n cube\ndef b {\n sphere\n");
  expectPlaces(errors, {{3, 7}, {1, 7}});
  EXPECT_EQ(errors[0].message, "`{` opened here is never closed");
  EXPECT_EQ(errors[1].message, "`{` opened here is never closed");
}

TEST(ParserRecovery, StopsAfterTwentyErrors) {
  std::string text;
  for (int i = 0; i < 30; ++i) text += "translate 1\n";
  const std::vector<Diagnostic> errors = errorsOf(text);
  ASSERT_EQ(errors.size(), grammar::maxReportedErrors + 1);
  EXPECT_EQ(errors.back().message, "too many errors (more than 20): the rest of the file is not checked");
  EXPECT_EQ(errors.back().location.line, 22u);  // the 21st error: line 21's statement, at 22:1
}

TEST(ParserRecovery, AFileWithoutErrorsParsesAsBefore) {
  const ast::Program program = parseText("cube\ndef a { sphere }\nuse a\n", "scene.sdl");
  EXPECT_EQ(program.statements.size(), 3u);
}

TEST(ParserRecoveryResumePoint, Cases) {
  using grammar::resumePoint;
  // At a statement word that is the first on its line, after the error.
  EXPECT_EQ(resumePoint("scale 1 x\ncube\n", 0, 8), 10u);
  // Not at one in the middle of a line, nor inside a word (`cubes`), nor the error's own
  // token when the error is at the statement's start.
  EXPECT_EQ(resumePoint("scale 1 cube\n  cubes\n  sphere", 0, 8), 23u);
  EXPECT_EQ(resumePoint("teapot2\nteapot\n", 0, 0), 8u);
  // Before the `}` of the enclosing block; after a stray `}` at the statement's start.
  EXPECT_EQ(resumePoint("scale 1 }", 0, 8), 8u);
  EXPECT_EQ(resumePoint("} cube\nsphere", 0, 0), 7u);
  // `!x` inside parentheses is "not x", not a comment hiding the `{`.
  EXPECT_EQ(resumePoint("if (!x) y { cube }\nsphere", 0, 8), 19u);
  // No way forward at the end.
  EXPECT_EQ(resumePoint("cube", 4, 4), 4u);
}

TEST(ParserByteOrderMark, IsDroppedSoColumnsAreTheEditors) {
  const ast::Program program = parseText("\xEF\xBB\xBF" "cube\nsphere\n", "scene.sdl");
  EXPECT_EQ(program.statements.size(), 2u);
  const std::vector<Diagnostic> errors = errorsOf("\xEF\xBB\xBF" "teapot2\n");
  expectPlaces(errors, {{1, 1}});
  // Only at the start: elsewhere it is an unexpected character.
  EXPECT_EQ(errorsOf("cube\n\xEF\xBB\xBF" "sphere\n").size(), 1u);
}

TEST(ParserCurlyQuotes, AreExplained) {
  const std::vector<Diagnostic> include = errorsOf("include \xE2\x80\x9C" "a.sdl\xE2\x80\x9D\n");
  ASSERT_EQ(include.size(), 1u);
  ASSERT_EQ(include[0].notes.size(), 2u);
  EXPECT_EQ(include[0].notes[1],
            "note: `\xE2\x80\x9C` is a curly (typographic) quote: use straight quotes, \"like this\"");
  const std::vector<Diagnostic> single = errorsOf("\xE2\x80\x98" "cube\xE2\x80\x99\n");
  ASSERT_EQ(single.size(), 1u);
  ASSERT_FALSE(single[0].notes.empty());
  EXPECT_NE(single[0].notes.back().find("curly (typographic) quote"), std::string::npos);
  EXPECT_NE(single[0].notes.back().find("double quote"), std::string::npos);
}

TEST(ParserValueText, OneExpression) {
  const ParsedExpression parsed = parseExpressionText("2 * r + 1", "-D x");
  EXPECT_EQ(ast::formatExpression(parsed.expression), "((2 * r) + 1)");
  EXPECT_EQ(parsed.expression.location.file, parsed.file.get());
  for (const char* bad : {"", "1 +", "1 2", "cube"}) {
    EXPECT_THROW(parseExpressionText(bad, "-D x"), SourceError) << bad;
  }
  try {
    parseExpressionText("1 2", "-D x");
  } catch (const SourceError& error) {
    EXPECT_EQ(std::string(error.what()),
              "-D x:1:3: error: unexpected `2` after the value\n1 2\n  ^\n"
              "note: a value is one expression, as after `let NAME =`\n");
  }
}

TEST(DiagnosticColour, PaintsLocationSeverityCaretAndNotes) {
  SourceFile file{"scene.sdl", "cube 1\n"};
  Diagnostic diagnostic{Severity::error, SourceLocation{&file, 1, 6}, "unexpected", {"note: n"}};
  diagnostic.context.push_back(ContextNote{ContextNote::Kind::include, "", "main.sdl", 2, 1});
  const std::string plain = formatDiagnostic(diagnostic);
  EXPECT_EQ(plain, "scene.sdl:1:6: error: unexpected\ncube 1\n     ^\nnote: n\n"
                   "note: included from main.sdl:2:1\n");
  const std::string coloured = formatDiagnostic(diagnostic, DiagnosticStyle{true});
  EXPECT_EQ(coloured,
            "\x1b[1mscene.sdl:1:6:\x1b[0m \x1b[1;31merror:\x1b[0m \x1b[1munexpected\x1b[0m\n"
            "cube 1\n     \x1b[1;32m^\x1b[0m\n\x1b[1;36mnote:\x1b[0m n\n"
            "\x1b[1;36mnote:\x1b[0m included from main.sdl:2:1\n");
  diagnostic.severity = Severity::warning;
  EXPECT_NE(formatDiagnostic(diagnostic, DiagnosticStyle{true}).find("\x1b[1;35mwarning:"),
            std::string::npos);
}

}  // namespace
}  // namespace hillray
