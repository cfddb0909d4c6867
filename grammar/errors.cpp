// The messages for statements (errors.hpp); expressions are in errors_expression.cpp.

#include "grammar/errors.hpp"

#include "grammar/curly_quotes.hpp"
#include "grammar/did_you_mean.hpp"
#include "grammar/error_text.hpp"
#include "grammar/keyword_table.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace hillray::grammar {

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

// "note: usage: USAGE", the one form of every usage note.
std::string usageNote(std::string_view usage) { return "note: usage: " + std::string(usage); }

// A fixed-arity keyword's usage: "note: usage: translate dx dy dz".
std::string usageNote(std::string_view keyword, std::string_view parameters) {
  if (parameters.empty()) return usageNote(keyword);
  return usageNote(std::string(keyword) + " " + std::string(parameters));
}

// The usage of a statement that declares or names something, and what a name is.
std::string nameUsageNote(std::string_view usage) {
  return usageNote(usage) + " (a name is a letter, then letters, digits, `.` or `_`)";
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
    notes.push_back("note: an expression argument must be in parentheses: (" + shownText(token) + ")");
  }
}

bool isStatementWord(std::string_view word) {
  const auto words = statementWords();
  return std::find(words.begin(), words.end(), word) != words.end();
}

}  // namespace

void addCurlyQuoteNote(Diagnostic& diagnostic, const ErrorSite& site) {
  if (auto note = curlyQuoteNote(tokenAt(site.rest))) diagnostic.notes.push_back(std::move(*note));
}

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
  std::vector<std::string> notes{usageNote(usage)};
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
    addDidYouMean(notes, word, statementWords(), "keywords");
    return error(site, "unknown statement " + quotedText(word), std::move(notes));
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
      return error(site, "unexpected number " + quotedText(token) + ", expected a statement",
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
               {nameUsageNote(usage)});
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
               {nameUsageNote(usage)});
}

Diagnostic missingOpenBraceError(const ErrorSite& site, std::string_view after,
                                 std::string_view usage) {
  return error(site,
               "expected `{` after `" + std::string(after) + "`, found " +
                   describeFound(site.rest),
               {usageNote(usage)});
}

Diagnostic expectedAfterError(const ErrorSite& site, std::string_view expected,
                              std::string_view after, std::string_view usage) {
  std::vector<std::string> notes{usageNote(usage)};
  if (!site.rest.empty() && isLetter(site.rest.front())) {
    const std::string_view word = identifierAt(site.rest);
    // Suggest only the words that were expected (`form` -> `from`).
    std::vector<std::string_view> candidates;
    for (const std::string_view candidate : {"from", "to", "step", "if"}) {
      if (expected.find("`" + std::string(candidate) + "`") != std::string_view::npos) {
        candidates.push_back(candidate);
      }
    }
    addDidYouMean(notes, word, candidates, "keywords");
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
    message = "unknown camera setting " + quotedText(word) +
              " (expected eye, look, up or viewAngle)";
    addDidYouMean(notes, word, cameraFieldWords(), "keywords");
    addForgottenBraceNote(word, "camera", state, notes);
  } else {
    message = "expected a camera setting (eye, look, up or viewAngle), found " +
              describeFound(site.rest);
  }
  return error(site, std::move(message), std::move(notes));
}

Diagnostic unknownPolyhedronItemError(const ErrorSite& site, const ParseState& state) {
  std::vector<std::string> notes{usageNote(polyhedronUsage)};
  if (!site.rest.empty() && isLetter(site.rest.front())) {
    const std::string_view word = identifierAt(site.rest);
    const std::string_view expected[] = {ast::wordTableEntry(ast::Word::face).spelling};
    addDidYouMean(notes, word, expected, "keywords");
    addForgottenBraceNote(word, "polyhedron", state, notes);
    return error(site, "unknown polyhedron item " + quotedText(word) + " (expected `face`)",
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
  std::vector<std::string> notes{usageNote(usage)};
  const std::string_view token = tokenAt(site.rest);
  if (!quotedOnly && ast::isReservedWord(identifierAt(site.rest)) && !token.empty()) {
    notes.push_back("note: " + quotedText(identifierAt(site.rest)) +
                    " is a keyword; a file of that name must be quoted: \"" +
                    std::string(identifierAt(site.rest)) + "\"");
  }
  const char* expected = quotedOnly ? " expects a quoted file name, found " : " expects a file name, found ";
  return error(site, "`" + std::string(keyword) + "`" + expected + describeFound(site.rest),
               std::move(notes));
}

Diagnostic missingPixmapFileError(const ErrorSite& site, const ParseState& state) {
  Diagnostic diagnostic =
      missingFileNameError(site, "makePixmap", false, pixmapUsage);
  if (!state.operands.empty()) {
    const ast::Expression& index = state.operands.back().expression;
    if (const auto* name = std::get_if<ast::NameReference>(&index.node)) {
      diagnostic.notes.push_back("note: " + quotedText(name->name) + " at " +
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
