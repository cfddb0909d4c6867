#pragma once
// What `hillray render --target-rmse E` / `--time-budget S` renders with: a quick pilot at a
// low resolution measures each live dial's sweep (dials.hpp: the aa dial's none and adaptive
// thresholds, the tracer dials' sweeps from their coarsest), each setting against its dial's
// converged reference and timed against the plain render; then every combination of the
// dials' settings is predicted, and the cheapest predicted to reach E (or the most accurate
// predicted within S) is chosen.
//
// The prediction takes the dials as independent: the squared errors add (RMSE = the root of
// the sum of the dials' mean squared errors), and the times multiply (the plain render's time,
// scaled to the full size by the pixel count, times each dial's ratio to it). The aa dial's
// error and extra rays lie along edges, whose share of the pixels falls as 1 / width: its
// mean squared error and its extra time are scaled by pilot width / full width. How often the
// prediction holds is measured in docs/accuracy.md.

#include "cli/accuracy/dials.hpp"
#include "cli/accuracy/scene_variants.hpp"
#include "cli/commands.hpp"

#include <optional>
#include <string>
#include <vector>

namespace hillray::cli::accuracy {

// What the user asks of the render: at most `targetRmse` 8-bit steps RMSE against the
// converged reference, or the most accurate within `timeBudget` CPU seconds. Times are CPU
// time (all threads): on a shared machine wall-clock times of the pilot's small renders vary
// several-fold from run to run, CPU time far less; on an idle machine a render's wall time is
// about its CPU time over the cores used.
struct AccuracyGoal {
  std::optional<double> targetRmse;
  std::optional<double> timeBudget;
};

// A dial's pilot measurement of one setting, as predicted at the full size.
struct PilotSetting {
  Trial trial;
  double meanSquaredError = 0;  // 8-bit steps squared, against the dial's reference
  double timeRatio = 1;         // its CPU time over the plain render's
};

struct ChosenDial {
  Dial dial = Dial::aa;
  PilotSetting chosen;
};

struct SettingsChoice {
  ImageSize pilotSize;
  double pilotSeconds = 0;            // the pilot's own time, all renders
  std::vector<ChosenDial> dials;      // the live dials, in Dial order
  std::vector<std::string> mootDials;  // "depth: why", the dials left as they are
  bool goalMet = false;               // predicted to meet the goal (else the nearest)
  double predictedRmse = 0;
  double predictedSeconds = 0;  // CPU seconds

  // The settings to render with.
  AntialiasingSettings antialiasing() const;
  TracerDials tracer() const;
};

// The pilot's size for a render of `full`: at most kPilotWidth wide, the same shape.
inline constexpr int kPilotWidth = 80;
ImageSize pilotSize(ImageSize full);

// Runs the pilot and chooses (progress on stderr). Throws if a reference cannot be rendered.
SettingsChoice chooseSettings(SceneVariants& scenes, ImageSize full, int threads,
                              const AccuracyGoal& goal);

// The converged reference of every live dial at once (render --verify): jitter 16 x 16, depth
// 64, the thresholds 0, tessellation 64, and the cut-off at kCombinedReferenceCutoff.
Trial combinedReference(const Scene& scene);
// Not 0 as the cutoff dial's own reference (at the scene's depth) is: at depth 64 a cut-off of
// 0 would follow both branches of every glass surface to depth 64. Below it a ray adds less
// than 1/4096 of its colour (a sixteenth of an 8-bit step).
inline constexpr double kCombinedReferenceCutoff = 1.0 / 4096.0;

}  // namespace hillray::cli::accuracy
