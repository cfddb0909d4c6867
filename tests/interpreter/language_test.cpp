// hillray's additions to Hill's SDL (sdl.md part 2) and the rest of Hill's statements.
#include "grammar/keyword_table.hpp"
#include "tests/interpreter/interpreter_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace hillray {
namespace {

using testing_support::errorOf;
using testing_support::Evaluated;
using testing_support::run;

Point3 centreOf(const SceneObject& object) {
  return object.worldFromObject.applyToPoint(Point3(0.0));
}

TEST(LanguageTest, ExpressionsAndNamesAsArguments) {
  const Evaluated e = run("let i = 3\ntranslate (2*i) i (-sqrt(4) + 2^3) sphere");
  EXPECT_EQ(centreOf(e.scene().objects[0]), Point3(6, 3, 6));
}

TEST(LanguageTest, SpaceSeparatedListKeepsHillsMeaning) {
  const Evaluated e = run("translate 1 -2 3 sphere");
  EXPECT_EQ(centreOf(e.scene().objects[0]), Point3(1, -2, 3));
}

TEST(LanguageTest, OperatorPrecedenceAndFunctions) {
  const Evaluated e = run(
      "let a = -2^2\nlet b = 1 + 2 * 3\nlet c = (1 < 2) && (3 >= 3)\n"
      "let d = max(2, 5) - floor(2.7) + abs(-1) + degrees(pi)\n"
      "translate a b c sphere translate d 0 0 sphere");
  EXPECT_EQ(centreOf(e.scene().objects[0]), Point3(-4, 7, 1));
  EXPECT_DOUBLE_EQ(centreOf(e.scene().objects[1]).x, -4 + 5 - 2 + 1 + 180);
}

TEST(LanguageTest, RepeatIncludesItsEndAndStepsByDecimals) {
  const Evaluated e = run("repeat i from 0 to 1 step .1 { push translate i 0 0 sphere pop }");
  ASSERT_EQ(e.scene().objects.size(), 11u);
  EXPECT_NEAR(centreOf(e.scene().objects[10]).x, 1.0, 1e-15);
}

TEST(LanguageTest, RepeatDownwardsAndNotAtAll) {
  EXPECT_EQ(run("repeat i from 3 to 1 step -1 { sphere }").scene().objects.size(), 3u);
  EXPECT_EQ(run("repeat i from 3 to 1 { sphere }").scene().objects.size(), 0u);
}

TEST(LanguageTest, IfElseChains) {
  const Evaluated e = run(
      "repeat i from 1 to 3 {\n"
      "  if (i == 1) { cube } else if (i == 2) { sphere } else { cube cube }\n"
      "}");
  const auto counts = e.scene().objectCountsByKind();
  EXPECT_EQ(counts.at("cube"), 3);
  EXPECT_EQ(counts.at("sphere"), 1);
}

TEST(LanguageTest, ParameterisedDefinitions) {
  const Evaluated e = run(
      "def post(x, h) { push translate x 0 0 scale 1 h 1 cube pop }\n"
      "use post(2, 3) use post((1 + 1) * 2, .5)");
  ASSERT_EQ(e.scene().objects.size(), 2u);
  EXPECT_EQ(centreOf(e.scene().objects[1]), Point3(4, 0, 0));
  const Bounds3 b = worldBoundsOf(e.scene().objects[0]);
  EXPECT_DOUBLE_EQ(b.upper.y, 3.0);
}

TEST(LanguageTest, ParametersShadowAndScopesEnd) {
  const Evaluated e = run(
      "let x = 1\n"
      "def f(x) { translate x 0 0 sphere }\n"
      "push use f(5) pop\n"
      "translate x 0 0 sphere");
  EXPECT_EQ(centreOf(e.scene().objects[0]), Point3(5, 0, 0));
  EXPECT_EQ(centreOf(e.scene().objects[1]), Point3(1, 0, 0));
}

TEST(LanguageTest, BoxIsACubeUnderATransform) {
  const Evaluated e = run("translate 10 0 0 box 0 0 0 2 4 6");
  const Bounds3 b = worldBoundsOf(e.scene().objects[0]);
  EXPECT_EQ(b.lower, Point3(10, 0, 0));
  EXPECT_EQ(b.upper, Point3(12, 4, 6));
  EXPECT_EQ(e.scene().objects[0].shape->kind(), ShapeKind::cube);
}

// Every shape keyword without arguments makes the kind it spells, one instance however often
// it is named (the interpreter's genericShapeTable).
TEST(LanguageTest, EachShapeKeywordMakesItsKindOnce) {
  int shapeKeywords = 0;
  for (const ast::KeywordInfo& info : ast::keywordTable) {
    const std::string word(info.spelling);
    if (info.arity != 0) continue;
    ShapeKind kind{};
    bool isShape = false;
    for (const ShapeKind k : allShapeKinds) {
      if (shapeKindName(k) == word) kind = k, isShape = true;
    }
    if (!isShape) continue;
    ++shapeKeywords;
    const Evaluated e = run(word + "\n" + word);
    ASSERT_EQ(e.scene().objects.size(), 2u) << word;
    EXPECT_EQ(e.scene().objects[0].shape->kind(), kind) << word;
    EXPECT_EQ(e.scene().objects[0].shape, e.scene().objects[1].shape) << word;
  }
  EXPECT_EQ(shapeKeywords, 14);  // cube ... diamond, all but taperedCylinder, box and the statements
  const Evaluated tapered = run("taperedCylinder .5 taperedCylinder .5");
  EXPECT_EQ(tapered.scene().objects[0].shape->kind(), ShapeKind::taperedCylinder);
  EXPECT_NE(tapered.scene().objects[0].shape, tapered.scene().objects[1].shape);
}

TEST(LanguageTest, PrefixBooleansTakeTheNextTwoObjects) {
  const Evaluated e = run(
      "difference push scale 2 2 2 cube pop diffuse 1 0 0 sphere\n"
      "union intersection cube sphere sphere");
  ASSERT_EQ(e.scene().objects.size(), 2u);
  const SceneObject& difference = e.scene().objects[0];
  ASSERT_TRUE(difference.isBoolean());
  EXPECT_EQ(*difference.operation, BooleanOperation::differenceOf);
  ASSERT_EQ(difference.operands.size(), 2u);
  EXPECT_EQ(difference.operands[0].shape->kind(), ShapeKind::cube);
  EXPECT_EQ(difference.operands[1].material.diffuse, Color(1, 0, 0));
  const SceneObject& outer = e.scene().objects[1];
  EXPECT_EQ(*outer.operation, BooleanOperation::unionOf);
  EXPECT_TRUE(outer.operands[0].isBoolean());
  EXPECT_EQ(outer.operands[1].shape->kind(), ShapeKind::sphere);
}

TEST(LanguageTest, BracedBooleansTakeEveryObjectInside) {
  const Evaluated e = run("union { cube sphere repeat i from 1 to 3 { cone } }");
  ASSERT_EQ(e.scene().objects.size(), 1u);
  EXPECT_EQ(e.scene().objects[0].operands.size(), 5u);
}

TEST(LanguageTest, HillMaterialAndSceneStatements) {
  const Evaluated e = run(
      "reflectivity .8 transparency .6 speedOfLight .5 specularFraction .3 surfaceRoughness .2\n"
      "texture -1 parameters 4 -1 -1 1 1\n"
      "minReflectivity .1 minTransparency .2 maxRecursionDepth 7\n"
      "sphere defaultMaterials cube");
  const Material& m = e.scene().objects[0].material;
  EXPECT_EQ(m.reflectivity, .8);
  EXPECT_EQ(m.transparency, .6);
  EXPECT_EQ(m.speedOfLight, .5);
  EXPECT_EQ(m.specularFraction, .3);
  EXPECT_EQ(m.surfaceRoughness, .2);
  EXPECT_EQ(m.texture, -1);
  EXPECT_EQ(m.textureParameters, (std::vector<double>{-1, -1, 1, 1}));
  EXPECT_EQ(e.scene().objects[1].material, Material());
  EXPECT_EQ(e.scene().settings.minReflectivity, .1);
  EXPECT_EQ(e.scene().settings.minTransparency, .2);
  EXPECT_EQ(e.scene().settings.maxRecursionDepth, 7);
}

TEST(LanguageTest, EveryShapeKeyword) {
  const Evaluated e = run(
      "cube sphere taperedCylinder .5 cylinder cone square plane torus teapot tetrahedron "
      "octahedron dodecahedron icosahedron buckyball diamond box 0 0 0 1 1 1 "
      "polyhedron { face 1 0 0 1 0 0 face -1 0 0 -1 0 0 face 0 1 0 0 1 0 face 0 -1 0 0 -1 0 "
      "face 0 0 1 0 0 1 face 0 0 -1 0 0 -1 }");
  const auto counts = e.scene().objectCountsByKind();
  for (const char* kind : {"sphere", "taperedCylinder", "cylinder", "cone", "square", "plane",
                           "torus", "teapot", "tetrahedron", "octahedron", "dodecahedron",
                           "icosahedron", "buckyball", "diamond", "polyhedron"}) {
    EXPECT_EQ(counts.count(kind), 1u) << kind;
  }
  EXPECT_EQ(counts.at("cube"), 2);  // cube and box
}

TEST(LanguageTest, GenericShapesAreSharedBetweenInstances) {
  const Evaluated e = run("teapot teapot icosahedron icosahedron cylinder cylinder");
  const auto& objects = e.scene().objects;
  EXPECT_EQ(objects[0].shape, objects[1].shape);
  EXPECT_EQ(objects[2].shape, objects[3].shape);
  EXPECT_EQ(objects[4].shape, objects[5].shape);
}

TEST(LanguageWarningTest, ReflectivityAtOrBelowTheThreshold) {
  const Evaluated e = run("reflectivity .3\nsphere sphere");
  ASSERT_EQ(e.evaluation.warnings.size(), 1u);
  EXPECT_EQ(e.evaluation.warnings[0].location.line, 1u);
  EXPECT_NE(e.evaluation.warnings[0].message.find("minReflectivity"), std::string::npos);
  // The final threshold decides: lowered later in the file, no warning.
  EXPECT_TRUE(run("reflectivity .3 sphere minReflectivity .2").evaluation.warnings.empty());
}

TEST(LanguageWarningTest, UnusedDefinition) {
  const Evaluated e = run("def lonely { cube }\nsphere");
  ASSERT_EQ(e.evaluation.warnings.size(), 1u);
  EXPECT_EQ(e.evaluation.warnings[0].location.column, 5u);
}

TEST(LanguageErrorTest, EvaluationErrorsAreLocated) {
  auto e = errorOf("translate (1/0) 0 0");
  EXPECT_EQ(e.message, "division by zero");
  EXPECT_EQ(e.line, 1u);
  e = errorOf("let x = 2\ntranslate y 0 0");
  EXPECT_EQ(e.line, 2u);
  EXPECT_EQ(e.column, 11u);
  ASSERT_FALSE(e.notes.empty());
  EXPECT_NE(e.notes[0].find("did you mean `x`?"), std::string::npos);
  e = errorOf("translate (sqrt(-1)) 0 0");
  EXPECT_NE(e.message.find("finite"), std::string::npos);
  e = errorOf("translate (sqr(2)) 0 0");
  EXPECT_NE(e.message.find("unknown function `sqr`"), std::string::npos);
  e = errorOf("translate (max(1)) 0 0");
  EXPECT_NE(e.message.find("takes 2 arguments"), std::string::npos);
}

TEST(LanguageErrorTest, UseArgumentCountMustMatch) {
  const auto e = errorOf("def f(a, b) { cube }\nuse f(1)");
  EXPECT_EQ(e.line, 2u);
  EXPECT_NE(e.message.find("takes 2 arguments, given 1"), std::string::npos);
}

TEST(LanguageErrorTest, RunawayLoopsAndRecursionStop) {
  EXPECT_NE(errorOf("repeat i from 0 to 1e12 { }").message.find("more than"), std::string::npos);
  EXPECT_NE(errorOf("def f(n) { use g(n) } def g(n) { use f(n) } use f(1)").message.find("recurses"),
            std::string::npos);
  EXPECT_NE(errorOf("repeat i from 0 to 1 step 0 { }").message.find("step"), std::string::npos);
}

TEST(LanguageErrorTest, PrefixBooleanShortOfOperands) {
  const auto e = errorOf("cube\nunion sphere");
  EXPECT_EQ(e.line, 2u);
  EXPECT_NE(e.message.find("needs two objects"), std::string::npos);
  EXPECT_NE(errorOf("union { difference cube }").message.find("needs two objects"), std::string::npos);
  EXPECT_NE(errorOf("union { translate 1 0 0 }").message.find("makes no object"), std::string::npos);
}

TEST(LanguageErrorTest, BooleanChainsAreBounded) {
  std::string chain;
  for (int i = 0; i < 1000; ++i) chain += "union ";
  EXPECT_NE(errorOf(chain + "cube").message.find("nested more than"), std::string::npos);
}

TEST(LanguageErrorTest, ValueRanges) {
  EXPECT_NE(errorOf("reflectivity 1.5").message.find("between 0 and 1"), std::string::npos);
  EXPECT_NE(errorOf("speedOfLight 0").message.find("positive"), std::string::npos);
  EXPECT_NE(errorOf("texture .5").message.find("whole number"), std::string::npos);
  EXPECT_NE(errorOf("parameters 3 1 2").message.find("followed by 2"), std::string::npos);
  EXPECT_NE(errorOf("taperedCylinder -1").message.find("negative"), std::string::npos);
  EXPECT_NE(errorOf("box 0 0 0 1 0 1").message.find("flat"), std::string::npos);
  EXPECT_NE(errorOf("polyhedron { face 1 0 0 1 0 0 face -1 0 0 -1 0 0 face 0 1 0 0 1 0 face 0 0 1 0 0 1 }")
                .message.find("not a bounded convex solid"),
            std::string::npos);
}

class FileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("hillray-language-test-" + std::to_string(::getpid()) + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::string write(const std::string& name, const std::string& text) {
    const auto path = directory_ / name;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
  std::filesystem::path directory_;
};

TEST_F(FileTest, IncludeRunsTheFileInTheCallersState) {
  write("parts/shapes.sdl", "def ball { sphere }\ndiffuse 0 1 0\n");
  const std::string main = write("main.sdl", "include \"parts/shapes.sdl\"\ntranslate 1 0 0 use ball");
  const ast::Program program = parseFile(main);
  const Evaluation e = evaluate(program);
  ASSERT_EQ(e.scene.objects.size(), 1u);
  EXPECT_EQ(e.scene.objects[0].material.diffuse, Color(0, 1, 0));
}

TEST_F(FileTest, IncludeCyclesAndMissingFilesAreErrors) {
  write("a.sdl", "include \"b.sdl\"\n");
  write("b.sdl", "cube include \"a.sdl\"\n");
  const ast::Program program = parseFile(directory_ / "a.sdl");
  try {
    evaluate(program);
    ADD_FAILURE() << "no error for an include cycle";
  } catch (const SourceError& error) {
    EXPECT_NE(std::string(error.what()).find("include cycle"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("b.sdl:1:6"), std::string::npos) << error.what();
  }
  const auto e = errorOf("include \"nowhere.sdl\"");
  EXPECT_NE(e.message.find("not found"), std::string::npos);
  EXPECT_FALSE(e.notes.empty());
}

TEST_F(FileTest, MissingPixmapNamesWhereItLooked) {
  EvaluationOptions options;
  options.searchDirectories = {directory_ / "textures"};
  const auto e = errorOf("makePixmap 1 neat.bmp", options, (directory_ / "scene.sdl").string());
  EXPECT_NE(e.message.find("pixmap file `neat.bmp` not found"), std::string::npos);
  ASSERT_GE(e.notes.size(), 2u);
  EXPECT_NE(e.notes[1].find("textures"), std::string::npos);
}

TEST_F(FileTest, PixmapFoundBesideTheScene) {
  write("neat.bmp", "not really an image");
  const std::string scene = write("scene.sdl", "makePixmap 2 neat.bmp texture 2 sphere");
  const ast::Program program = parseFile(scene);
  const Evaluation e = evaluate(program);
  ASSERT_EQ(e.scene.pixmaps.size(), 1u);
  EXPECT_EQ(e.scene.pixmaps[0].index, 2);
}

}  // namespace
}  // namespace hillray
