// Tokens: comments, white space and line ends, numbers, identifiers and keyword boundaries.

#include "grammar/parser.hpp"
#include "tests/grammar/grammar_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>

namespace hillray {
namespace {

const ast::Command& commandAt(const ast::Program& program, std::size_t index) {
  return ast::get<ast::Command>(program.statements.at(index));
}

double onlyNumber(const std::string& text) {
  const ast::Program program = parseText("exponent " + text, "n.sdl");
  const ast::Command& command = commandAt(program, 0);
  EXPECT_EQ(command.arguments.size(), 1u);
  return grammar_test::numberOf(command.arguments.at(0));
}

using grammar_test::errorOf;

TEST(LexerComments, CommentRunsToEndOfLine) {
  const ast::Program program = parseText("cube ! sphere here is ignored\nsphere\n", "c.sdl");
  ASSERT_EQ(program.statements.size(), 2u);
  EXPECT_EQ(commandAt(program, 0).keyword, ast::Keyword::cube);
  EXPECT_EQ(commandAt(program, 1).keyword, ast::Keyword::sphere);
  EXPECT_EQ(commandAt(program, 1).location.line, 2u);
}

TEST(LexerComments, CommentGluedToAWord) {
  const ast::Program program = parseText("def cube1 { cube }\nuse cube1!The center\ncube", "g.sdl");
  ASSERT_EQ(program.statements.size(), 3u);
  EXPECT_EQ(ast::get<ast::Use>(program.statements[1]).name, "cube1");
  EXPECT_EQ(commandAt(program, 2).location.line, 3u);
}

TEST(LexerComments, CommentGluedToANumber) {
  const ast::Program program = parseText("translate 1 2 3!moved\n", "g.sdl");
  EXPECT_EQ(grammar_test::numberOf(commandAt(program, 0).arguments.at(2)), 3.0);
}

TEST(LexerComments, Latin1AndOtherBytesInComments) {
  using namespace std::string_literals;
  const std::string text = "! \x96 myScene1.dat \xe9t\xe9 \xff\xfe\x00 end\r\ncube ! caf\xe9\r\n"s;
  ASSERT_EQ(text.size(), 43u);
  const ast::Program program = parseText(text, "latin1.sdl");
  ASSERT_EQ(program.statements.size(), 1u);
  EXPECT_EQ(commandAt(program, 0).location.line, 2u);
  EXPECT_EQ(commandAt(program, 0).location.column, 1u);
}

TEST(LexerComments, CommentAtEndOfFileWithoutLineEnd) {
  const ast::Program program = parseText("cube !last", "e.sdl");
  EXPECT_EQ(program.statements.size(), 1u);
}

TEST(LexerComments, EmptyAndCommentOnlyFiles) {
  EXPECT_TRUE(parseText("", "e.sdl").statements.empty());
  EXPECT_TRUE(parseText("!only a comment", "e.sdl").statements.empty());
  EXPECT_TRUE(parseText(" \t\r\n\r\n", "e.sdl").statements.empty());
}

TEST(LexerLineEnds, CrlfLinesAndColumns) {
  const ast::Program program = parseText("push\r\n\ttranslate 1 2 3\r\n  cube\r\n", "crlf.sdl");
  ASSERT_EQ(program.statements.size(), 3u);
  EXPECT_EQ(commandAt(program, 1).location.line, 2u);
  EXPECT_EQ(commandAt(program, 1).location.column, 2u);
  EXPECT_EQ(commandAt(program, 1).arguments[2].location.column, 16u);
  EXPECT_EQ(commandAt(program, 2).location.line, 3u);
  EXPECT_EQ(commandAt(program, 2).location.column, 3u);
}

TEST(LexerLineEnds, MixedCrlfAndBareLf) {
  // stacked_cubes.dat mixes them.
  const ast::Program program = parseText("push\r\npop\nsphere\r\n\ncube", "mixed.sdl");
  ASSERT_EQ(program.statements.size(), 4u);
  EXPECT_EQ(commandAt(program, 1).location.line, 2u);
  EXPECT_EQ(commandAt(program, 2).location.line, 3u);
  EXPECT_EQ(commandAt(program, 3).location.line, 5u);
}

TEST(LexerLineEnds, CommentEndingInCrlfDoesNotSwallowNextLine) {
  const ast::Program program = parseText("! note\r\ncube\r\n", "c.sdl");
  ASSERT_EQ(program.statements.size(), 1u);
  EXPECT_EQ(commandAt(program, 0).location.line, 2u);
}

TEST(LexerLineEnds, ErrorColumnsOnCrlfInput) {
  const Diagnostic diagnostic = errorOf("push\r\n\r\n  cubez\r\n");
  EXPECT_EQ(diagnostic.location.line, 3u);
  EXPECT_EQ(diagnostic.location.column, 3u);
}

TEST(LexerNumbers, AllForms) {
  EXPECT_DOUBLE_EQ(onlyNumber(".7"), 0.7);
  EXPECT_DOUBLE_EQ(onlyNumber("-3"), -3.0);
  EXPECT_DOUBLE_EQ(onlyNumber("1e-3"), 0.001);
  EXPECT_DOUBLE_EQ(onlyNumber("+2"), 2.0);
  EXPECT_DOUBLE_EQ(onlyNumber("3."), 3.0);
  EXPECT_DOUBLE_EQ(onlyNumber("-.5e+2"), -50.0);
  EXPECT_DOUBLE_EQ(onlyNumber("1E3"), 1000.0);
  EXPECT_DOUBLE_EQ(onlyNumber("0.0"), 0.0);
  EXPECT_DOUBLE_EQ(onlyNumber("007"), 7.0);
  EXPECT_DOUBLE_EQ(onlyNumber("+.25"), 0.25);
  EXPECT_DOUBLE_EQ(onlyNumber("1.5e2"), 150.0);
  EXPECT_DOUBLE_EQ(onlyNumber("1.e2"), 100.0);
  EXPECT_DOUBLE_EQ(onlyNumber("-0"), 0.0);
}

TEST(LexerNumbers, UnderflowBecomesZero) {
  EXPECT_EQ(onlyNumber("1e-400"), 0.0);
  EXPECT_EQ(onlyNumber("-1e-400"), 0.0);
  EXPECT_TRUE(std::signbit(onlyNumber("-1e-400")));
}

TEST(LexerNumbers, OverflowIsAnError) {
  const Diagnostic diagnostic = errorOf("scale 1 1e999 1");
  EXPECT_EQ(diagnostic.location.line, 1u);
  EXPECT_EQ(diagnostic.location.column, 9u);
  EXPECT_EQ(diagnostic.message, "number out of range: `1e999` is too large for a double");
  EXPECT_NE(errorOf("exponent -1e99999999999999999999999").message.find("number out of range"),
            std::string::npos);
}

TEST(LexerNumbers, NumberLocations) {
  const ast::Program program = parseText("light 20 60 30 .7 .7 .7", "l.sdl");
  const ast::Command& light = commandAt(program, 0);
  ASSERT_EQ(light.arguments.size(), 6u);
  const unsigned columns[] = {7, 10, 13, 16, 19, 22};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(light.arguments[i].location.line, 1u);
    EXPECT_EQ(light.arguments[i].location.column, columns[i]) << i;
    EXPECT_EQ(light.arguments[i].location.file, program.files.at(0).get());
  }
}

TEST(LexerNumbers, MalformedNumbersAreNotNumbers) {
  for (const char* bad : {"1.2.3", "1e", "3x", ".", "-", "--1", "1e+", "1,5", "2e-x", "1-2"}) {
    const Diagnostic diagnostic = errorOf(std::string("exponent ") + bad);
    EXPECT_EQ(diagnostic.location.column, 10u) << bad;
    EXPECT_EQ(diagnostic.message, std::string("`exponent` expects 1 number, found `") + bad + "`")
        << bad;
  }
}

TEST(LexerNumbers, AWordThatIsNotANumberIsAName) {
  // `e5` is not a number (no digit before the exponent) but a name.
  const ast::Program program = parseText("exponent e5", "n.sdl");
  EXPECT_EQ(ast::formatExpression(commandAt(program, 0).arguments.at(0)), "e5");
  EXPECT_TRUE(std::holds_alternative<ast::NameReference>(commandAt(program, 0).arguments[0].node));
}

TEST(LexerNumbers, NumbersMayTouchBracesAndComments) {
  const ast::Program program = parseText("def a{scale 1 2 3}", "b.sdl");
  const auto& definition = ast::get<ast::Definition>(program.statements.at(0));
  ASSERT_EQ(definition.body.size(), 1u);
}

TEST(LexerComments, CommentsBetweenAStatementsParts) {
  const ast::Program program =
      parseText("def a ! the name\n! more\n{ ! open\n cube ! shape\n} use ! which\n a", "c.sdl");
  ASSERT_EQ(program.statements.size(), 2u);
  EXPECT_EQ(ast::get<ast::Definition>(program.statements[0]).body.size(), 1u);
  EXPECT_EQ(ast::get<ast::Use>(program.statements[1]).name, "a");
}

TEST(LexerNumbers, ConversionIgnoresTheCLocale) {
  // std::from_chars never consults the locale; this just pins the decimal point behaviour.
  EXPECT_DOUBLE_EQ(onlyNumber("2.5"), 2.5);
}

TEST(LexerIdentifiers, KeywordPrefixesAreIdentifiers) {
  const ast::Program program =
      parseText("def cube1 { cube } def cubes { sphere } def push.x { pop } def use_it { push }\n"
                "use cube1 use cubes use push.x use use_it",
                "k.sdl");
  ASSERT_EQ(program.statements.size(), 8u);
  EXPECT_EQ(ast::get<ast::Definition>(program.statements[0]).name, "cube1");
  EXPECT_EQ(ast::get<ast::Definition>(program.statements[1]).name, "cubes");
  EXPECT_EQ(ast::get<ast::Definition>(program.statements[2]).name, "push.x");
  EXPECT_EQ(ast::get<ast::Definition>(program.statements[3]).name, "use_it");
  EXPECT_EQ(ast::get<ast::Use>(program.statements[7]).name, "use_it");
}

TEST(LexerIdentifiers, KeywordPrefixStatementIsUnknown) {
  EXPECT_EQ(errorOf("cubes").message, "unknown statement `cubes`");
  EXPECT_EQ(errorOf("specularExponents 1").message, "unknown statement `specularExponents`");
  EXPECT_EQ(errorOf("cube.x").message, "unknown statement `cube.x`");
  EXPECT_EQ(errorOf("pushpop").message, "unknown statement `pushpop`");
}

TEST(LexerIdentifiers, KeywordsAreCaseSensitive) {
  const Diagnostic diagnostic = errorOf("Cube");
  EXPECT_EQ(diagnostic.message, "unknown statement `Cube`");
  ASSERT_EQ(diagnostic.notes.size(), 1u);
  EXPECT_EQ(diagnostic.notes[0], "note: did you mean `cube`? (keywords are case-sensitive)");
}

TEST(LexerIdentifiers, SpecularIsNotAPrefixOfSpecularExponent) {
  const ast::Program program = parseText("specular 1 1 1 specularExponent 5", "s.sdl");
  ASSERT_EQ(program.statements.size(), 2u);
  EXPECT_EQ(commandAt(program, 0).keyword, ast::Keyword::specular);
  EXPECT_EQ(commandAt(program, 1).keyword, ast::Keyword::specularExponent);
}

}  // namespace
}  // namespace hillray
