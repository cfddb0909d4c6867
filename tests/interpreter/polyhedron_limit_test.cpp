// A polyhedron's faces are bounded (interpreter/evaluation_limits.hpp, maxPolyhedronFaces): the
// error is at the first face past the limit, before any corner is computed.
#include "interpreter/evaluation_limits.hpp"
#include "tests/interpreter/interpreter_test_support.hpp"

#include <gtest/gtest.h>

#include <string>

namespace hillray {
namespace {

TEST(PolyhedronLimitTest, FacesPastTheLimitAreALocatedError) {
  std::string text = "polyhedron {\n";
  for (std::size_t i = 0; i <= limits::maxPolyhedronFaces; ++i) text += "face 1 0 0 1 0 0\n";
  text += "}\n";
  const testing_support::ErrorReport error = testing_support::errorOf(text);
  EXPECT_NE(error.message.find("at most " + std::to_string(limits::maxPolyhedronFaces) + " faces"),
            std::string::npos) << error.message;
  EXPECT_EQ(error.line, limits::maxPolyhedronFaces + 2);  // the first face past it
  EXPECT_EQ(error.column, 1u);
}

}  // namespace
}  // namespace hillray
