// What error messages quote: the token found (shown with quotedText(), diagnostic.hpp), lines
// and columns, the statement words. Shared by errors.cpp and errors_expression.cpp.

#include "grammar/error_text.hpp"

#include "grammar/keyword_table.hpp"

#include <string>
#include <vector>

namespace hillray::grammar::error_text {

namespace {

bool isSeparatorStart(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f' ||
         c == '!';
}
bool isIdentifierChar(char c) { return isLetter(c) || isDigit(c) || c == '.' || c == '_'; }

}  // namespace

bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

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
  return quotedText(tokenAt(rest));
}

std::string describeExpressionFound(std::string_view rest) {
  if (rest.empty()) return "end of file";
  return quotedText(expressionTokenAt(rest));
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

}  // namespace hillray::grammar::error_text
