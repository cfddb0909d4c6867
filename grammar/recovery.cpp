#include "grammar/recovery.hpp"

#include "grammar/error_text.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace hillray::grammar {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool isIdentifierCharacter(char c) {
  return error_text::isLetter(c) || error_text::isDigit(c) || c == '.' || c == '_';
}

// Whether the word at text[at] is a whole statement keyword.
bool startsStatement(std::string_view text, std::size_t at) {
  const std::string_view word = error_text::identifierAt(text.substr(at));
  if (word.empty() || !error_text::isLetter(word.front())) return false;
  const auto words = error_text::statementWords();
  return std::find(words.begin(), words.end(), word) != words.end();
}

// The length of the token at text[at] as messages quote it; 0 at the end.
std::size_t tokenLength(std::string_view text, std::size_t at) {
  return error_text::tokenAt(text.substr(at)).size();
}

}  // namespace

std::size_t resumePoint(std::string_view text, std::size_t statementStart, std::size_t errorAt) {
  errorAt = std::clamp(errorAt, statementStart, text.size());
  // Candidates are looked for from `first` on: the error's own token is skipped when the
  // statement failed at its start (an unknown word, a stray `}`), so that resuming moves on.
  const std::size_t first =
      errorAt > statementStart ? errorAt : errorAt + std::max<std::size_t>(tokenLength(text, errorAt), 1);
  int braces = 0;       // open braces since the statement's start
  int parentheses = 0;  // inside them `!x` is "not x", elsewhere `!` starts a comment
  bool lineStart = statementStart == 0 || text[statementStart - 1] == '\n';
  for (std::size_t i = statementStart; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      lineStart = true;
      parentheses = 0;
      continue;
    }
    if (isBlank(c)) continue;
    const bool firstOnLine = lineStart;
    lineStart = false;
    if (i >= first && braces == 0 && firstOnLine && startsStatement(text, i)) return i;
    switch (c) {
      case '!':
        if (i + 1 < text.size() && text[i + 1] == '=') {
          ++i;
        } else if (parentheses == 0 || i + 1 >= text.size() || isBlank(text[i + 1]) ||
                   text[i + 1] == '\n') {
          while (i + 1 < text.size() && text[i + 1] != '\n') ++i;  // a comment
        }
        break;
      case '"':
        while (i + 1 < text.size() && text[i + 1] != '\n') {
          ++i;
          if (text[i] == '\\' && i + 1 < text.size() && (text[i + 1] == '"' || text[i + 1] == '\\')) {
            ++i;
          } else if (text[i] == '"') {
            break;
          }
        }
        break;
      case '(': ++parentheses; break;
      case ')': parentheses = std::max(parentheses - 1, 0); break;
      case '{': ++braces; break;
      case '}':
        if (braces > 0) {
          --braces;
        } else if (i >= first) {
          return i;  // closes the block the statement is in
        }
        break;
      default:
        // Skip the rest of a word, so a keyword inside a longer word is not taken for one.
        if (isIdentifierCharacter(c)) {
          while (i + 1 < text.size() && isIdentifierCharacter(text[i + 1])) ++i;
        }
        break;
    }
  }
  return text.size();
}

std::size_t byteOffsetOf(std::string_view text, std::size_t from, std::size_t fromLine,
                         std::uint32_t line, std::uint32_t column) {
  if (line < fromLine || line == 0) return from;
  std::size_t at = from;
  if (line > fromLine) {
    // The start of `from`'s line is not needed: `line` begins after a newline past `from`.
    for (std::size_t current = fromLine; current < line; ++current) {
      const std::size_t newline = text.find('\n', at);
      if (newline == std::string_view::npos) return text.size();
      at = newline + 1;
    }
    return std::min(at + (column > 0 ? column - 1 : 0), text.size());
  }
  // The same line as `from`: the column counts from the line's start.
  const std::size_t lineBegin = text.rfind('\n', from == 0 ? 0 : from - 1);
  const std::size_t begin = (lineBegin == std::string_view::npos || from == 0) ? 0 : lineBegin + 1;
  return std::clamp(begin + (column > 0 ? column - 1 : 0), from, text.size());
}

std::size_t recordAndResume(const SourceError& error, ParseState& state,
                            std::size_t statementStart, std::size_t statementLine) {
  const std::string_view text = state.file->text;
  const Diagnostic& first = error.diagnostic();
  if (state.errors.size() >= maxReportedErrors) {
    std::vector<Diagnostic> all = std::move(state.errors);
    state.errors.clear();
    all.push_back(Diagnostic{Severity::error, first.location,
                             "too many errors (more than " + std::to_string(maxReportedErrors) +
                                 "): the rest of the file is not checked",
                             {}});
    throw UnrecoverableError(std::move(all), nullptr);
  }
  const std::size_t errorAt =
      first.location.file == state.file
          ? byteOffsetOf(text, statementStart, statementLine, first.location.line,
                         first.location.column)
          : statementStart;
  const std::size_t resume = resumePoint(text, statementStart, errorAt);
  if (resume <= statementStart) throw UnrecoverableError(error.diagnostics(), error.file());
  for (const Diagnostic& diagnostic : error.diagnostics()) state.errors.push_back(diagnostic);
  return resume;
}

}  // namespace hillray::grammar
