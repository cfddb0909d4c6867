#include "grammar/errors.hpp"

#include "grammar/error_text.hpp"
#include "grammar/keyword_table.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace hillray::grammar {

namespace error_text {

namespace {

constexpr std::size_t maxQuotedToken = 40;

bool isSeparatorStart(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f' ||
         c == '!';
}
bool isIdentifierChar(char c) { return isLetter(c) || isDigit(c) || c == '.' || c == '_'; }

// Bytes as they can be shown in a message: printable ASCII as is, others as \xNN.
std::string printable(std::string_view bytes) {
  std::string shown;
  for (const char c : bytes) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      shown += c;
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", byte);
      shown += escaped;
    }
  }
  return shown;
}

char lowered(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitute = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitute});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

bool equalIgnoringCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(),
                    [](char x, char y) { return lowered(x) == lowered(y); });
}

}  // namespace

bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

std::string quoted(std::string_view token) {
  if (token.size() > maxQuotedToken) {
    return "`" + printable(token.substr(0, maxQuotedToken)) + "...`";
  }
  return "`" + printable(token) + "`";
}

std::string_view tokenAt(std::string_view rest) {
  if (rest.empty()) return {};
  if (rest.front() == '{' || rest.front() == '}') return rest.substr(0, 1);
  std::size_t length = 0;
  while (length < rest.size() && !isSeparatorStart(rest[length]) && rest[length] != '{' &&
         rest[length] != '}') {
    ++length;
  }
  return rest.substr(0, length);
}

std::string_view expressionTokenAt(std::string_view rest) {
  if (rest.empty()) return {};
  if (isIdentifierChar(rest.front())) {
    std::size_t length = 0;
    while (length < rest.size() && isIdentifierChar(rest[length])) ++length;
    return rest.substr(0, length);
  }
  for (const std::string_view twoCharacters : {"<=", ">=", "==", "!=", "&&", "||"}) {
    if (rest.substr(0, 2) == twoCharacters) return rest.substr(0, 2);
  }
  return rest.substr(0, 1);
}

std::string_view identifierAt(std::string_view rest) {
  std::size_t length = 0;
  while (length < rest.size() && isIdentifierChar(rest[length])) ++length;
  return rest.substr(0, length);
}

std::string describeFound(std::string_view rest) {
  if (rest.empty()) return "end of file";
  return quoted(tokenAt(rest));
}

std::string describeExpressionFound(std::string_view rest) {
  if (rest.empty()) return "end of file";
  return quoted(expressionTokenAt(rest));
}

// "note: did you mean `cube`?" for a word close to one of `candidates`, else empty.
std::string suggestion(std::string_view word, const std::vector<std::string_view>& candidates) {
  for (const std::string_view candidate : candidates) {
    if (equalIgnoringCase(word, candidate)) {
      return "note: did you mean `" + std::string(candidate) + "`? (keywords are case-sensitive)";
    }
  }
  const std::size_t allowed = word.size() <= 4 ? 1 : 2;
  std::string_view best;
  std::size_t bestDistance = allowed + 1;
  for (const std::string_view candidate : candidates) {
    const std::size_t distance = editDistance(word, candidate);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = candidate;
    }
  }
  if (best.empty()) return {};
  return "note: did you mean `" + std::string(best) + "`?";
}

// The words that start a statement.
std::vector<std::string_view> statementWords() {
  std::vector<std::string_view> words;
  for (const auto& info : ast::wordTable) {
    if (info.reserved && info.word != ast::Word::else_) words.push_back(info.spelling);
  }
  for (const auto& info : ast::keywordTable) words.push_back(info.spelling);
  return words;
}

std::string lineOf(const SourceLocation& location) { return std::to_string(location.line); }

std::string lineAndColumnOf(const SourceLocation& location) {
  return "line " + std::to_string(location.line) + ", column " + std::to_string(location.column);
}

Diagnostic error(const ErrorSite& site, std::string message, std::vector<std::string> notes) {
  return Diagnostic{Severity::error, site.location, std::move(message), std::move(notes)};
}

}  // namespace error_text

