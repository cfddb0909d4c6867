// Expressions: precedence, associativity, calls, names, locations, comments inside them, and
// Hill's rule that a space-separated list of numbers is a list, never a subtraction.

#include "grammar/parser.hpp"
#include "tests/grammar/grammar_test_support.hpp"

#include <gtest/gtest.h>

#include <string>
#include <variant>

namespace hillray {
namespace {

using grammar_test::commandAt;
using grammar_test::expectAt;
using grammar_test::expectError;
using grammar_test::formatted;
using grammar_test::letValue;
using grammar_test::nodeAt;
using grammar_test::numberOf;

TEST(ParserExpressions, Precedence) {
  EXPECT_EQ(letValue("1 + 2 * 3"), "(1 + (2 * 3))");
  EXPECT_EQ(letValue("1 * 2 + 3"), "((1 * 2) + 3)");
  EXPECT_EQ(letValue("a || b && c"), "(a || (b && c))");
  EXPECT_EQ(letValue("a && b || c"), "((a && b) || c)");
  EXPECT_EQ(letValue("a < b && c >= d"), "((a < b) && (c >= d))");
  EXPECT_EQ(letValue("1 + 2 < 3 * 4"), "((1 + 2) < (3 * 4))");
  EXPECT_EQ(letValue("-a * b"), "((-a) * b)");
  EXPECT_EQ(letValue("!a && b"), "((!a) && b)");
  EXPECT_EQ(letValue("2 * 3 ^ 2"), "(2 * (3 ^ 2))");
  EXPECT_EQ(letValue("(1 + 2) * 3"), "((1 + 2) * 3)");
}

TEST(ParserExpressions, Associativity) {
  EXPECT_EQ(letValue("1 - 2 - 3"), "((1 - 2) - 3)");
  EXPECT_EQ(letValue("8 / 4 / 2"), "((8 / 4) / 2)");
  EXPECT_EQ(letValue("a || b || c"), "((a || b) || c)");
  EXPECT_EQ(letValue("2 ^ 3 ^ 2"), "(2 ^ (3 ^ 2))");
}

TEST(ParserExpressions, UnaryMinusAndPower) {
  // -2^2 = -(2^2): the minus applies to the power.
  EXPECT_EQ(letValue("-2^2"), "(-(2 ^ 2))");
  EXPECT_EQ(letValue("2^-1"), "(2 ^ -1)");
  EXPECT_EQ(letValue("--a"), "(-(-a))");
  EXPECT_EQ(letValue("!!a"), "(!(!a))");
  EXPECT_EQ(letValue("- - 3"), "3");  // a minus on a literal is folded into it
  EXPECT_EQ(letValue("+3"), "3");    // unary plus changes nothing
  EXPECT_EQ(letValue("+a"), "a");
}

TEST(ParserExpressions, NegativeLiteralsAreLiterals) {
  const ast::Program program = parseText("let x = -3.5", "n.sdl");
  const auto& value = nodeAt<ast::Let>(program.statements, 0).value;
  EXPECT_EQ(numberOf(value), -3.5);
  expectAt(value.location, 1, 9);
}

TEST(ParserExpressions, Comparisons) {
  EXPECT_EQ(letValue("a < b"), "(a < b)");
  EXPECT_EQ(letValue("a <= b"), "(a <= b)");
  EXPECT_EQ(letValue("a > b"), "(a > b)");
  EXPECT_EQ(letValue("a >= b"), "(a >= b)");
  EXPECT_EQ(letValue("a == b"), "(a == b)");
  EXPECT_EQ(letValue("a != b"), "(a != b)");
  EXPECT_EQ(letValue("a!=b"), "(a != b)");
}

TEST(ParserExpressions, ComparisonsDoNotChain) {
  expectError("let x = (1 < 2 < 3)", 1, 16, "expected `)`, found `<`");
  expectError("if (a == b == c) {}", 1, 12, "expected `)` in the condition of `if`, found `==`");
}

TEST(ParserExpressions, OperatorTree) {
  const ast::Program program = parseText("let x = a * (b - 1)", "t.sdl");
  const ast::Expression& value = nodeAt<ast::Let>(program.statements, 0).value;
  const auto& product = std::get<ast::BinaryExpression>(value.node);
  EXPECT_EQ(product.op, ast::BinaryOperator::multiply);
  expectAt(value.location, 1, 11);  // a BinaryExpression is located at its operator
  EXPECT_EQ(std::get<ast::NameReference>(product.left->node).name, "a");
  expectAt(product.left->location, 1, 9);
  const auto& difference = std::get<ast::BinaryExpression>(product.right->node);
  EXPECT_EQ(difference.op, ast::BinaryOperator::subtract);
  expectAt(product.right->location, 1, 16);  // the `-`, not the `(`
  expectAt(difference.right->location, 1, 18);
}

TEST(ParserExpressions, EveryOperatorKind) {
  const struct {
    const char* text;
    ast::BinaryOperator op;
  } cases[] = {
      {"a + b", ast::BinaryOperator::add},         {"a - b", ast::BinaryOperator::subtract},
      {"a * b", ast::BinaryOperator::multiply},    {"a / b", ast::BinaryOperator::divide},
      {"a ^ b", ast::BinaryOperator::power},       {"a < b", ast::BinaryOperator::less},
      {"a <= b", ast::BinaryOperator::lessEqual},  {"a > b", ast::BinaryOperator::greater},
      {"a >= b", ast::BinaryOperator::greaterEqual}, {"a == b", ast::BinaryOperator::equal},
      {"a != b", ast::BinaryOperator::notEqual},   {"a && b", ast::BinaryOperator::logicalAnd},
      {"a || b", ast::BinaryOperator::logicalOr},
  };
  for (const auto& entry : cases) {
    const ast::Program program = parseText(std::string("let x = ") + entry.text, "o.sdl");
    const auto& value = nodeAt<ast::Let>(program.statements, 0).value;
    EXPECT_EQ(std::get<ast::BinaryExpression>(value.node).op, entry.op) << entry.text;
    expectAt(value.location, 1, 11);
  }
  const ast::Program program = parseText("let x = !a let y = -b", "u.sdl");
  const auto& notA = nodeAt<ast::Let>(program.statements, 0).value;
  EXPECT_EQ(std::get<ast::UnaryExpression>(notA.node).op, ast::UnaryOperator::logicalNot);
  expectAt(notA.location, 1, 9);
  const auto& minusB = nodeAt<ast::Let>(program.statements, 1).value;
  EXPECT_EQ(std::get<ast::UnaryExpression>(minusB.node).op, ast::UnaryOperator::negate);
  expectAt(minusB.location, 1, 20);
}

TEST(ParserExpressions, Calls) {
  EXPECT_EQ(letValue("sqrt(2)"), "sqrt(2)");
  EXPECT_EQ(letValue("max(1, a + 2, f())"), "max(1, (a + 2), f())");
  EXPECT_EQ(letValue("f(g(h(x)))"), "f(g(h(x)))");
  EXPECT_EQ(letValue("sin (pi / 2)"), "sin((pi / 2))");  // a space before `(` is allowed here
  EXPECT_EQ(letValue("f( 1 ,2 )"), "f(1, 2)");
  const ast::Program program = parseText("let x = 2 * atan2(y, 1)", "c.sdl");
  const auto& product = std::get<ast::BinaryExpression>(nodeAt<ast::Let>(program.statements, 0).value.node);
  const auto& call = std::get<ast::CallExpression>(product.right->node);
  EXPECT_EQ(call.function, "atan2");
  expectAt(product.right->location, 1, 13);  // the function's name
  ASSERT_EQ(call.arguments.size(), 2u);
  expectAt(call.arguments[1].location, 1, 22);
}

TEST(ParserExpressions, NamesWithDotsAndUnderscoresAndPi) {
  EXPECT_EQ(letValue("my.var_2 + pi"), "(my.var_2 + pi)");
}

TEST(ParserExpressions, WhiteSpaceAndCommentsInside) {
  EXPECT_EQ(letValue("(\n  1 +   ! one\r\n  2 ! two\n)"), "(1 + 2)");
  EXPECT_EQ(letValue("(a ! a comment glued after an operand\n + b)"), "(a + b)");
  EXPECT_EQ(letValue("(a &&\t!b)"), "(a && (!b))");  // `!b` where an operand is expected: not
  EXPECT_EQ(letValue("f(1, ! first\n 2)"), "f(1, 2)");
}

TEST(ParserExpressions, LetValueEndsWhereNoOperatorFollows) {
  const ast::Program program =
      parseText("let x = 1 + 2 ! note\ntranslate x 0 0\nlet y = 3!glued\ncube", "l.sdl");
  ASSERT_EQ(program.statements.size(), 4u);
  EXPECT_EQ(ast::formatExpression(nodeAt<ast::Let>(program.statements, 0).value), "(1 + 2)");
  EXPECT_EQ(ast::formatExpression(nodeAt<ast::Let>(program.statements, 2).value), "3");
  EXPECT_EQ(commandAt(program.statements, 3).keyword, ast::Keyword::cube);
}

TEST(ParserArguments, SpaceSeparatedNumbersAreAListNotASubtraction) {
  const ast::Program program = parseText("translate 1 -2 3", "h.sdl");
  const ast::Command& translate = commandAt(program.statements, 0);
  EXPECT_EQ(formatted(translate.arguments), "1 -2 3");
  expectAt(translate.arguments[1].location, 1, 13);
}

TEST(ParserArguments, InsideParenthesesItIsASubtraction) {
  const ast::Program program = parseText("translate (1 -2) 0 0", "h.sdl");
  EXPECT_EQ(formatted(commandAt(program.statements, 0).arguments), "(1 - 2) 0 0");
  const Diagnostic diagnostic = grammar_test::errorOf("translate (1 -2 3)");
  EXPECT_EQ(diagnostic.message, "expected `)`, found `3`");
  expectAt(diagnostic.location, 1, 17);
  ASSERT_EQ(diagnostic.notes.size(), 2u);
  EXPECT_EQ(diagnostic.notes[0], "note: to close the `(` at line 1, column 11");
}

TEST(ParserArguments, NumbersNamesCallsAndParentheses) {
  const ast::Program program =
      parseText("translate (2*i) 0 (-sqrt(2))\nscale a sqrt(2) (b)\nrotate -30 0 (1) 0", "a.sdl");
  const ast::Command& translate = commandAt(program.statements, 0);
  EXPECT_EQ(formatted(translate.arguments), "(2 * i) 0 (-sqrt(2))");
  expectAt(translate.arguments[0].location, 1, 13);  // the `*`
  expectAt(translate.arguments[2].location, 1, 20);  // the `-`
  const ast::Command& scale = commandAt(program.statements, 1);
  EXPECT_EQ(formatted(scale.arguments), "a sqrt(2) b");
  EXPECT_TRUE(std::holds_alternative<ast::NameReference>(scale.arguments[0].node));
  EXPECT_TRUE(std::holds_alternative<ast::CallExpression>(scale.arguments[1].node));
  expectAt(scale.arguments[1].location, 2, 9);
  expectAt(scale.arguments[2].location, 2, 18);  // the name inside the parentheses
  EXPECT_EQ(formatted(commandAt(program.statements, 2).arguments), "-30 0 1 0");
}

TEST(ParserArguments, ParenthesesMayTouch) {
  const ast::Program program = parseText("translate (1)(2)(3)cube", "t.sdl");
  ASSERT_EQ(program.statements.size(), 2u);
  EXPECT_EQ(formatted(commandAt(program.statements, 0).arguments), "1 2 3");
}

TEST(ParserArguments, AKeywordEndsAList) {
  const ast::Program program = parseText("parameters 4 -1 a (b) 1 cube parameters", "p.sdl");
  ASSERT_EQ(program.statements.size(), 3u);
  EXPECT_EQ(formatted(commandAt(program.statements, 0).arguments), "4 -1 a b 1");
  EXPECT_TRUE(commandAt(program.statements, 2).arguments.empty());
}

TEST(ParserArguments, ANameFollowedByASpacedParenthesisIsTwoArguments) {
  // Only a `(` glued to the name makes a call in an argument list.
  const ast::Program program = parseText("translate f (2) 0", "t.sdl");
  EXPECT_EQ(formatted(commandAt(program.statements, 0).arguments), "f 2 0");
}

TEST(ParserExpressionErrors, MissingOperands) {
  expectError("translate (1 + ) 0 0", 1, 16, "expected an expression after `+`, found `)`");
  expectError("translate () 0 0", 1, 12, "expected an expression after `(`, found `)`");
  expectError("let x = 2 * * 3", 1, 13, "expected an expression after `*`, found `*`");
  expectError("let x = - ", 1, 10, "expected an expression after `-`, found end of file");
  expectError("let x = 2 ^", 1, 12, "expected an expression after `^`, found end of file");
  expectError("let x = f(1,)", 1, 13, "expected an expression in the call, found `)`");
  expectError("let x = (2x)", 1, 10, "expected an expression after `(`, found `2x`");
}

TEST(ParserExpressionErrors, MissingClosingParenthesis) {
  expectError("translate (1 0 0", 1, 14, "expected `)`, found `0`");
  expectError("translate (a = b) 0 0", 1, 14, "expected `)`, found `=`");
  expectError("let x = f(1 2)", 1, 13, "expected `,` or `)` in the call of `f`, found `2`");
  const Diagnostic comma = grammar_test::errorOf("translate (1, 2, 3)");
  EXPECT_EQ(comma.message, "expected `)`, found `,`");
  ASSERT_EQ(comma.notes.size(), 2u);
  EXPECT_EQ(comma.notes[1],
            "note: parentheses hold one expression; arguments are separated by white space: "
            "translate (a) (b) 0");
  EXPECT_EQ(grammar_test::errorOf("let x = (a = b)").notes.back(), "note: compare with `==`");
}

TEST(ParserExpressionErrors, UnclosedParenthesisAtEndOfFile) {
  expectError("translate 0 0 (1 +\n  2\n", 1, 15, "`(` opened here is never closed");
  expectError("let x = f(1, g(2", 1, 15, "`(` opened here is never closed");
  expectError("use f(1,\n", 1, 6, "`(` opened here is never closed");
  expectError("if (a", 1, 4, "`(` opened here is never closed");
  const Diagnostic diagnostic = grammar_test::errorOf("translate (1 +\n\n  2\n");
  ASSERT_EQ(diagnostic.notes.size(), 1u);
  EXPECT_EQ(diagnostic.notes[0], "note: the file ends at line 3; add a `)` to close it");
}

TEST(ParserExpressionErrors, KeywordsAreNotNames) {
  expectError("translate (cube) 0 0", 1, 12, "`cube` is a keyword, not a name");
  expectError("let x = 1 + sphere", 1, 13, "`sphere` is a keyword, not a name");
  expectError("let x = def(1)", 1, 9, "`def` is a keyword, not a name");
  // As a bare argument a keyword is the next statement, so the command is short.
  expectError("translate 1 2 cube", 1, 15, "`translate` expects 3 numbers, found `cube`");
}

TEST(ParserExpressionErrors, ExpressionArgumentsNeedParentheses) {
  const Diagnostic diagnostic = grammar_test::errorOf("translate a+1 0 0");
  EXPECT_EQ(diagnostic.message, "`translate` expects 3 numbers, found `a+1`");
  expectAt(diagnostic.location, 1, 11);
  ASSERT_EQ(diagnostic.notes.size(), 2u);
  EXPECT_EQ(diagnostic.notes[1], "note: an expression argument must be in parentheses: (a+1)");
  EXPECT_EQ(grammar_test::errorOf("scale 2*i 1 1").notes.back(),
            "note: an expression argument must be in parentheses: (2*i)");
  EXPECT_EQ(grammar_test::errorOf("scale 1, 2, 3").notes.back(),
            "note: arguments are separated by white space, not commas");
}

}  // namespace
}  // namespace hillray
