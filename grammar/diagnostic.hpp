#pragma once
// Errors and warnings about a scene script, located in its source and printed as
//   file:line:col: error: message
//   <the source line>
//   <caret under the column>
// followed by optional note lines, then the chain of `use` and `include` statements that led
// there (ContextNote). The caret is placed by characters (UTF-8 sequences count as one, tabs
// are copied), and a source line longer than 120 characters is shown as the 110 around the
// caret, with "..." where it is cut. A line of a file that is not a scene (a mesh, a point
// file: SourceKind::data) is shown whole only up to 40 characters, else as the 40 around the
// caret. On a terminal the text may be coloured (DiagnosticStyle).

#include "grammar/source.hpp"

#include <cstddef>
#include <cstdint>

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hillray {

enum class Severity { error, warning };

// One step of the chain of statements that led to a diagnostic: the `use` whose definition
// was running, the `include` whose file was, or how many steps a long chain leaves out. Held
// by value (file name, line, column), so it stays valid whatever happens to the file.
struct ContextNote {
  enum class Kind { use, include, omitted };
  Kind kind = Kind::use;
  std::string name;  // use: the definition's name
  std::string file;
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  std::size_t omittedSteps = 0;  // omitted: how many
};

struct Diagnostic {
  Severity severity = Severity::error;
  SourceLocation location;
  std::string message;
  std::vector<std::string> notes;  // printed after the caret line, one per line
  // Innermost first; printed after the notes as "note: TEXT at FILE:LINE:COLUMN".
  std::vector<ContextNote> context = {};
};

// How a diagnostic is printed: colour (ANSI escapes) for a terminal that shows it.
struct DiagnosticStyle {
  bool colour = false;
};

std::string formatDiagnostic(const Diagnostic& diagnostic, DiagnosticStyle style = {});
// "in `use leg`", "included from", "(12 more `use` and `include` steps)".
std::string contextNoteMessage(const ContextNote& note);
// "note: in `use leg` at scene.sdl:12:3", "note: included from scene.sdl:2:1", without colour.
std::string formatContextNote(const ContextNote& note);

// Something the user wrote, as a message shows it: at most its first 40 bytes (then "..."),
// bytes other than printable ASCII as \xNN, so that a message stays short and printable
// whatever the input.
std::string shownText(std::string_view text);
// shownText in backquotes: "`cube`".
std::string quotedText(std::string_view text);

// Thrown by the parser and the interpreter for errors in the user's input: one, or, from the
// parser, every error it found in a file (parser.hpp). what() is the whole formatDiagnostic()
// text of each, one after the other.
class SourceError : public std::runtime_error {
 public:
  explicit SourceError(Diagnostic diagnostic);
  // Also keeps `file` alive for as long as the error: the parser uses this, because the
  // ast::Program that owned the file is gone by the time the error is caught.
  SourceError(Diagnostic diagnostic, std::shared_ptr<const SourceFile> file);
  // Several errors (at least one), all located in `file` or in files that outlive the error.
  SourceError(std::vector<Diagnostic> diagnostics, std::shared_ptr<const SourceFile> file);
  // The first error.
  const Diagnostic& diagnostic() const { return diagnostics_.front(); }
  // Every error, in the order found.
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  // The file kept alive with the error (null when the location's file outlives it anyway).
  const std::shared_ptr<const SourceFile>& file() const { return file_; }

 private:
  std::vector<Diagnostic> diagnostics_;
  std::shared_ptr<const SourceFile> file_;
};

}  // namespace hillray
