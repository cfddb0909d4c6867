#pragma once
// What the expression rules (rules_expression.hpp) build: operands on ParseState::operands,
// operators on ParseState::operators, combined by the rule that finishes each operation.

#include "grammar/diagnostic.hpp"
#include "grammar/number_conversion.hpp"
#include "grammar/parse_state.hpp"
#include "grammar/rules.hpp"

#include <algorithm>
#include <string>
#include <utility>

namespace hillray::grammar {

// The location of the start of an action's matched text.
template <typename ActionInput>
SourceLocation locationOf(const ActionInput& in, const ParseState& state) {
  const auto& at = in.iterator();
  return SourceLocation{state.file, static_cast<std::uint32_t>(at.line),
                        static_cast<std::uint32_t>(at.column)};
}

template <typename Rule>
struct action : pegtl::nothing<Rule> {};

// ---- Limits -------------------------------------------------------------------------------

// Called before the grammar descends into a `(`, a unary operator's operand or `^`'s.
inline void enterExpressionNesting(ParseState& state, SourceLocation where) {
  if (state.expressionNesting >= maxExpressionNesting) {
    std::vector<std::string> notes;
    if (!state.openParentheses.empty()) {
      const SourceLocation& outer = state.openParentheses.front();
      notes.push_back("note: the outermost open `(` is at line " + std::to_string(outer.line) +
                      ", column " + std::to_string(outer.column));
    }
    throw SourceError(Diagnostic{
        Severity::error, where,
        "expression is nested too deeply (more than " + std::to_string(maxExpressionNesting) +
            " levels of parentheses, unary operators and `^`)",
        std::move(notes)});
  }
  ++state.expressionNesting;
}

inline void pushOperand(ParseState& state, ast::Expression expression, std::size_t depth) {
  if (depth > maxExpressionDepth) {
    throw SourceError(Diagnostic{Severity::error, expression.location,
                                 "expression is too deep (more than " +
                                     std::to_string(maxExpressionDepth) +
                                     " levels of operators and calls)",
                                 {"note: split it with `let`"}});
  }
  state.operands.push_back(Operand{std::move(expression), depth});
}

// ---- Operands -----------------------------------------------------------------------------

template <typename ActionInput>
void applyNumber(const ActionInput& in, ParseState& state) {
  const SourceLocation where = locationOf(in, state);
  const auto value = convertNumber(in.string_view());
  if (!value) {
    throw SourceError(Diagnostic{Severity::error, where,
                                 "number out of range: `" + in.string() +
                                     "` is too large for a double",
                                 {}});
  }
  pushOperand(state, ast::Expression{where, ast::NumberLiteral{*value}}, 1);
}

template <>
struct action<number> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) { applyNumber(in, state); }
};

template <>
struct action<unsigned_number> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) { applyNumber(in, state); }
};

template <>
struct action<variable_name> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    pushOperand(state, ast::Expression{locationOf(in, state), ast::NameReference{in.string()}}, 1);
  }
};

// ---- Parentheses and calls ----------------------------------------------------------------

template <>
struct action<paren_open> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    const SourceLocation where = locationOf(in, state);
    enterExpressionNesting(state, where);
    state.openParentheses.push_back(where);
  }
};

template <>
struct action<paren_close> {
  static void apply0(ParseState& state) {
    state.openParentheses.pop_back();
    --state.expressionNesting;
  }
};

// The name just read becomes the function of a call.
template <>
struct action<list_open<call_tag>> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    const SourceLocation where = locationOf(in, state);
    enterExpressionNesting(state, where);
    state.openParentheses.push_back(where);
    ast::Expression callee = state.popOperand();
    state.calls.push_back(PendingCall{std::move(std::get<ast::NameReference>(callee.node).name),
                                      callee.location, state.operands.size()});
  }
};

template <>
struct action<list_close<call_tag>> {
  static void apply0(ParseState& state) {
    PendingCall call = std::move(state.calls.back());
    state.calls.pop_back();
    state.openParentheses.pop_back();
    --state.expressionNesting;
    std::size_t depth = 0;
    std::vector<ast::Expression> arguments;
    for (std::size_t i = call.firstArgument; i < state.operands.size(); ++i) {
      depth = std::max(depth, state.operands[i].depth);
      arguments.push_back(std::move(state.operands[i].expression));
    }
    state.operands.resize(call.firstArgument);
    pushOperand(state,
                ast::Expression{call.location,
                                ast::CallExpression{std::move(call.function), std::move(arguments)}},
                depth + 1);
  }
};

