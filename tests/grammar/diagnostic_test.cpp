// formatDiagnostic's exact layout, SourceError, and SourceFile::lineText.

#include "grammar/diagnostic.hpp"
#include "grammar/source.hpp"

#include <gtest/gtest.h>

namespace hillray {
namespace {

TEST(DiagnosticSourceFile, LineTextHandlesLfCrlfAndThePastEnd) {
  const SourceFile file{"f.sdl", "first\r\nsecond\nthird\r\n\r\nlast", SourceKind::scene};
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
  const SourceFile file{"scene.sdl", "push\ntranslate 1 2 cube\npop\n", SourceKind::scene};
  const Diagnostic diagnostic{Severity::error, SourceLocation{&file, 2, 15},
                              "`translate` expects 3 numbers, found `cube`", {}};
  EXPECT_EQ(formatDiagnostic(diagnostic),
            "scene.sdl:2:15: error: `translate` expects 3 numbers, found `cube`\n"
            "translate 1 2 cube\n"
            "              ^\n");
}

TEST(DiagnosticFormat, WarningWithNotes) {
  const SourceFile file{"w.sdl", "push\r\ncube\r\n", SourceKind::scene};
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
  const SourceFile file{"t.sdl", "\t\tscale 1\tx 2\n", SourceKind::scene};
  const Diagnostic diagnostic{Severity::error, SourceLocation{&file, 1, 11}, "bad", {}};
  EXPECT_EQ(formatDiagnostic(diagnostic),
            "t.sdl:1:11: error: bad\n"
            "\t\tscale 1\tx 2\n"
            "\t\t       \t^\n");
}

TEST(DiagnosticFormat, CaretAfterTheEndOfTheLine) {
  const SourceFile file{"e.sdl", "scale 1 2\r\n", SourceKind::scene};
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
  const SourceFile file{"f.sdl", "cube", SourceKind::scene};
  const Diagnostic diagnostic{Severity::warning, SourceLocation{&file, 0, 0}, "unused", {}};
  EXPECT_EQ(formatDiagnostic(diagnostic), "f.sdl: warning: unused\n");
}

TEST(DiagnosticFormat, NonUtf8BytesInTheLineAreKept) {
  const SourceFile file{"l.sdl", "cubez ! \xe9t\xe9\n", SourceKind::scene};
  const Diagnostic diagnostic{Severity::error, SourceLocation{&file, 1, 1}, "unknown", {}};
  EXPECT_EQ(formatDiagnostic(diagnostic), "l.sdl:1:1: error: unknown\ncubez ! \xe9t\xe9\n^\n");
}

TEST(DiagnosticFormat, TheCaretCountsAUtf8CharacterAsOne) {
  // "ä" is two bytes: the caret under `x` is 16 characters in, at byte column 18.
  const SourceFile file{"u.sdl", "mesh \"h\xc3\xa4us.obj\" x\n", SourceKind::scene};
  const Diagnostic diagnostic{Severity::error, SourceLocation{&file, 1, 18}, "here", {}};
  EXPECT_EQ(formatDiagnostic(diagnostic),
            "u.sdl:1:18: error: here\n"
            "mesh \"h\xc3\xa4us.obj\" x\n"
            "                ^\n");
}

TEST(DiagnosticFormat, StrayBytesCountAsOneCharacterEach) {
  // \xe9 (Latin-1 e acute) is not followed by continuation bytes: one character each.
  const SourceFile file{"l.sdl", "\xe9t\xe9 x\n", SourceKind::scene};
  const Diagnostic diagnostic{Severity::error, SourceLocation{&file, 1, 5}, "here", {}};
  EXPECT_EQ(formatDiagnostic(diagnostic), "l.sdl:1:5: error: here\n\xe9t\xe9 x\n    ^\n");
}

TEST(DiagnosticFormat, ALineOf120CharactersIsShownWhole) {
  const std::string line(120, 'a');
  const SourceFile file{"w.sdl", line + "\n", SourceKind::scene};
  const Diagnostic diagnostic{Severity::error, SourceLocation{&file, 1, 100}, "m", {}};
  EXPECT_EQ(formatDiagnostic(diagnostic),
            "w.sdl:1:100: error: m\n" + line + "\n" + std::string(99, ' ') + "^\n");
}

// A long line is shown as the 110 characters around the caret (70 before it), with "..."
// where it is cut, and the caret still under its character.
TEST(DiagnosticFormat, ALongLineIsCutAroundTheCaret) {
  std::string line;
  for (int i = 0; i < 1000; ++i) line += static_cast<char>('a' + i % 26);
  const SourceFile file{"long.sdl", "cube\n" + line + "\n", SourceKind::scene};
  const Diagnostic diagnostic{Severity::error, SourceLocation{&file, 2, 501}, "m", {}};
  EXPECT_EQ(formatDiagnostic(diagnostic),
            "long.sdl:2:501: error: m\n..." + line.substr(430, 110) + "...\n" +
                std::string(3 + 70, ' ') + "^\n");
}

TEST(DiagnosticFormat, ALongLineCutNearItsStartOrEndIsCutOnOneSide) {
  const std::string line = std::string(300, 'x') + "y";
  const SourceFile file{"e.sdl", line, SourceKind::scene};
  const Diagnostic start{Severity::error, SourceLocation{&file, 1, 3}, "m", {}};
  EXPECT_EQ(formatDiagnostic(start),
            "e.sdl:1:3: error: m\n" + line.substr(0, 110) + "...\n  ^\n");
  // On the last character, and just after the end (an error at the end of the input).
  const Diagnostic last{Severity::error, SourceLocation{&file, 1, 301}, "m", {}};
  EXPECT_EQ(formatDiagnostic(last), "e.sdl:1:301: error: m\n..." + line.substr(191) + "\n" +
                                        std::string(3 + 109, ' ') + "^\n");
  const Diagnostic after{Severity::error, SourceLocation{&file, 1, 302}, "m", {}};
  EXPECT_EQ(formatDiagnostic(after), "e.sdl:1:302: error: m\n..." + line.substr(191) + "\n" +
                                         std::string(3 + 110, ' ') + "^\n");
}

TEST(DiagnosticFormat, ALongLineIsCutBetweenUtf8CharactersAndKeepsItsTabs) {
  // 200 two-byte characters, a tab, then the error, then 200 more.
  std::string umlauts;
  for (int i = 0; i < 200; ++i) umlauts += "\xc3\xa4";
  const std::string line = umlauts + "\tx" + umlauts;
  const SourceFile file{"u.sdl", line + "\n", SourceKind::scene};
  const std::uint32_t column = 400 + 1 + 1;  // the bytes before `x` (umlauts, tab), plus one
  const Diagnostic diagnostic{Severity::error, SourceLocation{&file, 1, column}, "m", {}};
  // 70 characters before `x`: 69 umlauts and the tab; then `x` and 39 umlauts.
  std::string shown;
  for (int i = 0; i < 69; ++i) shown += "\xc3\xa4";
  shown += "\tx";
  for (int i = 0; i < 39; ++i) shown += "\xc3\xa4";
  EXPECT_EQ(formatDiagnostic(diagnostic), "u.sdl:1:" + std::to_string(column) + ": error: m\n..." +
                                              shown + "...\n" + std::string(3 + 69, ' ') +
                                              "\t^\n");
}

// A file that is not a scene (a mesh, a point file) is quoted only as the 40 characters around
// the caret (20 before it): not whole lines of a file that may not be the scene author's.
TEST(DiagnosticFormat, ALineOfADataFileIsQuotedAsAShortWindow) {
  std::string line;
  for (int i = 0; i < 100; ++i) line += static_cast<char>('a' + i % 26);
  const SourceFile data{"points.dat", "3\n" + line + "\n"};  // SourceKind::data by default
  ASSERT_EQ(data.kind, SourceKind::data);
  const Diagnostic middle{Severity::error, SourceLocation{&data, 2, 51}, "m", {}};
  EXPECT_EQ(formatDiagnostic(middle),
            "points.dat:2:51: error: m\n..." + line.substr(30, 40) + "...\n" + std::string(3 + 20, ' ') + "^\n");
  const Diagnostic start{Severity::error, SourceLocation{&data, 2, 1}, "m", {}};
  EXPECT_EQ(formatDiagnostic(start), "points.dat:2:1: error: m\n" + line.substr(0, 40) + "...\n^\n");
  const std::string shortLine(40, 'q');
  const SourceFile shortData{"p.dat", shortLine + "\n"};
  const Diagnostic whole{Severity::error, SourceLocation{&shortData, 1, 40}, "m", {}};
  EXPECT_EQ(formatDiagnostic(whole), "p.dat:1:40: error: m\n" + shortLine + "\n" + std::string(39, ' ') + "^\n");
  // The same 100 characters of a scene are shown whole (up to 120).
  const SourceFile scene{"s.sdl", line + "\n", SourceKind::scene};
  const Diagnostic inScene{Severity::error, SourceLocation{&scene, 1, 51}, "m", {}};
  EXPECT_EQ(formatDiagnostic(inScene), "s.sdl:1:51: error: m\n" + line + "\n" + std::string(50, ' ') + "^\n");
}

TEST(DiagnosticFormat, ATenMegabyteLinePrintsAShortDiagnostic) {
  const SourceFile file{"huge.sdl", "translate 1 2 3" + std::string(10'000'000, ' ') + "4\n", SourceKind::scene};
  const Diagnostic diagnostic{Severity::error, SourceLocation{&file, 1, 10'000'016},
                              "unexpected number `4`, expected a statement", {}};
  const std::string text = formatDiagnostic(diagnostic);
  EXPECT_LT(text.size(), 400u);
  // Near the end, the window is the line's last 110 characters.
  EXPECT_NE(text.find("\n..." + std::string(109, ' ') + "4\n" + std::string(3 + 109, ' ') + "^\n"),
            std::string::npos)
      << text;
}

TEST(DiagnosticSourceError, CarriesTheDiagnostic) {
  const SourceFile file{"s.sdl", "x\n", SourceKind::scene};
  const SourceError failure(Diagnostic{Severity::error, SourceLocation{&file, 1, 1}, "oops", {}});
  EXPECT_EQ(failure.diagnostic().message, "oops");
  EXPECT_EQ(failure.diagnostic().location.file, &file);
  EXPECT_STREQ(failure.what(), "s.sdl:1:1: error: oops\nx\n^\n");
}

}  // namespace
}  // namespace hillray
