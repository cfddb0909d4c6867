// Hill's semantics as sdl.md states them: post-multiplied transforms, push/pop saving only the
// matrix, lights not transformed, `use` in the caller's state, Hill's defaults.
#include "interpreter/interpreter.hpp"

#include "tests/interpreter/interpreter_test_support.hpp"

#include <gtest/gtest.h>

namespace hillray {
namespace {

using testing_support::errorOf;
using testing_support::Evaluated;
using testing_support::run;

TEST(InterpreterTest, TransformWrittenLastActsFirst) {
  // translate then scale: the cube is scaled to [-2, 2], then moved by 1: x in [-1, 3].
  const Evaluated e = run("translate 1 0 0 scale 2 2 2 cube");
  ASSERT_EQ(e.scene().objects.size(), 1u);
  const Bounds3 bounds = worldBoundsOf(e.scene().objects[0]);
  EXPECT_DOUBLE_EQ(bounds.lower.x, -1.0);
  EXPECT_DOUBLE_EQ(bounds.upper.x, 3.0);
  EXPECT_DOUBLE_EQ(bounds.lower.y, -2.0);
  EXPECT_DOUBLE_EQ(bounds.upper.y, 2.0);
}

TEST(InterpreterTest, RotationIsRightHandedAndExactAtRightAngles) {
  const Evaluated e = run("rotate 90 0 0 1 translate 2 0 0 sphere");
  const Point3 centre = e.scene().objects[0].worldFromObject.applyToPoint(Point3(0.0));
  EXPECT_EQ(centre, Point3(0, 2, 0));
}

TEST(InterpreterTest, PushPopRestoresTheMatrixOnly) {
  const Evaluated e = run(
      "push translate 5 0 0 diffuse 1 0 0 cube pop\n"
      "sphere");
  ASSERT_EQ(e.scene().objects.size(), 2u);
  EXPECT_EQ(e.scene().objects[1].worldFromObject, Transform());
  EXPECT_EQ(e.scene().objects[1].material.diffuse, Color(1, 0, 0));  // material kept
}

TEST(InterpreterTest, IdentityAffineResetsWithoutPopping) {
  const Evaluated e = run("push translate 3 0 0 identityAffine cube pop");
  EXPECT_EQ(e.scene().objects[0].worldFromObject, Transform());
}

TEST(InterpreterTest, LightsAreNotTransformed) {
  const Evaluated e = run("translate 10 0 0 scale 2 2 2 light 1 2 3 .5 .6 .7");
  ASSERT_EQ(e.scene().lights.size(), 1u);
  EXPECT_EQ(e.scene().lights[0].position, Point3(1, 2, 3));
  EXPECT_EQ(e.scene().lights[0].color, Color(.5, .6, .7));
}

TEST(InterpreterTest, MaterialsSetInsideADefPersistAfterUse) {
  const Evaluated e = run("def green { diffuse 0 .8 0 } use green cube sphere");
  ASSERT_EQ(e.scene().objects.size(), 2u);
  EXPECT_EQ(e.scene().objects[0].material.diffuse, Color(0, .8, 0));
  EXPECT_EQ(e.scene().objects[1].material.diffuse, Color(0, .8, 0));
}

TEST(InterpreterTest, UseRunsInTheCallersTransformAndStack) {
  // Real files pop inside a def what the caller pushed.
  const Evaluated e = run("def shifted { translate 0 4 0 cube pop } push use shifted sphere");
  ASSERT_EQ(e.scene().objects.size(), 2u);
  EXPECT_EQ(e.scene().objects[0].worldFromObject.applyToPoint(Point3(0.0)), Point3(0, 4, 0));
  EXPECT_EQ(e.scene().objects[1].worldFromObject, Transform());
}

TEST(InterpreterTest, HillsDefaults) {
  const Evaluated e = run("cube");
  const Material& m = e.scene().objects[0].material;
  EXPECT_EQ(m, Material());
  EXPECT_EQ(m.ambient, Color(0.1));
  EXPECT_EQ(m.diffuse, Color(0.8));
  EXPECT_EQ(m.specular, Color(0.0));
  EXPECT_EQ(m.specularExponent, 1.0);
  EXPECT_EQ(e.scene().settings.background, Color(0, 0, 0.6));
  EXPECT_EQ(e.scene().settings.globalAmbient, Color(0.1));
  EXPECT_EQ(e.scene().settings.maxRecursionDepth, 3);
  EXPECT_FALSE(e.scene().camera.has_value());
}

TEST(InterpreterTest, MaterialAndSceneStatements) {
  const Evaluated e = run(
      "background .1 .2 .3 globalAmbient .4 .4 .4 ambient .1 .2 .3 diffuse .4 .5 .6 "
      "specular .7 .8 .9 emissive .01 .02 .03 specularExponent 33 sphere");
  const Material& m = e.scene().objects[0].material;
  EXPECT_EQ(m.ambient, Color(.1, .2, .3));
  EXPECT_EQ(m.diffuse, Color(.4, .5, .6));
  EXPECT_EQ(m.specular, Color(.7, .8, .9));
  EXPECT_EQ(m.emissive, Color(.01, .02, .03));
  EXPECT_EQ(m.specularExponent, 33.0);
  EXPECT_EQ(e.scene().settings.background, Color(.1, .2, .3));
  EXPECT_EQ(e.scene().settings.globalAmbient, Color(.4));
}

TEST(InterpreterTest, ExponentIsAcceptedWithAWarning) {
  const Evaluated e = run("exponent 50 cube");
  EXPECT_EQ(e.scene().objects[0].material.specularExponent, 50.0);
  ASSERT_EQ(e.evaluation.warnings.size(), 1u);
  EXPECT_EQ(e.evaluation.warnings[0].location.line, 1u);
  EXPECT_EQ(e.evaluation.warnings[0].location.column, 1u);
}

TEST(InterpreterTest, UnpoppedPushWarns) {
  const Evaluated e = run("cube\npush sphere");
  ASSERT_EQ(e.evaluation.warnings.size(), 1u);
  EXPECT_EQ(e.evaluation.warnings[0].severity, Severity::warning);
  EXPECT_EQ(e.evaluation.warnings[0].location.line, 2u);
}

TEST(InterpreterTest, CameraStatement) {
  const Evaluated e = run("camera { eye 1 2 3 look 0 1 0 up 0 0 1 viewAngle 30 }");
  ASSERT_TRUE(e.scene().camera.has_value());
  EXPECT_EQ(e.scene().camera->eye, Point3(1, 2, 3));
  EXPECT_EQ(e.scene().camera->look, Point3(0, 1, 0));
  EXPECT_EQ(e.scene().camera->up, Vec3(0, 0, 1));
  EXPECT_EQ(e.scene().camera->viewAngleDegrees, 30.0);
}

TEST(InterpreterTest, ProvenanceRecordsTheShapeKeyword) {
  const Evaluated e = run("\n  push sphere pop");
  EXPECT_EQ(e.scene().objects[0].provenance.file, "test.sdl");
  EXPECT_EQ(e.scene().objects[0].provenance.line, 2);
  EXPECT_EQ(e.scene().objects[0].provenance.column, 8);
}

TEST(InterpreterErrorTest, PopOnAnEmptyStack) {
  const auto d = errorOf("cube\n  pop");
  EXPECT_EQ(d.line, 2u);
  EXPECT_EQ(d.column, 3u);
  EXPECT_NE(d.message.find("push"), std::string::npos);
}

TEST(InterpreterErrorTest, UndefinedUse) {
  const auto d = errorOf("use nothing");
  EXPECT_EQ(d.column, 1u);
  EXPECT_NE(d.message.find("nothing"), std::string::npos);
}

TEST(InterpreterErrorTest, RedefinitionPointsAtBothDefinitions) {
  const auto d = errorOf("def a { cube }\ndef a { sphere }");
  EXPECT_EQ(d.line, 2u);
  EXPECT_EQ(d.column, 5u);
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_NE(d.notes[0].find("test.sdl:1:5"), std::string::npos);
}

TEST(InterpreterErrorTest, RecursiveUseReportsTheChain) {
  const auto d = errorOf("def a { use b } def b { use a } use a");
  EXPECT_NE(d.message.find("a -> b -> a"), std::string::npos) << d.message;
}

TEST(InterpreterErrorTest, SingularTransformsAndDegenerateCameras) {
  EXPECT_EQ(errorOf("scale 1 0 1 cube").column, 9u);
  EXPECT_EQ(errorOf("rotate 30 0 0 0 cube").column, 11u);
  EXPECT_EQ(errorOf("camera { eye 0 0 0 look 0 0 0 }").column, 1u);
  EXPECT_EQ(errorOf("camera { eye 0 0 0 look 0 5 0 up 0 1 0 }").column, 1u);
  EXPECT_EQ(errorOf("camera { viewAngle 180 }").column, 20u);
}

// At extreme scales the camera is refused for what actually fails, the square of eye to look
// (which the camera's normalisation takes), not for a coincidence or an overflow that is not there.
TEST(InterpreterErrorTest, CamerasAtExtremeScalesSayWhatOverflowsOrUnderflows) {
  const auto message = [](const std::string& text) { return errorOf(text).message; };
  EXPECT_NE(message("camera { eye 3e-200 2e-200 5e-200 look 0 0 0 }").find("too close together"), std::string::npos);
  EXPECT_NE(message("camera { eye 3e200 2e200 5e200 look 0 0 0 }").find("the square of their distance overflows"),
            std::string::npos);
  EXPECT_NE(message("camera { eye 1e308 0 0 look -1e308 0 0 }").find("look - eye overflows"), std::string::npos);
  EXPECT_NE(message("camera { eye 1 2 3 look 1 2 3 }").find("the same point"), std::string::npos);
  // Within the range both ends are accepted.
  EXPECT_NO_THROW(run("camera { eye 3e-150 2e-150 5e-150 look 0 0 0 }"));
  EXPECT_NO_THROW(run("camera { eye 3e150 2e150 5e150 look 0 0 0 }"));
}

}  // namespace
}  // namespace hillray
