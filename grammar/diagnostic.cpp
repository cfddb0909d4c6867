#include "grammar/diagnostic.hpp"

namespace hillray {

namespace {

const char* severityName(Severity severity) {
  return severity == Severity::warning ? "warning" : "error";
}

// Spaces up to the column, except that tabs in the source line are copied so the caret lines
// up with the character above it however the terminal expands tabs.
std::string caretLine(std::string_view sourceLine, std::uint32_t column) {
  std::string caret;
  for (std::uint32_t i = 0; i + 1 < column; ++i) {
    caret += (i < sourceLine.size() && sourceLine[i] == '\t') ? '\t' : ' ';
  }
  caret += '^';
  return caret;
}

}  // namespace

std::string formatDiagnostic(const Diagnostic& diagnostic) {
  const SourceLocation& where = diagnostic.location;
  std::string text;
  if (where.file != nullptr && where.line != 0) {
    text += where.file->name + ':' + std::to_string(where.line) + ':' +
            std::to_string(where.column) + ": ";
  } else if (where.file != nullptr) {
    text += where.file->name + ": ";
  }
  text += severityName(diagnostic.severity);
  text += ": ";
  text += diagnostic.message;
  text += '\n';
  if (where.file != nullptr && where.line != 0) {
    const std::string_view sourceLine = where.file->lineText(where.line);
    text += sourceLine;
    text += '\n';
    text += caretLine(sourceLine, where.column == 0 ? 1 : where.column);
    text += '\n';
  }
  for (const std::string& note : diagnostic.notes) {
    text += note;
    text += '\n';
  }
  return text;
}

SourceError::SourceError(Diagnostic diagnostic)
    : std::runtime_error(formatDiagnostic(diagnostic)), diagnostic_(std::move(diagnostic)) {}

SourceError::SourceError(Diagnostic diagnostic, std::shared_ptr<const SourceFile> file)
    : std::runtime_error(formatDiagnostic(diagnostic)),
      diagnostic_(std::move(diagnostic)),
      file_(std::move(file)) {}

}  // namespace hillray