using namespace error_text;

namespace {

bool looksLikeNumber(std::string_view token) {
  if (!token.empty() && (token.front() == '+' || token.front() == '-')) token.remove_prefix(1);
  if (!token.empty() && token.front() == '.') token.remove_prefix(1);
  return !token.empty() && isDigit(token.front());
}

std::vector<std::string_view> cameraFieldWords() {
  std::vector<std::string_view> words;
  for (const auto& info : ast::cameraFieldTable) words.push_back(info.spelling);
  return words;
}

std::string usageNote(std::string_view keyword, std::string_view parameters) {
  std::string note = "note: usage: " + std::string(keyword);
  if (!parameters.empty()) note += " " + std::string(parameters);
  return note;
}

// For an argument that is not one: `a+1` or `2*i` needs parentheses, `1,` has a comma.
void addArgumentNotes(std::string_view token, std::vector<std::string>& notes) {
  if (token.empty()) return;
  if (token.find(',') != std::string_view::npos) {
    notes.push_back("note: arguments are separated by white space, not commas");
    return;
  }
  const bool startsAsOperand =
      isLetter(token.front()) || isDigit(token.front()) || token.front() == '.';
  if (startsAsOperand &&
      token.find_first_of("+-*/^<>=&|(", 1) != std::string_view::npos) {
    notes.push_back("note: an expression argument must be in parentheses: (" +
                    std::string(token.substr(0, 40)) + ")");
  }
}

bool isStatementWord(std::string_view word) {
  const auto words = statementWords();
  return std::find(words.begin(), words.end(), word) != words.end();
}

}  // namespace

SourceLocation endOfInputLocation(const SourceFile& file) {
  const std::string_view text = file.text;
  const auto last = text.find_last_not_of(" \t\r\n\v\f");
  if (last == std::string_view::npos) return SourceLocation{&file, 1, 1};
  const std::string_view before = text.substr(0, last + 1);
  const auto line = static_cast<std::uint32_t>(std::count(before.begin(), before.end(), '\n') + 1);
  const auto lineStart = before.rfind('\n');
  const std::size_t column = lineStart == std::string_view::npos ? last + 1 : last - lineStart;
  return SourceLocation{&file, line, static_cast<std::uint32_t>(column + 1)};
}

Diagnostic missingArgumentError(const ErrorSite& site, std::string_view keyword, int arity,
                                std::string_view parameters) {
  std::string message = "`" + std::string(keyword) + "` expects " + std::to_string(arity) +
                        (arity == 1 ? " number" : " numbers") + ", found " +
                        describeFound(site.rest);
  std::vector<std::string> notes{usageNote(keyword, parameters)};
  addArgumentNotes(tokenAt(site.rest), notes);
  return error(site, std::move(message), std::move(notes));
}

Diagnostic missingValueError(const ErrorSite& site, std::string_view keyword,
                             std::string_view what, std::string_view usage) {
  std::vector<std::string> notes{"note: usage: " + std::string(usage)};
  addArgumentNotes(tokenAt(site.rest), notes);
  return error(site,
               "`" + std::string(keyword) + "` expects " + std::string(what) + ", found " +
                   describeFound(site.rest),
               std::move(notes));
}

