// Solid textures that would not render as written are warned about, at the statement to
// change (interpreter/texture_warnings.hpp).
#include <gtest/gtest.h>

#include "tests/interpreter/interpreter_test_support.hpp"

namespace hillray {
namespace {

using testing_support::Evaluated;
using testing_support::run;

std::vector<std::string> messages(const Evaluated& e) {
  std::vector<std::string> result;
  for (const Diagnostic& d : e.evaluation.warnings) result.push_back(d.message);
  return result;
}

TEST(TextureWarningTest, UnknownSolidTextureIsWarnedAtItsNumber) {
  const Evaluated e = run("sphere\ntexture -4 cube");
  ASSERT_EQ(e.evaluation.warnings.size(), 1u) << testing::PrintToString(messages(e));
  const Diagnostic& w = e.evaluation.warnings[0];
  EXPECT_EQ(w.severity, Severity::warning);
  EXPECT_EQ(w.location.line, 2u);
  EXPECT_EQ(w.location.column, 9u);
  EXPECT_EQ(w.message,
            "texture -4 is not a solid texture hillray knows (-1 checkerboard, -2 wood, "
            "-3 marble): objects made with it are drawn untextured");
  // The texture number is kept as written (the renderer draws it untextured).
  EXPECT_EQ(e.scene().objects[1].material.texture, -4);
}

TEST(TextureWarningTest, KnownTexturesAndPixmapNumbersAreNotWarnedAbout) {
  EXPECT_TRUE(run("texture -1 cube texture -2 sphere texture -3 cube texture 0 cube")
                  .evaluation.warnings.empty());
  EXPECT_TRUE(run("texture -2 parameters 2 .3 .1 sphere parameters 4 1 2 3 0 cube")
                  .evaluation.warnings.empty());
}

TEST(TextureWarningTest, ParametersThatDoNotFitTheTextureAreWarnedAtTheParameters) {
  const Evaluated e = run("texture -2\nparameters 5 1 2 3 4 5\nsphere cube");
  ASSERT_EQ(e.evaluation.warnings.size(), 1u) << testing::PrintToString(messages(e));
  EXPECT_EQ(e.evaluation.warnings[0].location.line, 2u);
  EXPECT_EQ(e.evaluation.warnings[0].location.column, 1u);
  EXPECT_EQ(e.evaluation.warnings[0].message,
            "`parameters` do not fit the wood (texture -2): it reads 0 to 4 numbers "
            "(s | s t | sx sy sz | sx sy sz t), not 5; the defaults are used");
}

TEST(TextureWarningTest, ParametersAreJudgedByTheTextureTheObjectIsMadeWith) {
  // Hill's room2.dat: parameters for a pixmap, left in the material for a checkerboard.
  const Evaluated e =
      run("texture 1 parameters 4 -1 -1 1 1 cube\n"  // a pixmap's window: fits the cube
          "texture -1 cylinder cylinder\n"           // the checkerboard cannot read it: once
          "texture -3 sphere");                      // nor the marble
  const std::vector<std::string> m = messages(e);
  ASSERT_EQ(m.size(), 3u) << testing::PrintToString(m);
  EXPECT_EQ(m[0],
            "`parameters` do not fit the checkerboard (texture -1): cell edge -1 is not a "
            "positive number; the defaults are used");
  EXPECT_EQ(m[1],
            "`parameters` do not fit the marble (texture -3): scale -1 is not a positive "
            "number; the defaults are used");
  // The window fits the cube's faces; but no makePixmap 1 makes the picture (said at the end).
  EXPECT_EQ(m[2],
            "texture 1 names pixmap 1, which no `makePixmap 1 FILE` in the scene makes: objects "
            "made with it are drawn untextured");
  for (const Diagnostic& d : e.evaluation.warnings) EXPECT_EQ(d.location.line, 1u);
  // Parameters written after the texture count too; defaultMaterials clears them.
  EXPECT_EQ(run("texture -3 parameters 2 1 -1 sphere").evaluation.warnings.size(), 1u);
  EXPECT_TRUE(run("texture -3 parameters 2 1 -1 defaultMaterials texture -3 sphere")
                  .evaluation.warnings.empty());
}

TEST(TextureWarningTest, EachValueOfAParametersStatementIsJudged) {
  const Evaluated e =
      run("def slab(t) { texture -3 parameters 2 .5 t cube }\n"
          "use slab(.2) use slab(-1) use slab(-1) use slab(-2)");
  const std::vector<std::string> m = messages(e);
  ASSERT_EQ(m.size(), 2u) << testing::PrintToString(m);
  EXPECT_NE(m[0].find("turbulence -1 is not a number >= 0"), std::string::npos) << m[0];
  EXPECT_NE(m[1].find("turbulence -2 is not a number >= 0"), std::string::npos) << m[1];
}

}  // namespace
}  // namespace hillray
