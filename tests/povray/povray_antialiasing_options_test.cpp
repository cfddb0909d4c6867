#include "povray/povray_antialiasing.hpp"

#include <gtest/gtest.h>

namespace hillray {
namespace {

TEST(PovrayAntialiasingOptions, ForTheMethodsPovRayHas) {
  AntialiasingSettings settings;
  EXPECT_EQ(povrayAntialiasingOptions(settings), (std::vector<std::string>{"-A"}));
  settings.method = AntialiasingMethod::pov1;
  EXPECT_EQ(povrayAntialiasingOptions(settings),
            (std::vector<std::string>{"+A0.3", "+AM1", "+R3", "-J"}));  // the default threshold
  settings.method = AntialiasingMethod::pov2;
  settings.threshold = 0.05;
  settings.depth = 4;
  EXPECT_EQ(povrayAntialiasingOptions(settings),
            (std::vector<std::string>{"+A0.05", "+AM2", "+R4", "-J"}));
  for (const auto method : {AntialiasingMethod::grid, AntialiasingMethod::jitter,
                            AntialiasingMethod::random, AntialiasingMethod::adaptive}) {
    settings.method = method;
    EXPECT_FALSE(povrayAntialiasingOptions(settings).has_value());
  }
}

}  // namespace
}  // namespace hillray