Diagnostic notAStatementError(const ErrorSite& site, const ParseState& state) {
  const std::string_view token = tokenAt(site.rest);
  if (!site.rest.empty() && isLetter(site.rest.front())) {
    const std::string_view word = identifierAt(site.rest);
    if (word == ast::wordTableEntry(ast::Word::else_).spelling) {
      return error(site, "`else` without `if`",
                   {"note: an `else` must follow the `}` of an `if (...) { ... }` block"});
    }
    std::vector<std::string> notes;
    if (std::string note = suggestion(word, statementWords()); !note.empty()) {
      notes.push_back(std::move(note));
    }
    return error(site, "unknown statement " + quoted(word), std::move(notes));
  }
  const bool isNumber = looksLikeNumber(token);
  if (isNumber || (!site.rest.empty() && site.rest.front() == '(')) {
    std::vector<std::string> notes;
    const std::vector<ast::Statement>* statements = state.statementsOfInnermostBlock();
    if (statements != nullptr && !statements->empty()) {
      if (const auto* command = ast::getIf<ast::Command>(statements->back())) {
        const auto& info = ast::keywordInfo(command->keyword);
        notes.push_back("note: `" + std::string(info.spelling) + "` at line " +
                        lineOf(command->location) + " takes exactly " +
                        std::to_string(info.arity) +
                        (info.arity == 1 ? " number" : " numbers"));
      }
    }
    if (isNumber) {
      return error(site, "unexpected number " + quoted(token) + ", expected a statement",
                   std::move(notes));
    }
    return error(site, "unexpected `(`, expected a statement", std::move(notes));
  }
  if (!site.rest.empty() && site.rest.front() == '{') {
    return error(site, "unexpected `{`, expected a statement",
                 {"note: a `{` may only follow def, repeat, if, else, union, intersection, "
                  "difference, polyhedron or camera"});
  }
  return error(site, "unexpected " + describeFound(site.rest) + ", expected a statement");
}

Diagnostic unclosedBlockError(const ErrorSite& site, const ParseState& state) {
  if (state.openBlocks.empty()) {  // not reachable: raised only inside a block
    return error(site, "unexpected end of file");
  }
  const OpenBlock& block = state.openBlocks.back();
  return Diagnostic{Severity::error,
                    block.brace,
                    "`{` opened here is never closed",
                    {"note: the file ends at line " + lineOf(site.location) + " inside `" +
                     block.description + "`; add a `}` to close it"}};
}

Diagnostic unmatchedCloseBraceError(const ErrorSite& site) {
  return error(site, "unexpected `}` with no open `{`");
}

Diagnostic missingNameError(const ErrorSite& site, std::string_view keyword,
                            std::string_view usage) {
  return error(site, "`" + std::string(keyword) + "` expects a name, found " +
                         describeFound(site.rest),
               {"note: usage: " + std::string(usage) +
                " (a name is a letter, then letters, digits, `.` or `_`)"});
}

Diagnostic missingDeclaredNameError(const ErrorSite& site, std::string_view keyword,
                                    std::string_view role, std::string_view usage) {
  if (!site.rest.empty() && isLetter(site.rest.front())) {
    const std::string_view word = identifierAt(site.rest);
    if (ast::isReservedWord(word)) {
      return error(site,
                   "`" + std::string(word) + "` is a keyword and cannot be a " +
                       std::string(role) + " name",
                   {"note: keywords are reserved; choose another name"});
    }
  }
  return error(site,
               "`" + std::string(keyword) + "` expects a " + std::string(role) +
                   " name, found " + describeExpressionFound(site.rest),
               {"note: usage: " + std::string(usage) +
                " (a name is a letter, then letters, digits, `.` or `_`)"});
}

Diagnostic missingOpenBraceError(const ErrorSite& site, std::string_view after,
                                 std::string_view usage) {
  return error(site,
               "expected `{` after `" + std::string(after) + "`, found " +
                   describeFound(site.rest),
               {"note: usage: " + std::string(usage)});
}

Diagnostic expectedAfterError(const ErrorSite& site, std::string_view expected,
                              std::string_view after, std::string_view usage) {
  std::vector<std::string> notes{"note: usage: " + std::string(usage)};
  if (!site.rest.empty() && isLetter(site.rest.front())) {
    const std::string_view word = identifierAt(site.rest);
    // Suggest only the words that were expected (`form` -> `from`).
    std::vector<std::string_view> candidates;
    for (const std::string_view candidate : {"from", "to", "step", "if"}) {
      if (expected.find("`" + std::string(candidate) + "`") != std::string_view::npos) {
        candidates.push_back(candidate);
      }
    }
    if (std::string note = suggestion(word, candidates); !note.empty()) {
      notes.push_back(std::move(note));
    }
  }
  return error(site,
               "expected " + std::string(expected) + " after " + std::string(after) +
                   ", found " + describeFound(site.rest),
               std::move(notes));
}

