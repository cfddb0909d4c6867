// The quartic solver: known roots of products of linear factors, close and double roots,
// lower degrees, interval ends, wide coefficient ranges.
#include "render/shapes/quartic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <random>
#include <string>

namespace hillray {
namespace {

// Coefficients of prod (x - r_i) over the given roots, times `scale`.
QuarticCoefficients fromRoots(std::initializer_list<double> roots, double scale = 1.0) {
  QuarticCoefficients c{scale, 0, 0, 0, 0};
  int degree = 0;
  for (const double root : roots) {
    for (int i = degree + 1; i >= 1; --i) c[i] = c[i - 1] - root * c[i];
    c[0] = -root * c[0];
    ++degree;
  }
  return c;
}

TEST(QuarticTest, FourSimpleRootsAscending) {
  std::array<double, 4> roots;
  ASSERT_EQ(solveQuartic(fromRoots({2.0, -1.0, 0.5, 3.0}), -10, 10, roots), 4);
  EXPECT_NEAR(roots[0], -1.0, 1e-15);
  EXPECT_NEAR(roots[1], 0.5, 1e-15);
  EXPECT_NEAR(roots[2], 2.0, 1e-15);
  EXPECT_NEAR(roots[3], 3.0, 4e-15);
}

TEST(QuarticTest, OnlyRootsInsideTheInterval) {
  std::array<double, 4> roots;
  ASSERT_EQ(solveQuartic(fromRoots({2.0, -1.0, 0.5, 3.0}), 0.0, 2.5, roots), 2);
  EXPECT_NEAR(roots[0], 0.5, 1e-15);
  EXPECT_NEAR(roots[1], 2.0, 1e-15);
  // Roots exactly at the ends count, once.
  ASSERT_EQ(solveQuartic(fromRoots({2.0, -1.0, 0.5, 3.0}), 0.5, 2.0, roots), 2);
  EXPECT_EQ(roots[0], 0.5);
  EXPECT_EQ(roots[1], 2.0);
}

TEST(QuarticTest, NoRealRoots) {
  std::array<double, 4> roots;
  // (x^2 + 1)(x^2 + 4)
  EXPECT_EQ(solveQuartic({4, 0, 5, 0, 1}, -100, 100, roots), 0);
  EXPECT_EQ(solveQuartic({0, 0, 0, 0, 0}, -1, 1, roots), 0);
  EXPECT_EQ(solveQuartic({1, 0, 0, 0, 0}, -1, 1, roots), 0);
}

TEST(QuarticTest, LowerDegrees) {
  std::array<double, 4> roots;
  ASSERT_EQ(solveQuartic({-6, 1, 1, 0, 0}, -10, 10, roots), 2);  // (x + 3)(x - 2)
  EXPECT_NEAR(roots[0], -3.0, 1e-15);
  EXPECT_NEAR(roots[1], 2.0, 1e-15);
  ASSERT_EQ(solveQuartic({-1, 2, 0, 0, 0}, -10, 10, roots), 1);
  EXPECT_EQ(roots[0], 0.5);
  ASSERT_EQ(solveQuartic(fromRoots({-0.25, 0.75, 4.0}), -10, 10, roots), 3);
  EXPECT_NEAR(roots[2], 4.0, 1e-14);
}

TEST(QuarticTest, CloseRootsAreSeparated) {
  std::array<double, 4> roots;
  ASSERT_EQ(solveQuartic(fromRoots({1.0, 1.0 + 1e-6, -2.0, 5.0}), -10, 10, roots), 4);
  EXPECT_NEAR(roots[1], 1.0, 1e-10);
  EXPECT_NEAR(roots[2], 1.0 + 1e-6, 1e-10);
}

TEST(QuarticTest, DoubleRootThatRoundsToZeroIsFoundOnce) {
  std::array<double, 4> roots;
  // (x - 1)^2 (x + 2)(x - 3): p(1) is exactly 0.
  ASSERT_EQ(solveQuartic(fromRoots({1.0, 1.0, -2.0, 3.0}), -10, 10, roots), 3);
  EXPECT_EQ(roots[1], 1.0);
}

TEST(QuarticTest, CrossingsOnlyLeaveOutADoubleRootButNotATripleOne) {
  std::array<double, 4> roots;
  // (x - 1)^2 (x + 2)(x - 3): p touches zero at 1 without changing sign (a tangent ray).
  ASSERT_EQ(solveQuartic(fromRoots({1.0, 1.0, -2.0, 3.0}), -10, 10, roots, QuarticRoots::crossings), 2);
  EXPECT_EQ(roots[0], -2.0);
  EXPECT_EQ(roots[1], 3.0);
  // (x - 1)^3 (x + 2): p crosses zero at 1 (an inflection), which stays.
  ASSERT_EQ(solveQuartic(fromRoots({1.0, 1.0, 1.0, -2.0}), -10, 10, roots, QuarticRoots::crossings), 2);
  EXPECT_EQ(roots[1], 1.0);
  // (x - 1)^2 (x - 2)^2: two touchings, no crossing.
  EXPECT_EQ(solveQuartic(fromRoots({1.0, 1.0, 2.0, 2.0}), -10, 10, roots, QuarticRoots::crossings), 0);
}

TEST(QuarticTest, RandomRootsToWithinTheirConditioning) {
  // A simple root x of p moves by about eps sum |c_i x^i| / |p'(x)| when the coefficients
  // are rounded (and evaluated): the error of any method working from the coefficients. The
  // solver's error, in those units, stays a small number.
  std::mt19937_64 random(21);
  std::uniform_real_distribution<double> uniform(-2.0, 2.0);
  double worst = 0.0;
  int checked = 0;
  for (int i = 0; i < 10000; ++i) {
    std::array<double, 4> expected{uniform(random), uniform(random), uniform(random),
                                   uniform(random)};
    std::sort(expected.begin(), expected.end());
    if (expected[1] - expected[0] < 1e-3 || expected[2] - expected[1] < 1e-3 ||
        expected[3] - expected[2] < 1e-3) {
      continue;  // close roots may merge or split by rounding: not a count to assert
    }
    const double scale = std::pow(10.0, 8 * uniform(random));
    const QuarticCoefficients c =
        fromRoots({expected[0], expected[1], expected[2], expected[3]}, scale);
    std::array<double, 4> roots;
    ASSERT_EQ(solveQuartic(c, -3, 3, roots), 4);
    for (int j = 0; j < 4; ++j) {
      const double x = expected[j];
      double magnitude = 0.0, power = 1.0, slope = 0.0;
      for (int m = 0; m < 4; ++m) slope += (m + 1) * c[m + 1] * std::pow(x, m);
      for (int m = 0; m <= 4; ++m, power *= std::abs(x)) magnitude += std::abs(c[m]) * power;
      const double condition = DBL_EPSILON * magnitude / std::abs(slope);
      worst = std::max(worst, std::abs(roots[j] - x) / condition);
    }
    ++checked;
  }
  EXPECT_GT(checked, 3000);
  EXPECT_LT(worst, 16.0);
  RecordProperty("worstErrorInConditionUnits", std::to_string(worst));
}

}  // namespace
}  // namespace hillray
