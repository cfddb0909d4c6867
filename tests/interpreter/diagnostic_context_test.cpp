// The notes that say which `use` and `include` statements led to an error, and the names bound
// before a scene runs (-D, clock).
#include "tests/interpreter/interpreter_test_support.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace hillray {
namespace {

using testing_support::errorOf;
using testing_support::run;

std::vector<std::string> contextOf(const SourceError& error) {
  std::vector<std::string> lines;
  for (const ContextNote& note : error.diagnostic().context) lines.push_back(formatContextNote(note));
  return lines;
}

TEST(DiagnosticContext, UseChainInnermostFirst) {
  const std::string text =
      "def leg {\n"
      "  scale 1 0 1\n"
      "}\n"
      "def table {\n"
      "  use leg\n"
      "}\n"
      "cube\n"
      "use table\n";
  try {
    run(text);
    ADD_FAILURE() << "no error";
  } catch (const SourceError& error) {
    EXPECT_EQ(error.diagnostic().location.line, 2u);
    EXPECT_EQ(contextOf(error), (std::vector<std::string>{"note: in `use leg` at test.sdl:5:3",
                                                          "note: in `use table` at test.sdl:8:1"}));
    EXPECT_NE(std::string(error.what()).find("^\nnote: in `use leg` at test.sdl:5:3\n"
                                             "note: in `use table` at test.sdl:8:1\n"),
              std::string::npos)
        << error.what();
  }
}

TEST(DiagnosticContext, AnErrorAtTheUseItselfHasNoNoteForIt) {
  try {
    run("def a(x) { cube }\nuse a\n");
    ADD_FAILURE() << "no error";
  } catch (const SourceError& error) {
    EXPECT_TRUE(error.diagnostic().context.empty());
  }
}

TEST(DiagnosticContext, ALongChainIsCut) {
  std::string text = "def d0 { pop }\n";
  for (int i = 1; i < 30; ++i) {
    text += "def d" + std::to_string(i) + " { use d" + std::to_string(i - 1) + " }\n";
  }
  text += "use d29\n";
  try {
    run(text);
    ADD_FAILURE() << "no error";
  } catch (const SourceError& error) {
    const std::vector<std::string> lines = contextOf(error);
    ASSERT_EQ(lines.size(), maxContextNotes);
    EXPECT_EQ(lines[0], "note: in `use d0` at test.sdl:2:10");
    EXPECT_EQ(lines[maxContextNotes - 2], "note: (21 more `use` and `include` steps)");
    EXPECT_EQ(lines.back(), "note: in `use d29` at test.sdl:31:1");
  }
}

TEST(DiagnosticContext, IncludeChainAndItsFilesOutliveTheEvaluation) {
  testing_support::ScratchDirectory directory("hillray-context-test");
  std::ofstream(directory.path() / "legs.sdl") << "def leg {\n  rotate 30 0 0 0\n}\n";
  std::ofstream(directory.path() / "table.sdl") << "include \"legs.sdl\"\ndef table { use leg }\n";
  std::ofstream(directory.path() / "scene.sdl") << "cube\ninclude \"table.sdl\"\nuse table\n";
  const ast::Program program = parseFile(directory.path() / "scene.sdl");
  try {
    evaluate(program);
    ADD_FAILURE() << "no error";
  } catch (const SourceError& error) {
    // Located in legs.sdl, whose program the evaluation held: still readable here.
    const Diagnostic& diagnostic = error.diagnostic();
    ASSERT_NE(diagnostic.location.file, nullptr);
    EXPECT_EQ(diagnostic.location.file->lineText(diagnostic.location.line), "  rotate 30 0 0 0");
    const std::string table = (directory.path() / "table.sdl").string();
    const std::string scene = (directory.path() / "scene.sdl").string();
    EXPECT_EQ(contextOf(error), (std::vector<std::string>{"note: in `use leg` at " + table + ":2:13",
                                                          "note: in `use table` at " + scene + ":3:1"}));
  }
  // A parse error in an included file: every error, each with its include note.
  std::ofstream(directory.path() / "broken.sdl") << "teapot2\nsphere 1\n";
  std::ofstream(directory.path() / "main.sdl") << "cube\n  include \"broken.sdl\"\n";
  try {
    evaluate(parseFile(directory.path() / "main.sdl"));
    ADD_FAILURE() << "no error";
  } catch (const SourceError& error) {
    ASSERT_EQ(error.diagnostics().size(), 2u);
    const std::string main = (directory.path() / "main.sdl").string();
    for (const Diagnostic& diagnostic : error.diagnostics()) {
      ASSERT_EQ(diagnostic.context.size(), 1u);
      EXPECT_EQ(formatContextNote(diagnostic.context[0]), "note: included from " + main + ":2:3");
    }
  }
}

TEST(PredefinedNames, BoundBeforeTheSceneAndKeptByATopLevelLet) {
  EvaluationOptions options;
  options.predefinedNames = {{"r", 2.0}};
  // The scene's own top-level `let r` is the value when the command line gives none.
  const std::string text = "let r = 1\ntranslate r 0 0 sphere\n";
  EXPECT_EQ(run(text).scene().objects[0].worldFromObject.applyToPoint(Point3(0.0)).x, 1.0);
  EXPECT_EQ(run(text, options).scene().objects[0].worldFromObject.applyToPoint(Point3(0.0)).x, 2.0);
  // Inside a block a `let` shadows it as any name.
  const auto inner = run("if (1) { let r = 5 push translate r 0 0 sphere pop }\ntranslate r 0 0 cube\n", options);
  EXPECT_EQ(inner.scene().objects[0].worldFromObject.applyToPoint(Point3(0.0)).x, 5.0);
  EXPECT_EQ(inner.scene().objects[1].worldFromObject.applyToPoint(Point3(0.0)).x, 2.0);
  // The top-level let's value is still checked.
  EXPECT_EQ(errorOf("let r = 1/0\n", options).message, "division by zero");
}

TEST(PredefinedNames, ClockIsZeroUnlessGiven) {
  EXPECT_EQ(run("translate clock 0 0 sphere\n").scene().objects[0].worldFromObject.applyToPoint(Point3(0.0)).x, 0.0);
  EvaluationOptions options;
  options.predefinedNames = {{"clock", 0.25}};
  const auto given = run("let clock = 0.5\ntranslate (4 * clock) 0 0 sphere\n", options);
  EXPECT_EQ(given.scene().objects[0].worldFromObject.applyToPoint(Point3(0.0)).x, 1.0);
  // Without the command line, a scene may set its own clock like any name.
  EXPECT_EQ(run("let clock = 0.5\ntranslate (4 * clock) 0 0 sphere\n").scene().objects[0].worldFromObject.applyToPoint(Point3(0.0)).x, 2.0);
}

}  // namespace
}  // namespace hillray
