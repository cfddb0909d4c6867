#pragma once
// Errors and warnings about a scene script, located in its source and printed as
//   file:line:col: error: message
//   <the source line>
//   <caret under the column>
// followed by optional note lines. The caret is placed by characters (UTF-8 sequences count as
// one, tabs are copied), and a source line longer than 120 characters is shown as the 110
// around the caret, with "..." where it is cut. A line of a file that is not a scene (a mesh,
// a point file: SourceKind::data) is shown whole only up to 40 characters, else as the 40
// around the caret.

#include "grammar/source.hpp"

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hillray {

enum class Severity { error, warning };

struct Diagnostic {
  Severity severity = Severity::error;
  SourceLocation location;
  std::string message;
  std::vector<std::string> notes;  // printed after the caret line, one per line
};

std::string formatDiagnostic(const Diagnostic& diagnostic);

// Something the user wrote, as a message shows it: at most its first 40 bytes (then "..."),
// bytes other than printable ASCII as \xNN, so that a message stays short and printable
// whatever the input.
std::string shownText(std::string_view text);
// shownText in backquotes: "`cube`".
std::string quotedText(std::string_view text);

// Thrown by the parser and the interpreter for an error in the user's input.
// what() is the whole formatDiagnostic() text.
class SourceError : public std::runtime_error {
 public:
  explicit SourceError(Diagnostic diagnostic);
  // Also keeps `file` alive for as long as the error: the parser uses this, because the
  // ast::Program that owned the file is gone by the time the error is caught.
  SourceError(Diagnostic diagnostic, std::shared_ptr<const SourceFile> file);
  const Diagnostic& diagnostic() const { return diagnostic_; }
  // The file kept alive with the error (null when the location's file outlives it anyway).
  const std::shared_ptr<const SourceFile>& file() const { return file_; }

 private:
  Diagnostic diagnostic_;
  std::shared_ptr<const SourceFile> file_;
};

}  // namespace hillray
