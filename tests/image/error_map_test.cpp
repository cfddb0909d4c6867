// The false-colour error map: black where the error rounding hides, never black above it,
// lighter as the error grows, one fixed scale for every image.
#include "image/error_map.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hillray {
namespace {

int lightness(const std::array<std::uint8_t, 3>& c) { return c[0] + c[1] + c[2]; }

TEST(ErrorMap, BlackUpToHalfAStepThenLighterAsTheErrorGrows) {
  EXPECT_EQ(errorMapColour(0.0), (std::array<std::uint8_t, 3>{0, 0, 0}));
  EXPECT_EQ(errorMapColour(kErrorMapFloor), (std::array<std::uint8_t, 3>{0, 0, 0}));
  int previous = 0;
  for (double steps = 0.6; steps <= 200; steps *= 1.3) {
    const int now = lightness(errorMapColour(steps));
    EXPECT_GT(now, 0) << steps;
    EXPECT_GE(now, previous) << steps;
    previous = now;
  }
  EXPECT_EQ(errorMapColour(kErrorMapFullScale), errorMapColour(10 * kErrorMapFullScale));
  EXPECT_GT(lightness(errorMapColour(kErrorMapFullScale)), lightness(errorMapColour(2.0)));
}

TEST(ErrorMap, EachPixelShowsItsLargestChannelErrorOnClampedColours) {
  Image reference(3, 1), image(3, 1);
  reference.at(0, 0) = Color(0.5);
  image.at(0, 0) = Color(0.5);                      // exact: black
  reference.at(1, 0) = Color(0.2);
  image.at(1, 0) = Color(0.2, 0.2 + 10.0 / 255, 0.2);  // 10 steps in green
  reference.at(2, 0) = Color(1.0);
  image.at(2, 0) = Color(3.0);                      // brighter than white: clamped, no error
  const Image8 map = errorMap(image, reference);
  ASSERT_EQ(map.width, 3);
  ASSERT_EQ(map.values.size(), 9u);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(map.value(0, 0, c), 0);
    EXPECT_EQ(map.value(1, 0, c), errorMapColour(10.0)[c]);
    EXPECT_EQ(map.value(2, 0, c), 0);
  }
  EXPECT_THROW(errorMap(Image(2, 1), reference), std::invalid_argument);
}

TEST(ErrorMap, TheLegendRunsFromTheFirstColourToTheLast) {
  const Image8 legend = errorMapLegend(64, 2);
  ASSERT_EQ(legend.values.size(), 64u * 2 * 3);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(legend.value(63, 1, c), errorMapColour(kErrorMapFullScale)[c]);
  }
  EXPECT_LT(legend.value(0, 0, 0) + legend.value(0, 0, 1) + legend.value(0, 0, 2),
            legend.value(63, 0, 0) + legend.value(63, 0, 1) + legend.value(63, 0, 2));
}

}  // namespace
}  // namespace hillray
