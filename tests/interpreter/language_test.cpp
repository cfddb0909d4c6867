// hillray's additions to Hill's SDL (sdl.md part 2) and the rest of Hill's statements.
#include "grammar/keyword_table.hpp"
#include "tests/interpreter/interpreter_test_support.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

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

// The grammar's one "did you mean" rule (grammar/did_you_mean.hpp) serves names too. It
// changed three things for them: a 5-letter name may be 2 edits off (it was 1), a name of
// 12 letters or more at most 3 (it was a third of its length), and a name differing only
// in case is suggested first, saying so.
TEST(LanguageErrorTest, NamesAreSuggestedByTheOneRule) {
  EXPECT_EQ(errorOf("let angle = 30\nrotate angel 0 1 0").notes,
            std::vector<std::string>{"note: did you mean `angle`?"});
  EXPECT_EQ(errorOf("let width = 1\nscale Width 1 1").notes,
            std::vector<std::string>{"note: did you mean `width`? (names are case-sensitive)"});
  EXPECT_TRUE(errorOf("def legHeightRight { cube }\nuse legHeightLeft").notes.empty());
  EXPECT_EQ(errorOf("def legHeight { cube }\nuse legHieght").notes,
            std::vector<std::string>{"note: did you mean `legHeight`?"});
  EXPECT_EQ(errorOf("translate (sqr(2)) 0 0").notes,
            std::vector<std::string>{"note: did you mean `sqrt`?"});
}

// Issue 16: a 300 KB misspelt name against a 300 KB defined one computed a 300 K x 300 K
// distance table (minutes). Only a band of the table is computed now, and the messages show
// the first 40 bytes of a name.
TEST(LanguageErrorTest, AHugeUnknownNameIsLocatedAndShortened) {
  const std::string defined(300'000, 'a');
  const std::string used = std::string(299'999, 'a') + "b";
  auto e = errorOf("def " + defined + " { cube }\nuse " + used);
  EXPECT_EQ(e.line, 2u);
  EXPECT_EQ(e.column, 1u);
  EXPECT_EQ(e.message, "`" + std::string(40, 'a') + "...` is not defined");
  EXPECT_EQ(e.notes, std::vector<std::string>{"note: did you mean `" + std::string(40, 'a') + "...`?"});
  EXPECT_LT(e.formatted.size(), 1000u);
  e = errorOf("let " + defined + " = 1\ntranslate " + std::string(300'000, 'b') + " 0 0");
  EXPECT_EQ(e.line, 2u);
  EXPECT_EQ(e.column, 11u);
  EXPECT_TRUE(e.notes.empty());
  EXPECT_LT(e.formatted.size(), 1000u);
}

// A chain of `use` as deep as allowed: each `use` checks recursion by a flag on its
// definition, not by comparing names along the chain (issue 16: 31 s for a 254-deep chain
// run repeatedly).
TEST(LanguageErrorTest, RecursionIsFoundAtTheEndOfTheDeepestChain) {
  std::string chain = "def a0 { cube }\n";
  for (int i = 1; i < 255; ++i) {
    chain += "def a" + std::to_string(i) + " { use a" + std::to_string(i - 1) + " }\n";
  }
  // Used over and over, the chain runs, and a definition used twice in a row is no recursion.
  const Evaluated ran = run(chain + "repeat i from 1 to 200 { use a254 use a254 }");
  EXPECT_EQ(ran.scene().objects.size(), 400u);
  // Closing the chain into a cycle is found at its deepest `use`, naming every link.
  std::string cycle = "def b0 { use b254 }\n";
  std::string expected = "`use b254` recurses: b254";
  for (int i = 1; i < 255; ++i) {
    cycle += "def b" + std::to_string(i) + " { use b" + std::to_string(i - 1) + " }\n";
  }
  for (int i = 253; i >= 0; --i) expected += " -> b" + std::to_string(i);
  expected += " -> b254";
  const auto e = errorOf(cycle + "use b254");
  EXPECT_EQ(e.message, expected);
  EXPECT_EQ(e.line, 1u);
  EXPECT_EQ(e.column, 10u);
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

// A fresh directory for each test, removed after it.
class FileTest : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    return testing_support::writeFile(directory_ / name, text).string();
  }
  testing_support::ScratchDirectory scratch_{"hillray-language-test"};
  const std::filesystem::path directory_ = scratch_.path();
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
  // A 2x1 binary PPM under a .bmp name: the content decides how it is read.
  write("neat.bmp", std::string("P6\n2 1\n255\n") + std::string("\xff\x00\x00\x00\x00\xff", 6));
  const std::string scene = write("scene.sdl", "makePixmap 2 neat.bmp texture 2 sphere");
  const ast::Program program = parseFile(scene);
  const Evaluation e = evaluate(program);
  ASSERT_EQ(e.scene.pixmaps.size(), 1u);
  EXPECT_EQ(e.scene.pixmaps[0].index, 2);
  ASSERT_NE(e.scene.picture(2), nullptr);
  EXPECT_EQ(e.scene.picture(2)->width, 2);
  EXPECT_EQ(e.scene.picture(2)->at(1, 0), Color(0.0, 0.0, 1.0));
  EXPECT_TRUE(e.warnings.empty());
}

TEST_F(FileTest, UnreadablePixmapIsALocatedError) {
  write("neat.bmp", "not really an image");
  const std::string scene = write("scene.sdl", "makePixmap 2 neat.bmp");
  const auto e = errorOf("makePixmap 2 neat.bmp", EvaluationOptions{}, scene);
  EXPECT_NE(e.message.find("pixmap file `neat.bmp`"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("cannot be read as a picture"), std::string::npos) << e.message;
  EXPECT_EQ(e.column, 14u);
}

TEST_F(FileTest, PicturesThatCannotShowAreWarnedAbout) {
  write("pic.ppm", std::string("P6\n1 1\n255\n") + "abc");
  const std::string scene = write(
      "scene.sdl",
      "makePixmap 1 pic.ppm\ntexture 1 torus\ntexture 3 sphere\n"
      "texture 1 parameters 4 0 0 1 1 cylinder\nspecularFraction .5 surfaceRoughness .2\n");
  const Evaluation e = evaluate(parseFile(scene));
  std::vector<std::string> messages;
  for (const Diagnostic& w : e.warnings) {
    messages.push_back(std::to_string(w.location.line) + ":" + std::to_string(w.location.column) +
                       " " + w.message);
  }
  const auto has = [&](const std::string& start, const std::string& part) {
    for (const std::string& m : messages) {
      if (m.rfind(start, 0) == 0 && m.find(part) != std::string::npos) return true;
    }
    return false;
  };
  EXPECT_TRUE(has("2:11 ", "a torus takes no picture")) << ::testing::PrintToString(messages);
  EXPECT_TRUE(has("3:9 ", "no `makePixmap 3 FILE`")) << ::testing::PrintToString(messages);
  EXPECT_TRUE(has("4:11 ", "d must be a + 360")) << ::testing::PrintToString(messages);
  EXPECT_TRUE(has("5:1 ", "`specularFraction` (Cook-Torrance")) << ::testing::PrintToString(messages);
  EXPECT_TRUE(has("5:21 ", "`surfaceRoughness` (Cook-Torrance")) << ::testing::PrintToString(messages);
  EXPECT_EQ(messages.size(), 5u) << ::testing::PrintToString(messages);
}

}  // namespace
}  // namespace hillray