// ---- Operators ----------------------------------------------------------------------------

inline ast::BinaryOperator binaryOperatorSpelled(std::string_view spelling) {
  for (int i = 0; i <= static_cast<int>(ast::BinaryOperator::logicalOr); ++i) {
    const auto op = static_cast<ast::BinaryOperator>(i);
    if (ast::operatorSpelling(op) == spelling) return op;
  }
  throw std::logic_error("no binary operator " + std::string(spelling));
}

template <typename ActionInput>
void pushOperator(const ActionInput& in, ParseState& state,
                  std::variant<ast::UnaryOperator, ast::BinaryOperator, std::monostate> op) {
  state.operators.push_back(PendingOperator{op, in.string_view(), locationOf(in, state)});
}

template <>
struct action<unary_operator> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    const char c = in.peek_char();
    if (c == '-') pushOperator(in, state, ast::UnaryOperator::negate);
    else if (c == '!') pushOperator(in, state, ast::UnaryOperator::logicalNot);
    else pushOperator(in, state, std::monostate{});  // unary + changes nothing
    enterExpressionNesting(state, state.operators.back().location);
  }
};

// -x, !x, +x. A minus on a number literal is folded into it, so `-3` is the literal -3 in
// every context (located at the `-`), as an argument `-3` is.
template <>
struct action<prefixed> {
  static void apply0(ParseState& state) {
    const PendingOperator pending = state.operators.back();
    state.operators.pop_back();
    --state.expressionNesting;
    if (std::holds_alternative<std::monostate>(pending.op)) return;
    Operand operand = std::move(state.operands.back());
    state.operands.pop_back();
    const auto op = std::get<ast::UnaryOperator>(pending.op);
    if (auto* literal = std::get_if<ast::NumberLiteral>(&operand.expression.node);
        literal != nullptr && op == ast::UnaryOperator::negate) {
      literal->value = -literal->value;
      operand.expression.location = pending.location;
      state.operands.push_back(std::move(operand));
      return;
    }
    pushOperand(state,
                ast::Expression{pending.location,
                                ast::UnaryExpression{op, std::make_unique<ast::Expression>(
                                                             std::move(operand.expression))}},
                operand.depth + 1);
  }
};

template <typename Operator>
struct binary_operator_action {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    pushOperator(in, state, binaryOperatorSpelled(in.string_view()));
  }
};
template <>
struct action<product_operator> : binary_operator_action<product_operator> {};
template <>
struct action<sum_operator> : binary_operator_action<sum_operator> {};
template <>
struct action<comparison_operator> : binary_operator_action<comparison_operator> {};
template <>
struct action<and_operator> : binary_operator_action<and_operator> {};
template <>
struct action<or_operator> : binary_operator_action<or_operator> {};

template <>
struct action<power_operator> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    pushOperator(in, state, ast::BinaryOperator::power);
    enterExpressionNesting(state, state.operators.back().location);
  }
};

// left op right: a BinaryExpression located at its operator.
inline void combineBinary(ParseState& state) {
  const PendingOperator pending = state.operators.back();
  state.operators.pop_back();
  Operand right = std::move(state.operands.back());
  state.operands.pop_back();
  Operand left = std::move(state.operands.back());
  state.operands.pop_back();
  pushOperand(state,
              ast::Expression{pending.location,
                              ast::BinaryExpression{
                                  std::get<ast::BinaryOperator>(pending.op),
                                  std::make_unique<ast::Expression>(std::move(left.expression)),
                                  std::make_unique<ast::Expression>(std::move(right.expression))}},
              std::max(left.depth, right.depth) + 1);
}

template <>
struct action<power_tail> {
  static void apply0(ParseState& state) {
    --state.expressionNesting;
    combineBinary(state);
  }
};

template <typename Operator, typename Level>
struct action<binary_tail<Operator, Level>> {
  static void apply0(ParseState& state) { combineBinary(state); }
};

}  // namespace hillray::grammar
