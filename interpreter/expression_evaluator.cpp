#include "interpreter/expression_evaluator.hpp"

#include "grammar/diagnostic.hpp"
#include "grammar/did_you_mean.hpp"

#include <cmath>
#include <functional>
#include <string>

namespace hillray {
namespace {

[[noreturn]] void fail(const SourceLocation& location, std::string message,
                       std::vector<std::string> notes = {}) {
  throw SourceError(Diagnostic{Severity::error, location, std::move(message), std::move(notes)});
}

// A function the expressions may call. Angles are in radians, as in POV-Ray and C; use
// radians(deg) and degrees(rad) to convert (Hill's `rotate` alone takes degrees).
struct BuiltinFunction {
  const char* name;
  int arity;
  double (*apply)(const double* arguments);
};

const BuiltinFunction builtinFunctions[] = {
    {"sqrt", 1, [](const double* a) { return std::sqrt(a[0]); }},
    {"abs", 1, [](const double* a) { return std::abs(a[0]); }},
    {"sin", 1, [](const double* a) { return std::sin(a[0]); }},
    {"cos", 1, [](const double* a) { return std::cos(a[0]); }},
    {"tan", 1, [](const double* a) { return std::tan(a[0]); }},
    {"asin", 1, [](const double* a) { return std::asin(a[0]); }},
    {"acos", 1, [](const double* a) { return std::acos(a[0]); }},
    {"atan", 1, [](const double* a) { return std::atan(a[0]); }},
    {"atan2", 2, [](const double* a) { return std::atan2(a[0], a[1]); }},
    {"exp", 1, [](const double* a) { return std::exp(a[0]); }},
    {"log", 1, [](const double* a) { return std::log(a[0]); }},
    {"pow", 2, [](const double* a) { return std::pow(a[0], a[1]); }},
    {"floor", 1, [](const double* a) { return std::floor(a[0]); }},
    {"ceil", 1, [](const double* a) { return std::ceil(a[0]); }},
    {"round", 1, [](const double* a) { return std::round(a[0]); }},
    {"min", 2, [](const double* a) { return std::fmin(a[0], a[1]); }},
    {"max", 2, [](const double* a) { return std::fmax(a[0], a[1]); }},
    {"mod", 2, [](const double* a) { return std::fmod(a[0], a[1]); }},
    {"radians", 1, [](const double* a) { return a[0] * (M_PI / 180.0); }},
    {"degrees", 1, [](const double* a) { return a[0] * (180.0 / M_PI); }},
};

// Names every script can use without binding them. `clock` is the animation clock, 0 unless
// the command line sets it (--frames, -D clock=...: EvaluationOptions::predefinedNames), as in
// POV-Ray. A script may bind either name itself.
struct BuiltinConstant {
  const char* name;
  double value;
};
const BuiltinConstant builtinConstants[] = {{"pi", M_PI}, {"clock", 0.0}};

double finiteOrFail(double value, const SourceLocation& location, const std::string& what) {
  if (!std::isfinite(value)) {
    fail(location, what + " does not give a finite number (" +
                       (std::isnan(value) ? std::string("not a number") : std::string("infinite")) +
                       ")");
  }
  return value;
}

class Evaluator {
 public:
  explicit Evaluator(const Environment& environment) : environment_(environment) {}

  double operator()(const ast::Expression& expression) const {
    return std::visit([&](const auto& node) { return evaluate(node, expression.location); },
                      expression.node);
  }

 private:
  double evaluate(const ast::NumberLiteral& literal, const SourceLocation&) const {
    return literal.value;
  }

