// Statements and the AST they build: commands with their arities, def/use, camera, locations.

#include "grammar/parser.hpp"
#include "tests/grammar/grammar_test_support.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <variant>

namespace hillray {
namespace {

const ast::Command& commandAt(const std::vector<ast::Statement>& statements, std::size_t index) {
  return ast::get<ast::Command>(statements.at(index));
}

using grammar_test::expectAt;
using grammar_test::numberOf;

TEST(ParserCommands, EveryKeywordWithItsArity) {
  ASSERT_EQ(ast::allKeywords().size(), 46u);
  for (const ast::KeywordInfo& info : ast::allKeywords()) {
    const int count = info.arity >= 0 ? info.arity : 5;  // a list: any number
    std::string text = std::string(info.spelling);
    for (int i = 0; i < count; ++i) text += " " + std::to_string(i + 1);
    const ast::Program program = parseText(text, "k.sdl");
    ASSERT_EQ(program.statements.size(), 1u) << text;
    const ast::Command& command = commandAt(program.statements, 0);
    EXPECT_EQ(command.keyword, info.keyword) << text;
    ASSERT_EQ(command.arguments.size(), static_cast<std::size_t>(count)) << text;
    for (int i = 0; i < count; ++i) EXPECT_EQ(numberOf(command.arguments[i]), i + 1.0);
    expectAt(command.location, 1, 1);
  }
}

TEST(ParserCommands, KeywordTable) {
  struct Expected {
    ast::Keyword keyword;
    const char* spelling;
    int arity;
  };
  using K = ast::Keyword;
  const Expected expected[] = {
      {K::light, "light", 6}, {K::translate, "translate", 3}, {K::scale, "scale", 3},
      {K::rotate, "rotate", 4}, {K::push, "push", 0}, {K::pop, "pop", 0},
      {K::identityAffine, "identityAffine", 0}, {K::background, "background", 3},
      {K::globalAmbient, "globalAmbient", 3}, {K::minReflectivity, "minReflectivity", 1},
      {K::minTransparency, "minTransparency", 1}, {K::maxRecursionDepth, "maxRecursionDepth", 1},
      {K::ambient, "ambient", 3}, {K::diffuse, "diffuse", 3}, {K::specular, "specular", 3},
      {K::emissive, "emissive", 3}, {K::specularExponent, "specularExponent", 1},
      {K::exponent, "exponent", 1}, {K::reflectivity, "reflectivity", 1},
      {K::transparency, "transparency", 1}, {K::speedOfLight, "speedOfLight", 1},
      {K::specularFraction, "specularFraction", 1}, {K::surfaceRoughness, "surfaceRoughness", 1},
      {K::texture, "texture", 1}, {K::parameters, "parameters", -1},
      {K::defaultMaterials, "defaultMaterials", 0}, {K::cube, "cube", 0},
      {K::sphere, "sphere", 0}, {K::taperedCylinder, "taperedCylinder", 1},
      {K::taperedTube, "taperedTube", 2},
      {K::cylinder, "cylinder", 0}, {K::cone, "cone", 0}, {K::square, "square", 0},
      {K::plane, "plane", 0}, {K::torus, "torus", 0}, {K::teapot, "teapot", 0},
      {K::tetrahedron, "tetrahedron", 0}, {K::octahedron, "octahedron", 0},
      {K::dodecahedron, "dodecahedron", 0}, {K::icosahedron, "icosahedron", 0},
      {K::buckyball, "buckyball", 0}, {K::diamond, "diamond", 0}, {K::box, "box", 6},
      {K::unionOf, "union", 0}, {K::intersectionOf, "intersection", 0},
      {K::differenceOf, "difference", 0},
  };
  ASSERT_EQ(std::size(expected), ast::allKeywords().size());
  for (const Expected& entry : expected) {
    const ast::KeywordInfo& info = ast::keywordInfo(entry.keyword);
    EXPECT_EQ(info.keyword, entry.keyword);
    EXPECT_EQ(info.spelling, entry.spelling);
    EXPECT_EQ(info.arity, entry.arity) << entry.spelling;
  }
}

TEST(ParserCommands, SeveralOnOneLineWithLocations) {
  const ast::Program program = parseText("push translate 0 0 -1.2 scale .2 .2 .2 sphere pop", "s.sdl");
  ASSERT_EQ(program.statements.size(), 5u);
  expectAt(commandAt(program.statements, 0).location, 1, 1);
  expectAt(commandAt(program.statements, 1).location, 1, 6);
  expectAt(commandAt(program.statements, 1).arguments[2].location, 1, 20);
  EXPECT_DOUBLE_EQ(numberOf(commandAt(program.statements, 1).arguments[2]), -1.2);
  expectAt(commandAt(program.statements, 2).location, 1, 25);
  expectAt(commandAt(program.statements, 3).location, 1, 40);
  expectAt(commandAt(program.statements, 4).location, 1, 47);
}

TEST(ParserCommands, ArgumentsMaySpanLines) {
  const ast::Program program = parseText("rotate 90\n  0 ! axis follows\n 1 0\n", "r.sdl");
  const ast::Command& rotate = commandAt(program.statements, 0);
  ASSERT_EQ(rotate.arguments.size(), 4u);
  expectAt(rotate.arguments[1].location, 2, 3);
  expectAt(rotate.arguments[2].location, 3, 2);
}

TEST(ParserCommands, LocationsPointIntoTheProgramsFile) {
  const ast::Program program = parseText("cube", "named.sdl");
  ASSERT_EQ(program.files.size(), 1u);
  EXPECT_EQ(program.files[0]->name, "named.sdl");
  EXPECT_EQ(program.files[0]->text, "cube");
  EXPECT_EQ(commandAt(program.statements, 0).location.file, program.files[0].get());
}

TEST(ParserDefinitions, DefinitionAndUse) {
  const ast::Program program = parseText("def leg {push scale .01 .15 .01 cube pop}\nuse leg", "d.sdl");
  ASSERT_EQ(program.statements.size(), 2u);
  const auto& definition = ast::get<ast::Definition>(program.statements[0]);
  EXPECT_EQ(definition.name, "leg");
  expectAt(definition.location, 1, 1);
  expectAt(definition.nameLocation, 1, 5);
  ASSERT_EQ(definition.body.size(), 4u);
  EXPECT_EQ(commandAt(definition.body, 0).keyword, ast::Keyword::push);
  expectAt(commandAt(definition.body, 0).location, 1, 10);
  EXPECT_EQ(commandAt(definition.body, 3).keyword, ast::Keyword::pop);
  const auto& use = ast::get<ast::Use>(program.statements[1]);
  EXPECT_EQ(use.name, "leg");
  expectAt(use.location, 2, 1);
}

TEST(ParserDefinitions, GluedBraces) {
  // As in bookScene.dat: `def jackPart{` and `}def jack{`.
  const ast::Program program =
      parseText("def jackPart{ push sphere pop\r\n}def jack{ push use jackPart\r\n}\r\n", "g.sdl");
  ASSERT_EQ(program.statements.size(), 2u);
  const auto& first = ast::get<ast::Definition>(program.statements[0]);
  const auto& second = ast::get<ast::Definition>(program.statements[1]);
  EXPECT_EQ(first.name, "jackPart");
  EXPECT_EQ(first.body.size(), 3u);
  EXPECT_EQ(second.name, "jack");
  expectAt(second.location, 2, 2);
  expectAt(second.nameLocation, 2, 6);
  ASSERT_EQ(second.body.size(), 2u);
  EXPECT_EQ(ast::get<ast::Use>(second.body[1]).name, "jackPart");
}

TEST(ParserDefinitions, EmptyBodyAndTightBraces) {
  const ast::Program program = parseText("def a{}def b{cube}use a", "e.sdl");
  ASSERT_EQ(program.statements.size(), 3u);
  EXPECT_TRUE(ast::get<ast::Definition>(program.statements[0]).body.empty());
  EXPECT_EQ(ast::get<ast::Definition>(program.statements[1]).body.size(), 1u);
}

TEST(ParserDefinitions, NestedDefinitionsUsesAndCamera) {
  const ast::Program program =
      parseText("def outer {\n  def inner { cube }\n  use inner\n  camera { eye 0 0 5 }\n}\n", "n.sdl");
  ASSERT_EQ(program.statements.size(), 1u);
  const auto& outer = ast::get<ast::Definition>(program.statements[0]);
  ASSERT_EQ(outer.body.size(), 3u);
  const auto& inner = ast::get<ast::Definition>(outer.body[0]);
  EXPECT_EQ(inner.name, "inner");
  expectAt(inner.location, 2, 3);
  ASSERT_EQ(inner.body.size(), 1u);
  EXPECT_EQ(ast::get<ast::Use>(outer.body[1]).name, "inner");
  EXPECT_TRUE(ast::holds<ast::Camera>(outer.body[2]));
}

TEST(ParserDefinitions, NameMayLookLikeAKeyword) {
  // The grammar accepts it (`use cube` is unambiguous); the interpreter may warn.
  const ast::Program program = parseText("def cube { sphere } use cube", "k.sdl");
  EXPECT_EQ(ast::get<ast::Definition>(program.statements[0]).name, "cube");
  EXPECT_EQ(ast::get<ast::Use>(program.statements[1]).name, "cube");
}

TEST(ParserDefinitions, NamesWithDotsAndUnderscores) {
  const ast::Program program = parseText("def my.part_2 {} use my.part_2!note", "n.sdl");
  EXPECT_EQ(ast::get<ast::Use>(program.statements[1]).name, "my.part_2");
}

TEST(ParserCamera, AllSettings) {
  const ast::Program program = parseText(
      "camera {\n  eye 1 2 3\n  look 0 0 0\n  up 0 1 0\n  viewAngle 45\n}\ncube", "c.sdl");
  ASSERT_EQ(program.statements.size(), 2u);
  const auto& camera = ast::get<ast::Camera>(program.statements[0]);
  expectAt(camera.location, 1, 1);
  ASSERT_EQ(camera.settings.size(), 4u);
  EXPECT_EQ(camera.settings[0].field, ast::CameraField::eye);
  expectAt(camera.settings[0].location, 2, 3);
  ASSERT_EQ(camera.settings[0].arguments.size(), 3u);
  EXPECT_EQ(numberOf(camera.settings[0].arguments[2]), 3.0);
  expectAt(camera.settings[0].arguments[2].location, 2, 11);
  EXPECT_EQ(camera.settings[1].field, ast::CameraField::look);
  EXPECT_EQ(camera.settings[2].field, ast::CameraField::up);
  EXPECT_EQ(camera.settings[3].field, ast::CameraField::viewAngle);
  ASSERT_EQ(camera.settings[3].arguments.size(), 1u);
  EXPECT_EQ(numberOf(camera.settings[3].arguments[0]), 45.0);
}

TEST(ParserCamera, AnyOrderRepeatsAndEmpty) {
  const ast::Program program =
      parseText("camera{viewAngle 30 eye 0 0 1 eye 0 0 2}camera{}", "c.sdl");
  ASSERT_EQ(program.statements.size(), 2u);
  const auto& first = ast::get<ast::Camera>(program.statements[0]);
  ASSERT_EQ(first.settings.size(), 3u);
  EXPECT_EQ(first.settings[0].field, ast::CameraField::viewAngle);
  EXPECT_EQ(numberOf(first.settings[2].arguments[2]), 2.0);
  EXPECT_TRUE(ast::get<ast::Camera>(program.statements[1]).settings.empty());
}

TEST(ParserCamera, FieldTable) {
  EXPECT_EQ(ast::cameraFieldInfo(ast::CameraField::eye).spelling, "eye");
  EXPECT_EQ(ast::cameraFieldInfo(ast::CameraField::look).arity, 3);
  EXPECT_EQ(ast::cameraFieldInfo(ast::CameraField::up).spelling, "up");
  EXPECT_EQ(ast::cameraFieldInfo(ast::CameraField::viewAngle).spelling, "viewAngle");
  EXPECT_EQ(ast::cameraFieldInfo(ast::CameraField::viewAngle).arity, 1);
}

TEST(ParserFiles, ParseFileReadsBinaryAndNamesTheFile) {
  const testing_support::ScratchDirectory directory("hillray-parser-test");
  const std::filesystem::path path =
      testing_support::writeFile(directory.path() / "hillray_parser_test_scene.sdl", "! \xe9\r\ncube\r\n");
  const ast::Program program = parseFile(path);
  ASSERT_EQ(program.statements.size(), 1u);
  EXPECT_EQ(program.files.at(0)->name, path.string());
  EXPECT_EQ(program.files.at(0)->text, "! \xe9\r\ncube\r\n");
  expectAt(commandAt(program.statements, 0).location, 2, 1);
}

TEST(ParserFiles, MissingFileIsASourceErrorWithoutLocation) {
  try {
    parseFile("/nonexistent/dir/x.sdl");
    FAIL() << "expected SourceError";
  } catch (const SourceError& failure) {
    EXPECT_EQ(failure.diagnostic().location.file, nullptr);
    EXPECT_EQ(failure.diagnostic().message,
              "cannot read scene file '/nonexistent/dir/x.sdl': No such file or directory");
    EXPECT_EQ(formatDiagnostic(failure.diagnostic()),
              "error: cannot read scene file '/nonexistent/dir/x.sdl': No such file or "
              "directory\n");
  }
}

TEST(ParserFiles, DirectoryIsNotReadable) {
  EXPECT_THROW(parseFile(std::filesystem::temp_directory_path()), SourceError);
}

}  // namespace
}  // namespace hillray
