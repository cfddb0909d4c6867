#pragma once
// Helpers shared by errors.cpp and errors_expression.cpp (implemented in error_text.cpp):
// the token found (shown with quotedText(), diagnostic.hpp), lines and columns, and the statement
// words for "did you mean" (did_you_mean.hpp).

#include "grammar/diagnostic.hpp"
#include "grammar/errors.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace hillray::grammar::error_text {

bool isLetter(char c);
bool isDigit(char c);

// The token at the start of `rest`: a brace on its own, else everything up to white space, a
// brace, a comment or the end.
std::string_view tokenAt(std::string_view rest);
// The token at the start of `rest` as expressions see it: a name or number, an operator, or
// one character.
std::string_view expressionTokenAt(std::string_view rest);
std::string_view identifierAt(std::string_view rest);
// "`cube`", or "end of file".
std::string describeFound(std::string_view rest);
std::string describeExpressionFound(std::string_view rest);

// The words that start a statement (every keyword, and the reserved words but `else`).
std::vector<std::string_view> statementWords();

std::string lineOf(const SourceLocation& location);
std::string lineAndColumnOf(const SourceLocation& location);

Diagnostic error(const ErrorSite& site, std::string message, std::vector<std::string> notes = {});

}  // namespace hillray::grammar::error_text