  double evaluate(const ast::NameReference& reference, const SourceLocation& location) const {
    if (const auto value = environment_.lookup(reference.name)) return *value;
    for (const BuiltinConstant& constant : builtinConstants) {
      if (reference.name == constant.name) return constant.value;
    }
    std::vector<std::string> candidates = environment_.visibleNames();
    for (const BuiltinConstant& constant : builtinConstants) candidates.push_back(constant.name);
    std::vector<std::string> notes;
    addDidYouMean(notes, reference.name, candidates, "names");
    fail(location, quotedText(reference.name) + " is not defined (bind it with `let`)",
         std::move(notes));
  }

  double evaluate(const ast::UnaryExpression& unary, const SourceLocation&) const {
    const double operand = (*this)(*unary.operand);
    switch (unary.op) {
      case ast::UnaryOperator::negate: return -operand;
      case ast::UnaryOperator::logicalNot: return operand == 0.0 ? 1.0 : 0.0;
    }
    return 0.0;
  }

  double evaluate(const ast::BinaryExpression& binary, const SourceLocation& location) const {
    const double left = (*this)(*binary.left);
    // && and || evaluate their right side only when it decides the result.
    if (binary.op == ast::BinaryOperator::logicalAnd) {
      return left != 0.0 && (*this)(*binary.right) != 0.0 ? 1.0 : 0.0;
    }
    if (binary.op == ast::BinaryOperator::logicalOr) {
      return left != 0.0 || (*this)(*binary.right) != 0.0 ? 1.0 : 0.0;
    }
    const double right = (*this)(*binary.right);
    switch (binary.op) {
      case ast::BinaryOperator::add: return finiteOrFail(left + right, location, "this sum");
      case ast::BinaryOperator::subtract:
        return finiteOrFail(left - right, location, "this difference");
      case ast::BinaryOperator::multiply:
        return finiteOrFail(left * right, location, "this product");
      case ast::BinaryOperator::divide:
        if (right == 0.0) fail(location, "division by zero");
        return finiteOrFail(left / right, location, "this division");
      case ast::BinaryOperator::power:
        return finiteOrFail(std::pow(left, right), location, "this power");
      case ast::BinaryOperator::less: return left < right;
      case ast::BinaryOperator::lessEqual: return left <= right;
      case ast::BinaryOperator::greater: return left > right;
      case ast::BinaryOperator::greaterEqual: return left >= right;
      case ast::BinaryOperator::equal: return left == right;
      case ast::BinaryOperator::notEqual: return left != right;
      case ast::BinaryOperator::logicalAnd:
      case ast::BinaryOperator::logicalOr: break;  // handled above
    }
    return 0.0;
  }

  double evaluate(const ast::CallExpression& call, const SourceLocation& location) const {
    for (const BuiltinFunction& function : builtinFunctions) {
      if (call.function != function.name) continue;
      if (static_cast<int>(call.arguments.size()) != function.arity) {
        fail(location, "`" + call.function + "` takes " + std::to_string(function.arity) +
                           (function.arity == 1 ? " argument" : " arguments") + ", not " +
                           std::to_string(call.arguments.size()));
      }
      double arguments[2] = {0.0, 0.0};
      for (size_t i = 0; i < call.arguments.size(); ++i) arguments[i] = (*this)(call.arguments[i]);
      return finiteOrFail(function.apply(arguments), location, "`" + call.function + "` here");
    }
    std::vector<std::string> notes;
    addDidYouMean(notes, call.function, builtinFunctionNames(), "names");
    fail(location, "unknown function " + quotedText(call.function), std::move(notes));
  }

  const Environment& environment_;
};

}  // namespace

double evaluateExpression(const ast::Expression& expression, const Environment& environment) {
  return Evaluator(environment)(expression);
}

std::vector<std::string> builtinConstantNames() {
  std::vector<std::string> names;
  for (const BuiltinConstant& constant : builtinConstants) names.emplace_back(constant.name);
  return names;
}

std::vector<std::string> builtinFunctionNames() {
  std::vector<std::string> names;
  for (const BuiltinFunction& function : builtinFunctions) names.emplace_back(function.name);
  return names;
}

}  // namespace hillray
