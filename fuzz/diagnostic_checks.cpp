#include "fuzz/diagnostic_checks.hpp"

#include "fuzz/fuzz_target.hpp"
#include "grammar/curly_quotes.hpp"

#include <algorithm>
#include <cstddef>
#include <string>

namespace hillray::fuzz {
namespace {

// Far above any message hillray writes (the longest name a message quotes is cut to 40
// bytes), far below an input echoed whole.
constexpr std::size_t maxMessageBytes = 600;
// The first three lines of a formatted diagnostic (location and message, source line, caret):
// the source line is cut to 110 characters (at most 4 bytes each) and two "..." marks.
constexpr std::size_t maxFormattedLineBytes = maxMessageBytes + 4200;

bool printable(std::string_view text) {
  return std::all_of(text.begin(), text.end(), [](char c) {
    const auto byte = static_cast<unsigned char>(c);
    return byte >= 0x20 && byte < 0x7f;
  });
}

// A note may also name a curly quote as itself (grammar/curly_quotes.hpp, docs/language.md).
bool printableOrCurlyQuote(std::string_view text) {
  while (!text.empty()) {
    if (const std::size_t quote = curlyQuoteLengthAt(text); quote > 0) {
      text.remove_prefix(quote);
    } else if (printable(text.substr(0, 1))) {
      text.remove_prefix(1);
    } else {
      return false;
    }
  }
  return true;
}

std::string excerpt(std::string_view text) { return std::string(text.substr(0, 200)); }

// The line's bytes up to its '\n' (a CR before it included), or nothing if the text has
// fewer lines.
bool rawLine(std::string_view text, std::uint32_t line, std::string_view& found) {
  for (std::uint32_t current = 1; current < line; ++current) {
    const std::size_t newline = text.find('\n');
    if (newline == std::string_view::npos) return false;
    text.remove_prefix(newline + 1);
  }
  found = text.substr(0, text.find('\n'));
  return true;
}

}  // namespace

void checkDiagnostic(const Diagnostic& diagnostic, std::string_view context) {
  const std::string where = std::string(context) + ": diagnostic \"" + excerpt(diagnostic.message) + "\"";
  const SourceLocation& location = diagnostic.location;
  if (location.file == nullptr) fail(where + " has no file");
  if (location.line == 0 || location.column == 0) {
    fail(where + " has no line or column (" + std::to_string(location.line) + ":" +
         std::to_string(location.column) + ")");
  }
  std::string_view line;
  if (!rawLine(location.file->text, location.line, line)) {
    fail(where + " is at line " + std::to_string(location.line) + ", past the end of " +
         location.file->name);
  }
  if (location.column > line.size() + 1) {
    fail(where + " is at column " + std::to_string(location.column) + " of line " +
         std::to_string(location.line) + ", which has " + std::to_string(line.size()) + " bytes");
  }
  if (!printable(diagnostic.message)) fail(where + ": the message holds bytes that are not printable ASCII");
  if (diagnostic.message.size() > maxMessageBytes) {
    fail(where + ": the message is " + std::to_string(diagnostic.message.size()) + " bytes long");
  }
  for (const std::string& note : diagnostic.notes) {
    if (!printableOrCurlyQuote(note)) {
      fail(where + ": note \"" + excerpt(note) + "\" holds bytes that are not printable ASCII or a curly quote");
    }
  }
  const std::string formatted = formatDiagnostic(diagnostic);
  std::size_t start = 0;
  for (int i = 0; i < 3 && start < formatted.size(); ++i) {
    const std::size_t end = std::min(formatted.find('\n', start), formatted.size());
    if (end - start > maxFormattedLineBytes) {
      fail(where + ": line " + std::to_string(i + 1) + " of the formatted diagnostic is " +
           std::to_string(end - start) + " bytes long");
    }
    start = end + 1;
  }
}

}  // namespace hillray::fuzz
