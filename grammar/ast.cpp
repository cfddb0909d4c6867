#include "grammar/ast.hpp"

#include "grammar/keyword_table.hpp"

#include <charconv>
#include <type_traits>

namespace hillray::ast {

const KeywordInfo& keywordInfo(Keyword keyword) { return keywordTableEntry(keyword); }

std::span<const KeywordInfo> allKeywords() { return keywordTable; }

const CameraFieldInfo& cameraFieldInfo(CameraField field) { return cameraFieldTableEntry(field); }

std::string_view operatorSpelling(UnaryOperator op) {
  return op == UnaryOperator::negate ? "-" : "!";
}

std::string_view operatorSpelling(BinaryOperator op) {
  switch (op) {
    case BinaryOperator::add: return "+";
    case BinaryOperator::subtract: return "-";
    case BinaryOperator::multiply: return "*";
    case BinaryOperator::divide: return "/";
    case BinaryOperator::power: return "^";
    case BinaryOperator::less: return "<";
    case BinaryOperator::lessEqual: return "<=";
    case BinaryOperator::greater: return ">";
    case BinaryOperator::greaterEqual: return ">=";
    case BinaryOperator::equal: return "==";
    case BinaryOperator::notEqual: return "!=";
    case BinaryOperator::logicalAnd: return "&&";
    case BinaryOperator::logicalOr: return "||";
  }
  return "?";
}

std::string formatExpression(const Expression& expression) {
  return std::visit(
      [](const auto& node) -> std::string {
        using Node = std::decay_t<decltype(node)>;
        if constexpr (std::is_same_v<Node, NumberLiteral>) {
          char buffer[32];
          const auto result = std::to_chars(buffer, buffer + sizeof buffer, node.value);
          return std::string(buffer, result.ptr);
        } else if constexpr (std::is_same_v<Node, NameReference>) {
          return node.name;
        } else if constexpr (std::is_same_v<Node, UnaryExpression>) {
          return "(" + std::string(operatorSpelling(node.op)) + formatExpression(*node.operand) +
                 ")";
        } else if constexpr (std::is_same_v<Node, BinaryExpression>) {
          return "(" + formatExpression(*node.left) + " " + std::string(operatorSpelling(node.op)) +
                 " " + formatExpression(*node.right) + ")";
        } else {
          std::string text = node.function + "(";
          for (std::size_t i = 0; i < node.arguments.size(); ++i) {
            if (i > 0) text += ", ";
            text += formatExpression(node.arguments[i]);
          }
          return text + ")";
        }
      },
      expression.node);
}

}  // namespace hillray::ast
