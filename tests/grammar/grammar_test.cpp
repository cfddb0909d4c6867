// The grammar as a whole: PEGTL's analysis, robustness (deep nesting, huge input) and the
// real scene files of Hill's course.

#include "grammar/parser.hpp"
#include "grammar/rules.hpp"
#include "tests/support/files.hpp"

#include <tao/pegtl/contrib/analyze.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <iterator>
#include <filesystem>
#include <string>
#include <variant>

namespace hillray {
namespace {

Diagnostic errorOf(const std::string& text, const std::string& name = "scene.sdl") {
  try {
    parseText(text, name);
  } catch (const SourceError& failure) {
    return failure.diagnostic();
  }
  ADD_FAILURE() << "expected a SourceError";
  return {};
}

TEST(GrammarAnalysis, AnalyzeFindsNoProblems) {
  EXPECT_EQ(tao::pegtl::analyze<grammar::program>(1), 0u);
}

std::string nestedDefinitions(std::size_t depth, bool closed) {
  std::string text;
  for (std::size_t i = 0; i < depth; ++i) text += "def x" + std::to_string(i) + " { ";
  text += "cube ";
  if (closed) {
    for (std::size_t i = 0; i < depth; ++i) text += "} ";
  }
  return text;
}

TEST(GrammarRobustness, NestingUpToTheLimitParses) {
  const ast::Program program = parseText(nestedDefinitions(256, true), "deep.sdl");
  ASSERT_EQ(program.statements.size(), 1u);
  const ast::Statement* statement = &program.statements[0];
  std::size_t depth = 0;
  while (const auto* definition = ast::getIf<ast::Definition>(*statement)) {
    ++depth;
    ASSERT_EQ(definition->body.size(), 1u);
    statement = &definition->body[0];
  }
  EXPECT_EQ(depth, 256u);
}

TEST(GrammarRobustness, NestingBeyondTheLimitIsAnError) {
  const Diagnostic diagnostic = errorOf(nestedDefinitions(100000, false));
  EXPECT_EQ(diagnostic.message, "blocks are nested too deeply (more than 256 levels of `{`)");
  EXPECT_EQ(diagnostic.location.line, 1u);
  // The 257th `{`: each "def xN { " before it is 8 + digits(N) bytes long.
  std::size_t column = 1;
  for (std::size_t i = 0; i < 256; ++i) column += 8 + std::to_string(i).size();
  column += 9;  // "def x256 " up to its `{`
  EXPECT_EQ(diagnostic.location.column, column);
  ASSERT_EQ(diagnostic.notes.size(), 1u);
  EXPECT_EQ(diagnostic.notes[0], "note: the outermost open block is the `{` at line 1 (def x0)");
}

TEST(GrammarRobustness, DeepCameraInsideDefinitionsCounts) {
  std::string text;
  for (int i = 0; i < 256; ++i) text += "def a {\n";
  text += "camera {";
  const Diagnostic diagnostic = errorOf(text);
  EXPECT_EQ(diagnostic.location.line, 257u);
  EXPECT_EQ(diagnostic.location.column, 8u);
}

TEST(GrammarRobustness, ManyBracesOrClosersFailFast) {
  EXPECT_EQ(errorOf(std::string(1000000, '{')).location.column, 1u);
  EXPECT_EQ(errorOf(std::string(1000000, '}')).message, "unexpected `}` with no open `{`");
}

TEST(GrammarRobustness, HugeInputIsLinear) {
  std::string text;
  const std::size_t count = 200000;
  for (std::size_t i = 0; i < count; ++i) text += "push translate 1 2 3 ! c\r\ncube pop\n";
  const auto start = std::chrono::steady_clock::now();
  const ast::Program program = parseText(text, "huge.sdl");
  const auto seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(program.statements.size(), 4 * count);
  const auto& last = ast::get<ast::Command>(program.statements.back());
  EXPECT_EQ(last.location.line, 2 * count);
  EXPECT_EQ(last.location.column, 6u);
  EXPECT_LT(seconds, 30.0);  // generous for a Debug build; quadratic would take hours
}

TEST(GrammarRobustness, HugeDefinitionBodyAndLongLines) {
  std::string text = "def big {";
  for (int i = 0; i < 100000; ++i) text += " sphere";
  text += "}" + std::string(1000000, ' ') + "! " + std::string(1000000, '\xe9');
  const ast::Program program = parseText(text, "big.sdl");
  EXPECT_EQ(ast::get<ast::Definition>(program.statements[0]).body.size(), 100000u);
}

TEST(GrammarRobustness, ErrorAtEndOfLargeInputIsLocated) {
  std::string text;
  for (int i = 0; i < 100000; ++i) text += "cube\n";
  text += "translate 1 2 cube\n";
  const Diagnostic diagnostic = errorOf(text);
  EXPECT_EQ(diagnostic.location.line, 100001u);
  EXPECT_EQ(diagnostic.location.column, 15u);
}

TEST(GrammarRobustness, AllSingleBytesAreHandled) {
  for (int byte = 0; byte < 256; ++byte) {
    const std::string text = "cube " + std::string(1, static_cast<char>(byte)) + " sphere";
    try {
      parseText(text, "b.sdl");
    } catch (const SourceError& failure) {
      EXPECT_EQ(failure.diagnostic().location.line, 1u) << byte;
      EXPECT_EQ(failure.diagnostic().location.column, 6u) << byte;
    }
  }
}

// ---- Expressions: nesting limits, no stack overflow -------------------------------------

TEST(GrammarRobustness, ParenthesesUpToTheLimitParse) {
  const std::string text = "translate " + std::string(256, '(') + "1" + std::string(256, ')') + " 0 0";
  const ast::Program program = parseText(text, "p.sdl");
  const auto& command = ast::get<ast::Command>(program.statements.at(0));
  EXPECT_EQ(ast::formatExpression(command.arguments.at(0)), "1");
  EXPECT_EQ(command.arguments[0].location.column, 267u);  // the `1`: parentheses are transparent
}

TEST(GrammarRobustness, DeepParenthesesAreAnErrorNotACrash) {
  const std::string text = "translate " + std::string(100000, '(') + "1" + std::string(100000, ')');
  const Diagnostic diagnostic = errorOf(text);
  EXPECT_EQ(diagnostic.message,
            "expression is nested too deeply (more than 256 levels of parentheses, unary "
            "operators and `^`)");
  EXPECT_EQ(diagnostic.location.column, 11u + 256u);  // the 257th `(`
  ASSERT_EQ(diagnostic.notes.size(), 1u);
  EXPECT_EQ(diagnostic.notes[0], "note: the outermost open `(` is at line 1, column 11");
}

TEST(GrammarRobustness, DeepUnaryPowerAndCallChainsAreErrors) {
  const std::string tooDeep = "expression is nested too deeply";
  EXPECT_EQ(errorOf("let x = " + std::string(100000, '-') + "1").message.find(tooDeep), 0u);
  EXPECT_EQ(errorOf("let x = " + std::string(100000, '!') + "1").message.find(tooDeep), 0u);
  std::string power = "let x = 2";
  for (int i = 0; i < 100000; ++i) power += "^2";
  EXPECT_EQ(errorOf(power).message.find(tooDeep), 0u);
  std::string calls = "let x = ";
  for (int i = 0; i < 100000; ++i) calls += "f(";
  EXPECT_EQ(errorOf(calls).message.find(tooDeep), 0u);
  EXPECT_EQ(errorOf("use f" + std::string(100000, '(')).message.find(tooDeep), 0u);
}

TEST(GrammarRobustness, LongOperatorChainsAreBoundedInDepth) {
  std::string sum = "let x = 1";
  for (int i = 0; i < 999; ++i) sum += "+1";
  EXPECT_NO_THROW(parseText(sum, "s.sdl"));  // a tree 1000 deep
  sum += "+1";
  const Diagnostic diagnostic = errorOf(sum);
  EXPECT_EQ(diagnostic.message,
            "expression is too deep (more than 1000 levels of operators and calls)");
  EXPECT_EQ(diagnostic.location.column, 8u + 2000u);  // the 1000th `+`: 2k + 8 for the kth
  std::string huge = "let x = 1";
  for (int i = 0; i < 100000; ++i) huge += " - 1";
  EXPECT_EQ(errorOf(huge).message.find("expression is too deep"), 0u);
}

TEST(GrammarRobustness, DeepestBlocksWithDeepestExpressionsParse) {
  // Both limits at once: the deepest stack the grammar can need.
  std::string text;
  for (int i = 0; i < 256; ++i) text += "repeat i from 0 to 1 {\n";
  text += "translate " + std::string(255, '(') + "-i" + std::string(255, ')') + " 0 0\n";
  for (int i = 0; i < 256; ++i) text += "}\n";
  EXPECT_NO_THROW(parseText(text, "deep.sdl"));
}

TEST(GrammarRobustness, LongElseIfChainsCountAsNesting) {
  std::string text = "if (a) {}";
  for (int i = 0; i < 100000; ++i) text += " else if (b) {}";
  const Diagnostic diagnostic = errorOf(text);
  EXPECT_EQ(diagnostic.message, "blocks are nested too deeply (more than 256 levels of `{`)");
  ASSERT_EQ(diagnostic.notes.size(), 2u);
  EXPECT_EQ(diagnostic.notes[1], "note: each `else if` nests one level deeper");
  std::string fine = "if (a) {}";
  for (int i = 0; i < 255; ++i) fine += " else if (b) {}";
  EXPECT_NO_THROW(parseText(fine + " else {}", "chain.sdl"));
}

TEST(GrammarRobustness, HugeInputWithExpressionsIsLinear) {
  std::string text = "def leg(a, b) { sphere }\n";
  const std::size_t count = 20000;
  for (std::size_t i = 0; i < count; ++i) {
    text += "let x = sqrt(i) * 2 - (3 ^ 2) / 4 ! c\nrotate (2*x + 1) 0 1 0 use leg(1, (2*x))\n";
  }
  const auto start = std::chrono::steady_clock::now();
  const ast::Program program = parseText(text, "huge.sdl");
  const auto seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(program.statements.size(), 3 * count + 1);
  EXPECT_LT(seconds, 30.0);  // generous for a Debug build; quadratic would take hours
}

// ---- Hill's real scene files ------------------------------------------------------------

const std::filesystem::path sceneDirectory = HILLRAY_SHARED_DIR "/corpus/hill/scenes";

struct CorpusExpectation {
  const char* file;
  // Empty: the file parses. Otherwise the error it stops at, and where.
  const char* error;
  unsigned line;
  unsigned column;
};

class GrammarCorpus : public ::testing::TestWithParam<CorpusExpectation> {};

TEST_P(GrammarCorpus, ParsesOrStopsAtItsKnownError) {
  if (!std::filesystem::is_directory(sceneDirectory)) {
    GTEST_SKIP() << "corpus directory " << sceneDirectory << " is absent";
  }
  const CorpusExpectation& expected = GetParam();
  const std::filesystem::path path = sceneDirectory / expected.file;
  if (std::string(expected.error).empty()) {
    EXPECT_NO_THROW(parseFile(path));
    return;
  }
  try {
    parseFile(path);
    FAIL() << expected.file << " parsed, expected it to stop at: " << expected.error;
  } catch (const SourceError& failure) {
    const Diagnostic& diagnostic = failure.diagnostic();
    EXPECT_EQ(diagnostic.message, expected.error);
    EXPECT_EQ(diagnostic.location.line, expected.line) << formatDiagnostic(diagnostic);
    EXPECT_EQ(diagnostic.location.column, expected.column) << formatDiagnostic(diagnostic);
    EXPECT_EQ(diagnostic.location.file->name, path.string());
  }
}

// Every file is in Hill's language or the course's (room2.dat's `taperedTube`, stacked_cubes*.dat's
// `extrude FILE`: sdl.md part 3), except testscene2.dat, which ends with a `texture` that has no
// number.
INSTANTIATE_TEST_SUITE_P(
    GrammarHillScenes, GrammarCorpus,
    ::testing::Values(
        CorpusExpectation{"myScene.dat", "", 0, 0}, CorpusExpectation{"bookScene.dat", "", 0, 0},
        CorpusExpectation{"room2.dat", "", 0, 0},
        CorpusExpectation{"scene1.txt", "", 0, 0},
        CorpusExpectation{"stacked_cubes.dat", "", 0, 0},
        CorpusExpectation{"stacked_cubes2.dat", "", 0, 0},
        CorpusExpectation{"testscene2.dat", "`texture` expects 1 number, found end of file", 8,
                          8}),
    [](const ::testing::TestParamInfo<CorpusExpectation>& info) {
      std::string name = info.param.file;
      for (char& c : name) {
        if (c == '.') c = '_';
      }
      return name;
    });

TEST(GrammarCorpusFiles, EveryFileInTheDirectoryIsCovered) {
  if (!std::filesystem::is_directory(sceneDirectory)) {
    GTEST_SKIP() << "corpus directory " << sceneDirectory << " is absent";
  }
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(sceneDirectory)) {
    if (entry.is_regular_file()) ++files;
  }
  EXPECT_EQ(files, 7u) << "a scene file was added: give it a GrammarCorpus expectation";
}

TEST(GrammarCorpusFiles, MySceneAst) {
  if (!std::filesystem::is_directory(sceneDirectory)) {
    GTEST_SKIP() << "corpus directory " << sceneDirectory << " is absent";
  }
  const ast::Program program = parseFile(sceneDirectory / "myScene.dat");
  ASSERT_EQ(program.statements.size(), 18u);
  const auto& cube1 = ast::get<ast::Definition>(program.statements[7]);
  EXPECT_EQ(cube1.name, "cube1");
  EXPECT_EQ(cube1.location.line, 9u);
  EXPECT_EQ(cube1.body.size(), 4u);
  const auto& use = ast::get<ast::Use>(program.statements[12]);
  EXPECT_EQ(use.name, "cube1");
  EXPECT_EQ(use.location.line, 22u);
  EXPECT_EQ(use.location.column, 25u);
}

TEST(GrammarCorpusFiles, Room2TexturesAndPixmaps) {
  if (!std::filesystem::is_directory(sceneDirectory)) {
    GTEST_SKIP() << "corpus directory " << sceneDirectory << " is absent";
  }
  // Up to the line before its `taperedTube` (line 171).
  const std::string text = testing_support::readFile(sceneDirectory / "room2.dat");
  std::size_t end = 0;
  for (int line = 0; line < 170; ++line) end = text.find('\n', end) + 1;
  const ast::Program program = parseText(text.substr(0, end) + "pop pop\n", "room2.dat");
  const auto& pixmap = ast::get<ast::MakePixmap>(program.statements.at(2));
  EXPECT_EQ(pixmap.path, "neat.bmp");
  EXPECT_EQ(pixmap.location.line, 3u);
  EXPECT_EQ(pixmap.pathLocation.column, 14u);
  EXPECT_EQ(ast::formatExpression(pixmap.index), "1");
  bool foundParameters = false;
  for (const ast::Statement& statement : program.statements) {
    const auto* command = ast::getIf<ast::Command>(statement);
    if (command != nullptr && command->keyword == ast::Keyword::parameters) {
      foundParameters = true;
      EXPECT_EQ(command->location.line, 149u);
      ASSERT_EQ(command->arguments.size(), 5u);
      EXPECT_EQ(ast::formatExpression(command->arguments[1]), "-1");
    }
  }
  EXPECT_TRUE(foundParameters);
}

}  // namespace
}  // namespace hillray
