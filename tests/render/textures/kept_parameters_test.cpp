// What the textures keep of their parameters from one hit to the next
// (render/textures/kept_parameters.hpp): made again whenever anything it depends on differs.
#include "render/textures/kept_parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace hillray {
namespace {

TEST(KeptFromParametersTest, MadeAgainWhenTheKeyOrAnyBitOfTheParametersDiffers) {
  KeptFromParameters<int, double> kept;
  int made = 0;
  const auto lookUp = [&](int key, const std::vector<double>& parameters) {
    return kept.lookUp(key, parameters, [&] {
      ++made;
      double sum = key;
      for (double p : parameters) sum = sum * 10.0 + p;
      return sum;
    });
  };
  EXPECT_EQ(lookUp(1, {0.5, 2.0}), 107.0);
  EXPECT_EQ(made, 1);
  EXPECT_EQ(lookUp(1, {0.5, 2.0}), 107.0);  // kept
  EXPECT_EQ(made, 1);
  EXPECT_TRUE(kept.holds(1, {0.5, 2.0}));
  EXPECT_EQ(lookUp(2, {0.5, 2.0}), 207.0);  // another key
  EXPECT_EQ(made, 2);
  EXPECT_EQ(lookUp(2, {0.5}), 20.5);  // another length, the same first number
  EXPECT_EQ(made, 3);
  EXPECT_EQ(lookUp(2, {0.5, 0.0}), 205.0);
  EXPECT_EQ(made, 4);
  EXPECT_EQ(lookUp(2, {0.5, -0.0}), 205.0);  // -0 == +0, but not the same bits
  EXPECT_EQ(made, 5);
  EXPECT_FALSE(kept.holds(2, {0.5, 0.0}));
  EXPECT_EQ(lookUp(2, {std::nextafter(0.5, 1.0), -0.0}), lookUp(2, {std::nextafter(0.5, 1.0), -0.0}));
  EXPECT_EQ(made, 6);
  EXPECT_EQ(lookUp(2, {}), 2.0);  // none at all
  EXPECT_EQ(made, 7);
  EXPECT_EQ(lookUp(2, {1.0, 2.0, 3.0, 4.0}), 21234.0);  // the most it keeps
  EXPECT_EQ(lookUp(2, {1.0, 2.0, 3.0, 4.5}), 21234.5);
  EXPECT_EQ(made, 9);
}

TEST(KeptFromParametersTest, ANanParameterIsKeptByItsBits) {
  KeptFromParameters<int, int> kept;
  int made = 0;
  const std::vector<double> parameters = {std::nan("")};
  kept.lookUp(0, parameters, [&] { return ++made; });
  kept.lookUp(0, parameters, [&] { return ++made; });
  EXPECT_EQ(made, 1);  // NaN != NaN, yet the same list
}

}  // namespace
}  // namespace hillray
