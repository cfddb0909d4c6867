#include "grammar/diagnostic.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <string_view>

namespace hillray {

namespace {

const char* severityName(Severity severity) {
  return severity == Severity::warning ? "warning" : "error";
}

// The bytes of the character at line[i]: a well-formed UTF-8 sequence's, else 1 (ASCII, or a
// stray byte, which a terminal shows as one character).
std::size_t characterLength(std::string_view line, std::size_t i) {
  const auto lead = static_cast<unsigned char>(line[i]);
  const std::size_t length = (lead >= 0xC2 && lead <= 0xDF)   ? 2
                             : (lead >= 0xE0 && lead <= 0xEF) ? 3
                             : (lead >= 0xF0 && lead <= 0xF4) ? 4
                                                              : 1;
  if (length == 1 || i + length > line.size()) return 1;
  for (std::size_t k = 1; k < length; ++k) {
    if ((static_cast<unsigned char>(line[i + k]) & 0xC0) != 0x80) return 1;
  }
  return length;
}

// The byte offset `count` characters after byte `from` (at most the line's end).
std::size_t advance(std::string_view line, std::size_t from, std::size_t count) {
  for (; count > 0 && from < line.size(); --count) from += characterLength(line, from);
  return from;
}

// The characters that start in line[from, to).
std::size_t charactersIn(std::string_view line, std::size_t from, std::size_t to) {
  std::size_t count = 0;
  for (std::size_t i = from; i < to && i < line.size(); i += characterLength(line, i)) ++count;
  return count;
}

// A space for each character of line[from, caret), except that tabs are copied so the caret
// lines up with the character above it however the terminal expands tabs; one space per byte
// past the line's end.
std::string caretLine(std::string_view line, std::size_t from, std::size_t caret) {
  std::string text;
  for (std::size_t i = from; i < caret && i < line.size(); i += characterLength(line, i)) {
    text += line[i] == '\t' ? '\t' : ' ';
  }
  if (caret > line.size()) text.append(caret - line.size(), ' ');
  text += '^';
  return text;
}

// The source line and the caret line under it. A line of more than `window.maxWhole`
// characters is cut to `window.shown` around the caret, with "..." where it was cut, so an
// error on a 100 MB line prints a line, not 100 MB.
struct QuoteWindow {
  std::size_t maxWhole;     // a line of at most this many characters is shown whole
  std::size_t shown;        // else this many around the caret
  std::size_t beforeCaret;  // of them, at most this many before it
};
// A scene script: enough to see the statement.
constexpr QuoteWindow sceneWindow{120, 110, 70};
// A data file (a mesh, a point file): the number or word at the caret and a little around it,
// not whole lines of a file that may not be the scene author's to show (docs/language.md,
// "Files a scene may read").
constexpr QuoteWindow dataWindow{40, 40, 20};
constexpr std::string_view cutMark = "...";

void appendLineAndCaret(std::string& text, std::string_view line, std::size_t caret,
                        const QuoteWindow& window) {
  const std::size_t characters = charactersIn(line, 0, line.size());
  if (characters <= window.maxWhole) {
    text += line;
    text += '\n';
    text += caretLine(line, 0, caret);
    text += '\n';
    return;
  }
  // The window, in characters: beforeCaret before the caret where there are so many, and no
  // further than the line's end.
  const std::size_t caretCharacter = charactersIn(line, 0, caret);
  std::size_t first = caretCharacter > window.beforeCaret ? caretCharacter - window.beforeCaret : 0;
  first = std::min(first, characters - window.shown);
  const std::size_t begin = advance(line, 0, first);
  const std::size_t end = advance(line, begin, window.shown);
  if (begin > 0) text += cutMark;
  text += line.substr(begin, end - begin);
  if (end < line.size()) text += cutMark;
  text += '\n';
  if (begin > 0) text.append(cutMark.size(), ' ');
  text += caretLine(line, begin, caret);
  text += '\n';
}

constexpr std::size_t maxShownTextBytes = 40;

}  // namespace

std::string shownText(std::string_view text) {
  std::string shown;
  for (const char c : text.substr(0, maxShownTextBytes)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      shown += c;
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", byte);
      shown += escaped;
    }
  }
  if (text.size() > maxShownTextBytes) shown += "...";
  return shown;
}

std::string quotedText(std::string_view text) { return "`" + shownText(text) + "`"; }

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
    appendLineAndCaret(text, where.file->lineText(where.line), where.column == 0 ? 0 : where.column - 1,
                       where.file->kind == SourceKind::scene ? sceneWindow : dataWindow);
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