namespace {

// A word inside a camera or polyhedron block that is a statement: most likely its `}` was
// forgotten.
void addForgottenBraceNote(std::string_view word, std::string_view block, const ParseState& state,
                           std::vector<std::string>& notes) {
  if (isStatementWord(word) && !state.openBlocks.empty()) {
    notes.push_back("note: `" + std::string(word) + "` is a statement: is the `}` missing for the " +
                    std::string(block) + "'s `{` at line " + lineOf(state.openBlocks.back().brace) +
                    "?");
  }
}

}  // namespace

Diagnostic unknownCameraSettingError(const ErrorSite& site, const ParseState& state) {
  std::vector<std::string> notes;
  std::string message;
  if (!site.rest.empty() && isLetter(site.rest.front())) {
    const std::string_view word = identifierAt(site.rest);
    message = "unknown camera setting " + quoted(word) +
              " (expected eye, look, up or viewAngle)";
    if (std::string note = suggestion(word, cameraFieldWords()); !note.empty()) {
      notes.push_back(std::move(note));
    }
    addForgottenBraceNote(word, "camera", state, notes);
  } else {
    message = "expected a camera setting (eye, look, up or viewAngle), found " +
              describeFound(site.rest);
  }
  return error(site, std::move(message), std::move(notes));
}

Diagnostic unknownPolyhedronItemError(const ErrorSite& site, const ParseState& state) {
  std::vector<std::string> notes{"note: usage: polyhedron { face nx ny nz bx by bz ... }"};
  if (!site.rest.empty() && isLetter(site.rest.front())) {
    const std::string_view word = identifierAt(site.rest);
    if (std::string note = suggestion(word, {"face"}); !note.empty()) {
      notes.push_back(std::move(note));
    }
    addForgottenBraceNote(word, "polyhedron", state, notes);
    return error(site, "unknown polyhedron item " + quoted(word) + " (expected `face`)",
                 std::move(notes));
  }
  if (looksLikeNumber(tokenAt(site.rest))) {
    notes.push_back("note: a face has exactly 6 numbers");
  }
  return error(site, "expected `face` or `}` in the polyhedron, found " + describeFound(site.rest),
               std::move(notes));
}

Diagnostic missingFileNameError(const ErrorSite& site, std::string_view keyword, bool quotedOnly,
                                std::string_view usage) {
  std::vector<std::string> notes{"note: usage: " + std::string(usage)};
  const std::string_view token = tokenAt(site.rest);
  if (!quotedOnly && ast::isReservedWord(identifierAt(site.rest)) && !token.empty()) {
    notes.push_back("note: " + quoted(identifierAt(site.rest)) +
                    " is a keyword; a file of that name must be quoted: \"" +
                    std::string(identifierAt(site.rest)) + "\"");
  }
  const char* expected = quotedOnly ? " expects a quoted file name, found " : " expects a file name, found ";
  return error(site, "`" + std::string(keyword) + "`" + expected + describeFound(site.rest),
               std::move(notes));
}

Diagnostic missingPixmapFileError(const ErrorSite& site, const ParseState& state) {
  Diagnostic diagnostic =
      missingFileNameError(site, "makePixmap", false, "makePixmap INDEX FILE");
  if (!state.operands.empty()) {
    const ast::Expression& index = state.operands.back().expression;
    if (const auto* name = std::get_if<ast::NameReference>(&index.node)) {
      diagnostic.notes.push_back("note: " + error_text::quoted(name->name) + " at " +
                                 lineAndColumnOf(index.location) +
                                 " was read as the pixmap index; is the index missing?");
    }
  }
  return diagnostic;
}

Diagnostic unterminatedStringError(const ErrorSite& site, const ParseState& state) {
  Diagnostic diagnostic = error(site, "unterminated string: the `\"` has no closing `\"` on its line",
                                {"note: a string cannot span lines"});
  diagnostic.location = state.pendingPathLocation;
  return diagnostic;
}

}  // namespace hillray::grammar
