// Messages for expressions: a missing operand, a missing `)`, a keyword used as a name.

#include "grammar/error_text.hpp"
#include "grammar/errors.hpp"

#include <string>
#include <vector>

namespace hillray::grammar {

using namespace error_text;

// At the end of the input inside parentheses, what matters is the `(` never closed.
Diagnostic unclosedParenthesisError(const ErrorSite& site, const ParseState& state) {
  const SourceLocation& open = state.openParentheses.back();
  return Diagnostic{Severity::error, open, "`(` opened here is never closed",
                    {"note: the file ends at line " + lineOf(site.location) +
                     "; add a `)` to close it"}};
}

namespace {

// Notes for an operator-like thing that is not one: `=`, `&`, `|`, `**`.
void addOperatorNotes(std::string_view rest, std::vector<std::string>& notes) {
  if (rest.substr(0, 1) == "=") notes.push_back("note: compare with `==`");
  if (rest.substr(0, 1) == "&") notes.push_back("note: `and` is `&&`");
  if (rest.substr(0, 1) == "|") notes.push_back("note: `or` is `||`");
}

}  // namespace

Diagnostic expectedExpressionError(const ErrorSite& site, const ParseState& state,
                                   std::string_view after) {
  if (site.rest.empty() && !state.openParentheses.empty()) {
    return unclosedParenthesisError(site, state);
  }
  std::string message = "expected an expression";
  if (!after.empty()) message += " " + std::string(after);
  message += ", found " + describeExpressionFound(site.rest);
  std::vector<std::string> notes{
      "note: an expression is a number, a name, a call `f(x)`, `(...)` or an operator applied "
      "to them"};
  return error(site, std::move(message), std::move(notes));
}

Diagnostic closingParenthesisError(const ErrorSite& site, const ParseState& state,
                                   std::string_view expected, std::string_view inside) {
  if (site.rest.empty() && !state.openParentheses.empty()) {
    return unclosedParenthesisError(site, state);
  }
  std::string message = "expected " + std::string(expected);
  if (!inside.empty()) message += " in " + std::string(inside);
  message += ", found " + describeExpressionFound(site.rest);
  std::vector<std::string> notes;
  if (!state.openParentheses.empty()) {
    notes.push_back("note: to close the `(` at " + lineAndColumnOf(state.openParentheses.back()));
  }
  if (expected == "`)`") {
    if (site.rest.substr(0, 1) == ",") {
      notes.push_back("note: parentheses hold one expression; arguments are separated by white "
                      "space: translate (a) (b) 0");
    } else if (!site.rest.empty() &&
               (isDigit(site.rest.front()) || isLetter(site.rest.front()) ||
                site.rest.front() == '.' || site.rest.front() == '(')) {
      notes.push_back("note: parentheses hold one expression: write (1 - 2) for a difference, "
                      "or separate arguments as 1 -2 without parentheses");
    }
  }
  addOperatorNotes(site.rest, notes);
  return error(site, std::move(message), std::move(notes));
}

Diagnostic valueEndError(const ErrorSite& site) {
  return error(site, "unexpected " + describeExpressionFound(site.rest) + " after the value",
               {"note: a value is one expression, as after `let NAME =`"});
}

Diagnostic keywordAsNameError(const ErrorSite& site) {
  const std::string_view word = identifierAt(site.rest);
  return error(site, quotedText(word) + " is a keyword, not a name",
               {"note: keywords are reserved and cannot be variables or functions"});
}

}  // namespace hillray::grammar
