#pragma once
// Errors and warnings about a scene script, located in its source and printed as
//   file:line:col: error: message
//   <the source line>
//   <caret under the column>
// followed by optional note lines.

#include "grammar/source.hpp"

#include <stdexcept>
#include <string>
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

// Thrown by the parser and the interpreter for an error in the user's input.
class SourceError : public std::runtime_error {
 public:
  explicit SourceError(Diagnostic diagnostic);
  const Diagnostic& diagnostic() const { return diagnostic_; }

 private:
  Diagnostic diagnostic_;
};

}  // namespace hillray
