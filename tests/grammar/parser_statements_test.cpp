// The statements hillray adds to Hill's: let, repeat, if/else, parameterised def and use,
// include, mesh, makePixmap, polyhedron, braced Booleans, and expressions in the camera.

#include "grammar/parser.hpp"
#include "tests/grammar/grammar_test_support.hpp"

#include <gtest/gtest.h>

#include <string>
#include <variant>

namespace hillray {
namespace {

using grammar_test::commandAt;
using grammar_test::errorOf;
using grammar_test::expectAt;
using grammar_test::formatted;
using grammar_test::nodeAt;
using grammar_test::numberOf;

TEST(ParserLet, NameValueAndLocations) {
  const ast::Program program = parseText("cube\n  let width = 2 * (a + 1)\n", "l.sdl");
  const auto& let = nodeAt<ast::Let>(program.statements, 1);
  EXPECT_EQ(let.name, "width");
  expectAt(let.location, 2, 3);
  expectAt(let.nameLocation, 2, 7);
  EXPECT_EQ(ast::formatExpression(let.value), "(2 * (a + 1))");
  expectAt(let.value.location, 2, 17);
}

TEST(ParserLet, AnyArgumentFormAndSpacing) {
  const ast::Program program = parseText("let a=1 let b =(a) let c= -2 let d\n=\nsqrt(a)", "l.sdl");
  ASSERT_EQ(program.statements.size(), 4u);
  EXPECT_EQ(ast::formatExpression(nodeAt<ast::Let>(program.statements, 1).value), "a");
  EXPECT_EQ(ast::formatExpression(nodeAt<ast::Let>(program.statements, 2).value), "-2");
  EXPECT_EQ(ast::formatExpression(nodeAt<ast::Let>(program.statements, 3).value), "sqrt(a)");
}

TEST(ParserRepeat, WithAndWithoutStep) {
  const ast::Program program = parseText(
      "repeat i from 0 to (n - 1) {\n  translate i 0 0 cube\n}\nrepeat j from -1 to 1 step .5 { }",
      "r.sdl");
  ASSERT_EQ(program.statements.size(), 2u);
  const auto& first = nodeAt<ast::Repeat>(program.statements, 0);
  EXPECT_EQ(first.variable, "i");
  expectAt(first.location, 1, 1);
  expectAt(first.variableLocation, 1, 8);
  EXPECT_EQ(ast::formatExpression(first.from), "0");
  expectAt(first.from.location, 1, 15);
  EXPECT_EQ(ast::formatExpression(first.to), "(n - 1)");
  EXPECT_FALSE(first.step.has_value());
  ASSERT_EQ(first.body.size(), 2u);
  EXPECT_EQ(formatted(commandAt(first.body, 0).arguments), "i 0 0");
  const auto& second = nodeAt<ast::Repeat>(program.statements, 1);
  EXPECT_EQ(ast::formatExpression(second.from), "-1");
  ASSERT_TRUE(second.step.has_value());
  EXPECT_EQ(ast::formatExpression(*second.step), "0.5");
  expectAt(second.step->location, 4, 28);
  EXPECT_TRUE(second.body.empty());
}

TEST(ParserRepeat, NestedAndGluedBraces) {
  const ast::Program program =
      parseText("repeat i from 1 to 3{repeat j from 1 to i{sphere}}cube", "n.sdl");
  ASSERT_EQ(program.statements.size(), 2u);
  const auto& outer = nodeAt<ast::Repeat>(program.statements, 0);
  const auto& inner = nodeAt<ast::Repeat>(outer.body, 0);
  EXPECT_EQ(inner.variable, "j");
  EXPECT_EQ(commandAt(inner.body, 0).keyword, ast::Keyword::sphere);
}

TEST(ParserIf, ThenOnly) {
  const ast::Program program = parseText("if (a < 1) { cube } sphere", "i.sdl");
  ASSERT_EQ(program.statements.size(), 2u);
  const auto& conditional = nodeAt<ast::If>(program.statements, 0);
  expectAt(conditional.location, 1, 1);
  EXPECT_EQ(ast::formatExpression(conditional.condition), "(a < 1)");
  expectAt(conditional.condition.location, 1, 7);
  ASSERT_EQ(conditional.thenBody.size(), 1u);
  EXPECT_TRUE(conditional.elseBody.empty());
}

TEST(ParserIf, ElseAndElseIfChain) {
  const ast::Program program = parseText(
      "if (a) { cube }\nelse if (b) { sphere }\nelse if (c) { cone } else { torus torus }\nteapot",
      "i.sdl");
  ASSERT_EQ(program.statements.size(), 2u);
  // An `else if` is an If alone in the elseBody of the one before it.
  const auto& first = nodeAt<ast::If>(program.statements, 0);
  EXPECT_EQ(ast::formatExpression(first.condition), "a");
  ASSERT_EQ(first.elseBody.size(), 1u);
  const auto& second = nodeAt<ast::If>(first.elseBody, 0);
  expectAt(second.location, 2, 6);  // its `if`
  EXPECT_EQ(ast::formatExpression(second.condition), "b");
  EXPECT_EQ(commandAt(second.thenBody, 0).keyword, ast::Keyword::sphere);
  ASSERT_EQ(second.elseBody.size(), 1u);
  const auto& third = nodeAt<ast::If>(second.elseBody, 0);
  EXPECT_EQ(commandAt(third.thenBody, 0).keyword, ast::Keyword::cone);
  ASSERT_EQ(third.elseBody.size(), 2u);
  EXPECT_EQ(commandAt(third.elseBody, 1).keyword, ast::Keyword::torus);
  EXPECT_EQ(commandAt(program.statements, 1).keyword, ast::Keyword::teapot);
}

TEST(ParserIf, NestedIfsTakeTheirOwnElse) {
  const ast::Program program =
      parseText("if (a) { if (b) { cube } else { sphere } } else { cone }", "i.sdl");
  const auto& outer = nodeAt<ast::If>(program.statements, 0);
  const auto& inner = nodeAt<ast::If>(outer.thenBody, 0);
  EXPECT_EQ(commandAt(inner.elseBody, 0).keyword, ast::Keyword::sphere);
  EXPECT_EQ(commandAt(outer.elseBody, 0).keyword, ast::Keyword::cone);
}

TEST(ParserIf, CommentsBetweenItsParts) {
  const ast::Program program =
      parseText("if ! why\n (x != 0 ! nonzero\n) ! then\n{ cube } ! done\nelse ! otherwise\n{ }",
                "i.sdl");
  ASSERT_EQ(program.statements.size(), 1u);
  EXPECT_EQ(ast::formatExpression(nodeAt<ast::If>(program.statements, 0).condition), "(x != 0)");
}

TEST(ParserDefinitions, Parameters) {
  const ast::Program program =
      parseText("def leg(h, w) { scale w h w cube }\ndef plain() {}\ndef old{}", "p.sdl");
  const auto& leg = nodeAt<ast::Definition>(program.statements, 0);
  EXPECT_EQ(leg.name, "leg");
  ASSERT_EQ(leg.parameters.size(), 2u);
  EXPECT_EQ(leg.parameters[0].name, "h");
  expectAt(leg.parameters[0].location, 1, 9);
  EXPECT_EQ(leg.parameters[1].name, "w");
  expectAt(leg.parameters[1].location, 1, 12);
  EXPECT_EQ(formatted(commandAt(leg.body, 0).arguments), "w h w");
  EXPECT_TRUE(nodeAt<ast::Definition>(program.statements, 1).parameters.empty());
  EXPECT_TRUE(nodeAt<ast::Definition>(program.statements, 2).parameters.empty());
}

TEST(ParserDefinitions, ParametersWithSpacesAndComments) {
  const ast::Program program = parseText("def f ( a ! first\n , b ) { }", "p.sdl");
  EXPECT_EQ(nodeAt<ast::Definition>(program.statements, 0).parameters.size(), 2u);
}

TEST(ParserUse, Arguments) {
  const ast::Program program = parseText("use leg(1, (2*x), y)\nuse plain()\nuse old", "u.sdl");
  const auto& leg = nodeAt<ast::Use>(program.statements, 0);
  EXPECT_EQ(leg.name, "leg");
  expectAt(leg.location, 1, 1);
  EXPECT_EQ(formatted(leg.arguments), "1 (2 * x) y");
  expectAt(leg.arguments[2].location, 1, 19);
  EXPECT_TRUE(nodeAt<ast::Use>(program.statements, 1).arguments.empty());
  EXPECT_TRUE(nodeAt<ast::Use>(program.statements, 2).arguments.empty());
}

TEST(ParserUse, ArgumentsAreFullExpressions) {
  const ast::Program program = parseText("use f (a + 1, -b ^ 2, g(c, d) < 3)", "u.sdl");
  EXPECT_EQ(formatted(nodeAt<ast::Use>(program.statements, 0).arguments),
            "(a + 1) (-(b ^ 2)) (g(c, d) < 3)");
}

TEST(ParserInclude, QuotedPath) {
  const ast::Program program =
      parseText("include \"parts/table.sdl\"\ninclude \"my \\\"best\\\" \\\\ part.sdl\"", "i.sdl");
  const auto& first = nodeAt<ast::Include>(program.statements, 0);
  EXPECT_EQ(first.path, "parts/table.sdl");
  expectAt(first.location, 1, 1);
  expectAt(first.pathLocation, 1, 9);  // the opening quote
  EXPECT_EQ(nodeAt<ast::Include>(program.statements, 1).path, "my \"best\" \\ part.sdl");
}

TEST(ParserInclude, BackslashesOtherwiseStay) {
  const ast::Program program = parseText("include \"..\\meshes\\a.sdl\"", "i.sdl");
  EXPECT_EQ(nodeAt<ast::Include>(program.statements, 0).path, "..\\meshes\\a.sdl");
}

TEST(ParserMesh, BareAndQuotedFileNames) {
  const ast::Program program = parseText(
      "mesh column.3vn\nmesh ../meshes/a.obj!note\nmesh \"my mesh.obj\" cube\nmesh C:\\x\\y.ply",
      "m.sdl");
  ASSERT_EQ(program.statements.size(), 5u);
  const auto& first = nodeAt<ast::Mesh>(program.statements, 0);
  EXPECT_EQ(first.path, "column.3vn");
  expectAt(first.location, 1, 1);
  expectAt(first.pathLocation, 1, 6);
  EXPECT_EQ(nodeAt<ast::Mesh>(program.statements, 1).path, "../meshes/a.obj");
  const auto& quoted = nodeAt<ast::Mesh>(program.statements, 2);
  EXPECT_EQ(quoted.path, "my mesh.obj");
  expectAt(quoted.pathLocation, 3, 6);
  EXPECT_EQ(commandAt(program.statements, 3).keyword, ast::Keyword::cube);
  EXPECT_EQ(nodeAt<ast::Mesh>(program.statements, 4).path, "C:\\x\\y.ply");
}

TEST(ParserMesh, FileNameMayStartLikeAKeyword) {
  const ast::Program program = parseText("mesh cube.3vn mesh cube-2.obj mesh \"cube\"", "m.sdl");
  EXPECT_EQ(nodeAt<ast::Mesh>(program.statements, 0).path, "cube.3vn");
  EXPECT_EQ(nodeAt<ast::Mesh>(program.statements, 1).path, "cube-2.obj");
  EXPECT_EQ(nodeAt<ast::Mesh>(program.statements, 2).path, "cube");
}

TEST(ParserExtrude, BareAndQuotedFileNames) {
  const ast::Program program =
      parseText("push\n\textrude hlArch.dat\npop extrude \"my arch.pts\" taperedTube 1.0 .05", "e.sdl");
  ASSERT_EQ(program.statements.size(), 5u);
  const auto& first = nodeAt<ast::Extrude>(program.statements, 1);
  EXPECT_EQ(first.path, "hlArch.dat");
  expectAt(first.location, 2, 2);
  expectAt(first.pathLocation, 2, 10);
  const auto& quoted = nodeAt<ast::Extrude>(program.statements, 3);
  EXPECT_EQ(quoted.path, "my arch.pts");
  expectAt(quoted.pathLocation, 3, 13);
  const ast::Command& tube = commandAt(program.statements, 4);
  EXPECT_EQ(tube.keyword, ast::Keyword::taperedTube);
  ASSERT_EQ(tube.arguments.size(), 2u);
  EXPECT_DOUBLE_EQ(numberOf(tube.arguments[1]), 0.05);
}

TEST(ParserExtrude, MissingFileName) {
  const Diagnostic diagnostic = errorOf("extrude\n");
  EXPECT_EQ(diagnostic.message, "`extrude` expects a file name, found end of file");
  EXPECT_EQ(diagnostic.notes.at(0), "note: usage: extrude FILE  or  extrude \"FILE\"");
}

TEST(ParserMakePixmap, IndexAndFile) {
  const ast::Program program = parseText("makePixmap 1 neat.bmp\r\nmakePixmap (n+1) \"a b.bmp\"", "p.sdl");
  const auto& first = nodeAt<ast::MakePixmap>(program.statements, 0);
  EXPECT_EQ(ast::formatExpression(first.index), "1");
  expectAt(first.index.location, 1, 12);
  EXPECT_EQ(first.path, "neat.bmp");
  expectAt(first.location, 1, 1);
  expectAt(first.pathLocation, 1, 14);
  const auto& second = nodeAt<ast::MakePixmap>(program.statements, 1);
  EXPECT_EQ(ast::formatExpression(second.index), "(n + 1)");
  EXPECT_EQ(second.path, "a b.bmp");
}

TEST(ParserPolyhedron, Faces) {
  const ast::Program program = parseText(
      "polyhedron {\n  face 1 0 0  1 0 0\n  face 0 (s) 0  0 1 0 ! top\n}\npolyhedron{}", "p.sdl");
  ASSERT_EQ(program.statements.size(), 2u);
  const auto& polyhedron = nodeAt<ast::Polyhedron>(program.statements, 0);
  expectAt(polyhedron.location, 1, 1);
  ASSERT_EQ(polyhedron.faces.size(), 2u);
  expectAt(polyhedron.faces[0].location, 2, 3);
  EXPECT_EQ(formatted(polyhedron.faces[0].arguments), "1 0 0 1 0 0");
  EXPECT_EQ(formatted(polyhedron.faces[1].arguments), "0 s 0 0 1 0");
  expectAt(polyhedron.faces[1].arguments[5].location, 3, 21);
  EXPECT_TRUE(nodeAt<ast::Polyhedron>(program.statements, 1).faces.empty());
}

TEST(ParserBooleans, BracedBlocks) {
  const ast::Program program = parseText(
      "union { cube sphere }\nintersection{ push cube pop sphere }\ndifference ! d\n{ cube use hole }",
      "b.sdl");
  ASSERT_EQ(program.statements.size(), 3u);
  const auto& unionBlock = nodeAt<ast::BooleanBlock>(program.statements, 0);
  EXPECT_EQ(unionBlock.operation, ast::BooleanOperation::unionOf);
  expectAt(unionBlock.location, 1, 1);
  EXPECT_EQ(unionBlock.body.size(), 2u);
  const auto& intersection = nodeAt<ast::BooleanBlock>(program.statements, 1);
  EXPECT_EQ(intersection.operation, ast::BooleanOperation::intersectionOf);
  EXPECT_EQ(intersection.body.size(), 4u);
  const auto& difference = nodeAt<ast::BooleanBlock>(program.statements, 2);
  EXPECT_EQ(difference.operation, ast::BooleanOperation::differenceOf);
  expectAt(difference.location, 3, 1);
  EXPECT_EQ(nodeAt<ast::Use>(difference.body, 1).name, "hole");
}

TEST(ParserBooleans, PrefixFormIsACommand) {
  const ast::Program program = parseText("union cube sphere\ndifference\nunion cube cone sphere", "b.sdl");
  ASSERT_EQ(program.statements.size(), 8u);
  EXPECT_EQ(commandAt(program.statements, 0).keyword, ast::Keyword::unionOf);
  EXPECT_TRUE(commandAt(program.statements, 0).arguments.empty());
  EXPECT_EQ(commandAt(program.statements, 3).keyword, ast::Keyword::differenceOf);
  EXPECT_EQ(commandAt(program.statements, 4).keyword, ast::Keyword::unionOf);
}

TEST(ParserBooleans, NestedInOtherBlocks) {
  const ast::Program program =
      parseText("def d { difference { cube repeat i from 1 to 3 { union { sphere } } } }", "b.sdl");
  const auto& definition = nodeAt<ast::Definition>(program.statements, 0);
  const auto& difference = nodeAt<ast::BooleanBlock>(definition.body, 0);
  const auto& repeat = nodeAt<ast::Repeat>(difference.body, 1);
  EXPECT_EQ(nodeAt<ast::BooleanBlock>(repeat.body, 0).operation, ast::BooleanOperation::unionOf);
}

TEST(ParserCamera, ExpressionArguments) {
  const ast::Program program =
      parseText("camera { eye (2*r) h -5 look 0 0 0 viewAngle (fov/2) }", "c.sdl");
  const auto& camera = nodeAt<ast::Camera>(program.statements, 0);
  ASSERT_EQ(camera.settings.size(), 3u);
  EXPECT_EQ(formatted(camera.settings[0].arguments), "(2 * r) h -5");
  EXPECT_EQ(formatted(camera.settings[2].arguments), "(fov / 2)");
}

TEST(ParserKeywords, ClauseWordsMayBeNames) {
  // from, to, step, face and the camera's words are keywords only where they belong.
  const ast::Program program =
      parseText("let step = 2 let to = 1 repeat from from to to step step step {}", "k.sdl");
  const auto& repeat = nodeAt<ast::Repeat>(program.statements, 2);
  EXPECT_EQ(repeat.variable, "from");
  EXPECT_EQ(ast::formatExpression(repeat.from), "to");
  EXPECT_EQ(ast::formatExpression(repeat.to), "step");
  EXPECT_EQ(ast::formatExpression(*repeat.step), "step");
}

}  // namespace
}  // namespace hillray
