// Hard cases, family "anisotropic scales": every shape squashed along one axis, by 1e-5 down to
// the smallest normal double. Either it renders as the thin sheet it is (the image it gives at
// 1e-5, where it is already far thinner than a pixel) or the transform is refused with a
// located error that says why: never a silent wrong picture. The line between is
// maxPlacementCondition (render/transform.hpp): a transform that stretches one direction more
// than 2^40 times another is refused.
// Issue 15 defect 4: at 1e-16 a sphere's silhouette speckled and it shadowed itself; at 1e-160
// the sphere, cylinder, cone, tapered cylinder and torus vanished without a word.
// Issue 16 item 4: scales whose product overflows (or underflows), a camera whose look - eye
// overflows: located errors.

#include "image/image.hpp"
#include "render/renderer.hpp"
#include "tests/interpreter/interpreter_test_support.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <sstream>
#include <string>

namespace hillray {
namespace {

// Every shape the language makes with one word (the polyhedron and the mesh are the
// ConvexPolyhedron and TriangleMesh the built-in solids and the teapot already are).
const char* const shapeWords[] = {"cube",   "sphere",      "cylinder",     "cone",
                                  "taperedCylinder 0.4", "square",  "plane", "torus",
                                  "teapot", "tetrahedron", "dodecahedron", "buckyball"};

std::string squashed(const std::string& shape, const std::string& factor) {
  return "camera { eye 2 3 4 look 0 0 0 up 0 1 0 viewAngle 45 }\n"
         "light 3 5 2 1 1 1\n"
         "ambient .2 .2 .2 diffuse .7 .4 .3\n"
         "push rotate 20 1 0 1 scale 1 " + factor + " 1 " + shape + " pop\n";
}

double equalPercent(const Image8& a, const Image8& b) {
  std::size_t equal = 0;
  for (std::size_t i = 0; i < a.values.size(); ++i) equal += a.values[i] == b.values[i];
  return 100.0 * double(equal) / double(a.values.size());
}

class ThinScales : public ::testing::TestWithParam<const char*> {};

TEST_P(ThinScales, RenderAsThinSheetsOrAreRefusedWithAReason) {
  const std::string shape = GetParam();
  RenderSettings settings;
  settings.width = 40;
  settings.height = 30;
  settings.threads = 1;
  const auto image = [&](const std::string& factor) {
    return quantise(renderScene(testing_support::run(squashed(shape, factor)).scene(), settings));
  };
  const Image8 sheet = image("1e-5");
  for (const char* factor : {"1e-8", "1e-11"}) {
    EXPECT_GE(equalPercent(sheet, image(factor)), 99.5) << shape << " scaled by " << factor;
  }
  std::ostringstream smallestNormal;
  smallestNormal.precision(17);
  smallestNormal << DBL_MIN;
  for (const std::string& factor : {std::string("1e-13"), std::string("1e-16"), std::string("1e-160"), smallestNormal.str()}) {
    const testing_support::ErrorReport error = testing_support::errorOf(squashed(shape, factor));
    EXPECT_NE(error.message.find("stretches one direction"), std::string::npos) << error.message;
    EXPECT_EQ(error.line, 4u);
    EXPECT_EQ(error.column, 22u);  // at the `scale`
  }
}

INSTANTIATE_TEST_SUITE_P(EveryShapeWord, ThinScales, ::testing::ValuesIn(shapeWords),
                         [](const auto& info) {
                           std::string name = info.param;
                           return name.substr(0, name.find(' '));
                         });

TEST(NonFiniteGeometry, ScalesThatOverflowOrUnderflowAreRefusedWhereTheyAre) {
  for (const char* scales : {"scale 1e200 1e200 1e200 scale 1e200 1e200 1e200",
                             "scale 1e-200 1e-200 1e-200 scale 1e-200 1e-200 1e-200",
                             "translate 1e308 0 0 translate 1e308 0 0"}) {
    const testing_support::ErrorReport error =
        testing_support::errorOf(std::string("push ") + scales + " sphere pop");
    EXPECT_NE(error.message.find("not finite"), std::string::npos) << scales << ": " << error.message;
    EXPECT_EQ(error.line, 1u);
    EXPECT_GT(error.column, 10u) << scales;  // the second statement, not the first
  }
  // A uniform scale of 1e-200 is well conditioned and finite: an object of size 1e-200.
  EXPECT_EQ(testing_support::run("push scale 1e-200 1e-200 1e-200 sphere pop").scene().objects.size(), 1u);
  // One axis alone by 1e200 is a squash of 1e200, refused as such at once.
  EXPECT_NE(testing_support::errorOf("push scale 1e200 1 1 sphere pop").message.find("stretches one direction"),
            std::string::npos);
}

TEST(NonFiniteGeometry, ACameraWhoseViewOverflowsIsRefused) {
  const testing_support::ErrorReport error =
      testing_support::errorOf("camera { eye 1e308 0 0 look -1e308 0 0 up 0 1 0 viewAngle 40 }\nsphere");
  EXPECT_NE(error.message.find("look - eye overflows"), std::string::npos) << error.message;
  EXPECT_EQ(error.line, 1u);
}

}  // namespace
}  // namespace hillray
