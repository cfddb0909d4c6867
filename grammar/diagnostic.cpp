#include "grammar/diagnostic.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <stdexcept>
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

// The source line's bytes, but for control bytes (other than a tab) and DEL, shown as '?': one
// character each, so the caret still lines up, and none reaches the terminal (an escape
// sequence) or cuts the message short (a NUL ends what() for a C string reader).
void appendSource(std::string& text, std::string_view part) {
  for (const char c : part) {
    const auto byte = static_cast<unsigned char>(c);
    text += (byte < 0x20 && c != '\t') || byte == 0x7f ? '?' : c;
  }
}

void appendLineAndCaret(std::string& text, std::string_view line, std::size_t caret,
                        const QuoteWindow& window) {
  const std::size_t characters = charactersIn(line, 0, line.size());
  if (characters <= window.maxWhole) {
    appendSource(text, line);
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
  appendSource(text, line.substr(begin, end - begin));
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

namespace {

// ANSI SGR sequences, as compilers colour their messages.
constexpr std::string_view kBold = "\x1b[1m";
constexpr std::string_view kRed = "\x1b[1;31m";
constexpr std::string_view kMagenta = "\x1b[1;35m";
constexpr std::string_view kCyan = "\x1b[1;36m";
constexpr std::string_view kGreen = "\x1b[1;32m";
constexpr std::string_view kReset = "\x1b[0m";

// `text` between `colour` and a reset when colouring, else as it is.
std::string painted(std::string_view text, std::string_view colour, DiagnosticStyle style) {
  if (!style.colour || text.empty()) return std::string(text);
  return std::string(colour) + std::string(text) + std::string(kReset);
}

constexpr std::string_view kNotePrefix = "note:";

// A note line, its "note:" painted.
std::string noteLine(std::string_view note, DiagnosticStyle style) {
  if (note.substr(0, kNotePrefix.size()) == kNotePrefix) {
    return painted(kNotePrefix, kCyan, style) + std::string(note.substr(kNotePrefix.size()));
  }
  return std::string(note);
}

}  // namespace

std::string contextNoteMessage(const ContextNote& note) {
  switch (note.kind) {
    case ContextNote::Kind::use: return "in `use " + shownText(note.name) + "`";
    case ContextNote::Kind::include: return "included from";
    case ContextNote::Kind::omitted: break;
  }
  return "(" + std::to_string(note.omittedSteps) + " more `use` and `include` steps)";
}

std::string formatContextNote(const ContextNote& note) {
  std::string text = "note: " + contextNoteMessage(note);
  if (note.kind == ContextNote::Kind::omitted) return text;
  text += note.kind == ContextNote::Kind::use ? " at " : " ";
  text += note.file;
  if (note.line != 0) text += ':' + std::to_string(note.line) + ':' + std::to_string(note.column);
  return text;
}

std::string formatDiagnostic(const Diagnostic& diagnostic, DiagnosticStyle style) {
  const SourceLocation& where = diagnostic.location;
  std::string text;
  if (where.file != nullptr && where.line != 0) {
    text += painted(where.file->name + ':' + std::to_string(where.line) + ':' +
                        std::to_string(where.column) + ":",
                    kBold, style) +
            " ";
  } else if (where.file != nullptr) {
    text += painted(where.file->name + ":", kBold, style) + " ";
  }
  const bool warning = diagnostic.severity == Severity::warning;
  text += painted(std::string(severityName(diagnostic.severity)) + ":", warning ? kMagenta : kRed,
                  style);
  text += ' ';
  text += painted(diagnostic.message, kBold, style);
  text += '\n';
  if (where.file != nullptr && where.line != 0) {
    std::string excerpt;
    appendLineAndCaret(excerpt, where.file->lineText(where.line), where.column == 0 ? 0 : where.column - 1,
                       where.file->kind == SourceKind::scene ? sceneWindow : dataWindow);
    if (style.colour) {
      // The caret line is the second of the two: paint its caret.
      const std::size_t caret = excerpt.rfind('^');
      excerpt.replace(caret, 1, painted("^", kGreen, style));
    }
    text += excerpt;
  }
  for (const std::string& note : diagnostic.notes) {
    text += noteLine(note, style);
    text += '\n';
  }
  for (const ContextNote& note : diagnostic.context) {
    text += noteLine(formatContextNote(note), style);
    text += '\n';
  }
  return text;
}

namespace {

std::string formatAll(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const Diagnostic& diagnostic : diagnostics) text += formatDiagnostic(diagnostic);
  return text;
}

}  // namespace

SourceError::SourceError(Diagnostic diagnostic)
    : SourceError(std::move(diagnostic), nullptr) {}

SourceError::SourceError(Diagnostic diagnostic, std::shared_ptr<const SourceFile> file)
    : std::runtime_error(formatDiagnostic(diagnostic)), file_(std::move(file)) {
  diagnostics_.push_back(std::move(diagnostic));
}

SourceError::SourceError(std::vector<Diagnostic> diagnostics,
                         std::shared_ptr<const SourceFile> file)
    : std::runtime_error(formatAll(diagnostics)),
      diagnostics_(std::move(diagnostics)),
      file_(std::move(file)) {
  if (diagnostics_.empty()) throw std::logic_error("a SourceError needs a diagnostic");
}

}  // namespace hillray
