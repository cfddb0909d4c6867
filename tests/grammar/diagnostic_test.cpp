// formatDiagnostic's exact layout, SourceError, and SourceFile::lineText.

#include "grammar/diagnostic.hpp"
#include "grammar/source.hpp"

#include <gtest/gtest.h>

namespace hillray {
namespace {

TEST(DiagnosticSourceFile, LineTextHandlesLfCrlfAndThePastEnd) {
  const SourceFile file{"f.sdl", "first\r\nsecond\nthird\r\n\r\nlast"};
  EXPECT_EQ(file.lineText(1), "first");
  EXPECT_EQ(file.lineText(2), "second");
  EXPECT_EQ(file.lineText(3), "third");
  EXPECT_EQ(file.lineText(4), "");
  EXPECT_EQ(file.lineText(5), "last");
  EXPECT_EQ(file.lineText(6), "");
  EXPECT_EQ(file.lineText(0), "");
  EXPECT_EQ((SourceFile{"e", ""}.lineText(1)), "");
}

TEST(DiagnosticFormat, ErrorWithCaret) {
  const SourceFile file{"scene.sdl", "push\ntranslate 1 2 cube\npop\n"};
  const Diagnostic diagnostic{Severity::error, SourceLocation{&file, 2, 15},
                              "`translate` expects 3 numbers, found `cube`", {}};
  EXPECT_EQ(formatDiagnostic(diagnostic),
            "scene.sdl:2:15: error: `translate` expects 3 numbers, found `cube`\n"
            "translate 1 2 cube\n"
            "              ^\n");
}

TEST(DiagnosticFormat, WarningWithNotes) {
  const SourceFile file{"w.sdl", "push\r\ncube\r\n"};
  const Diagnostic diagnostic{Severity::warning, SourceLocation{&file, 1, 1},
                              "`push` is never popped",
                              {"note: first", "note: second"}};
  EXPECT_EQ(formatDiagnostic(diagnostic),
            "w.sdl:1:1: warning: `push` is never popped\n"
            "push\n"
            "^\n"
            "note: first\n"
            "note: second\n");
}

TEST(DiagnosticFormat, TabsAreCopiedSoTheCaretAligns) {
  const SourceFile file{"t.sdl", "\t\tscale 1\tx 2\n"};
  const Diagnostic diagnostic{Severity::error, SourceLocation{&file, 1, 11}, "bad", {}};
  EXPECT_EQ(formatDiagnostic(diagnostic),
            "t.sdl:1:11: error: bad\n"
            "\t\tscale 1\tx 2\n"
            "\t\t       \t^\n");
}

TEST(DiagnosticFormat, CaretAfterTheEndOfTheLine) {
  const SourceFile file{"e.sdl", "scale 1 2\r\n"};
  const Diagnostic diagnostic{Severity::error, SourceLocation{&file, 1, 10}, "short", {}};
  EXPECT_EQ(formatDiagnostic(diagnostic),
            "e.sdl:1:10: error: short\n"
            "scale 1 2\n"
            "         ^\n");
}

TEST(DiagnosticFormat, NoFileMeansMessageOnly) {
  const Diagnostic diagnostic{Severity::error, {}, "cannot read scene file 'x.sdl': gone", {}};
  EXPECT_EQ(formatDiagnostic(diagnostic), "error: cannot read scene file 'x.sdl': gone\n");
  const Diagnostic warning{Severity::warning, {}, "careful", {"note: why"}};
  EXPECT_EQ(formatDiagnostic(warning), "warning: careful\nnote: why\n");
}

TEST(DiagnosticFormat, FileWithoutLineNamesOnlyTheFile) {
  const SourceFile file{"f.sdl", "cube"};
  const Diagnostic diagnostic{Severity::warning, SourceLocation{&file, 0, 0}, "unused", {}};
  EXPECT_EQ(formatDiagnostic(diagnostic), "f.sdl: warning: unused\n");
}

TEST(DiagnosticFormat, NonUtf8BytesInTheLineAreKept) {
  const SourceFile file{"l.sdl", "cubez ! \xe9t\xe9\n"};
  const Diagnostic diagnostic{Severity::error, SourceLocation{&file, 1, 1}, "unknown", {}};
  EXPECT_EQ(formatDiagnostic(diagnostic), "l.sdl:1:1: error: unknown\ncubez ! \xe9t\xe9\n^\n");
}

TEST(DiagnosticSourceError, CarriesTheDiagnostic) {
  const SourceFile file{"s.sdl", "x\n"};
  const SourceError failure(Diagnostic{Severity::error, SourceLocation{&file, 1, 1}, "oops", {}});
  EXPECT_EQ(failure.diagnostic().message, "oops");
  EXPECT_EQ(failure.diagnostic().location.file, &file);
  EXPECT_STREQ(failure.what(), "s.sdl:1:1: error: oops\nx\n^\n");
}

}  // namespace
}  // namespace hillray
