// The time model of `render --target-rmse` / `--time-budget` (cli/accuracy/pilot.hpp): the cost
// per ray calibrated from the pilot's renders, ray-count ratios for the dials that do not change
// what a ray costs, CPU-time ratios for those that do, the aa dial scaled to the full width.
#include "cli/accuracy/pilot.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hillray::cli::accuracy {
namespace {

PilotTrial trial(const std::string& setting, double meanSquaredError, double cpuSeconds, double rays) {
  PilotTrial result;
  result.trial.method = "test";
  result.trial.setting = setting;
  result.meanSquaredError = meanSquaredError;
  result.render.cpuSeconds = cpuSeconds;
  result.render.rays = rays;
  return result;
}

PilotRender plainRender(double cpuSeconds, double rays) {
  PilotRender plain;
  plain.cpuSeconds = cpuSeconds;
  plain.rays = rays;
  return plain;
}

TEST(PilotTimeModel, OnlyAntialiasingAndTessellationChangeWhatARayCosts) {
  EXPECT_TRUE(costPerRayVaries(Dial::aa));
  EXPECT_TRUE(costPerRayVaries(Dial::tessellation));
  EXPECT_FALSE(costPerRayVaries(Dial::depth));
  EXPECT_FALSE(costPerRayVaries(Dial::cutoff));
  EXPECT_FALSE(costPerRayVaries(Dial::thresholds));
}

TEST(PilotTimeModel, TheCostPerRayIsSummedTimeOverSummedRaysOfThePlainKindOfRender) {
  const PilotRender plain = plainRender(0.010, 1000);
  const std::vector<Dial> live{Dial::aa, Dial::depth, Dial::tessellation};
  const std::vector<std::vector<PilotTrial>> trials{
      {trial("a=0.1", 1, 1.0, 1000)},                                  // aa: left out
      {trial("depth 1", 4, 0.030, 2000), trial("depth 8", 0, 0.010, 1000)},
      {trial("tessellation 64", 0, 5.0, 1000)}};                       // left out
  EXPECT_DOUBLE_EQ(plainSecondsPerRay(plain, live, trials), (0.010 + 0.030 + 0.010) / 4000.0);
  EXPECT_DOUBLE_EQ(plainSecondsPerRay(plain, {}, {}), 0.010 / 1000.0);
}

// A depth setting's cost is its rays, whatever its (noisy) time says: the same rays as the
// plain render cost exactly the plain render's time, twice the rays twice.
TEST(PilotTimeModel, ATracerDialIsCostedByItsRays) {
  const PilotRender plain = plainRender(0.004, 1000);
  const std::vector<PilotSetting> front =
      predictedSettings(dialInfo(Dial::depth),
                        {trial("depth 0", 9, 0.0001, 500), trial("depth 3", 1, 0.009, 1000),
                         trial("depth 12", 0, 0.0002, 2000), trial("depth 64", 0, 0.001, 2000)},
                        plain, 1e-5, 0.5);
  ASSERT_EQ(front.size(), 3u);  // depth 64: no faster and no more accurate than depth 12
  EXPECT_EQ(front[0].trial.setting, "depth 0");
  EXPECT_DOUBLE_EQ(front[0].timeRatio, 0.5);
  EXPECT_EQ(front[1].trial.setting, "depth 3");
  EXPECT_DOUBLE_EQ(front[1].timeRatio, 1.0);
  EXPECT_DOUBLE_EQ(front[1].meanSquaredError, 1.0);  // not scaled: a tracer dial's error is spread
  EXPECT_EQ(front[2].trial.setting, "depth 12");
  EXPECT_DOUBLE_EQ(front[2].timeRatio, 2.0);
}

// An aa setting is costed by its time over the plain render's as the cost per ray prices it,
// and its error and extra time scaled to the full width (edges: pilot width / full width).
TEST(PilotTimeModel, AntialiasingIsCostedByTimeAndScaledAlongEdges) {
  const PilotRender plain = plainRender(0.050, 1000);  // a disturbed run: not what prices it
  const std::vector<PilotSetting> front =
      predictedSettings(dialInfo(Dial::aa), {trial("none", 16, 0.010, 1000), trial("a=0.1", 4, 0.030, 3000)},
                        plain, 1e-5, 0.5);
  ASSERT_EQ(front.size(), 2u);
  EXPECT_DOUBLE_EQ(front[0].timeRatio, 1.0);
  EXPECT_DOUBLE_EQ(front[0].meanSquaredError, 8.0);
  EXPECT_DOUBLE_EQ(front[1].timeRatio, 1.0 + (3.0 - 1.0) * 0.5);
  EXPECT_DOUBLE_EQ(front[1].meanSquaredError, 2.0);
}

}  // namespace
}  // namespace hillray::cli::accuracy
