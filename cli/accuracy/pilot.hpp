#pragma once
// What `hillray render --target-rmse E` / `--time-budget S` renders with: a quick pilot at a
// low resolution renders each live dial's sweep (dials.hpp: the aa dial's none and adaptive
// thresholds, the tracer dials' sweeps from their coarsest), each setting measured against its
// dial's converged reference, timed (CPU) and its rays counted; then every combination of the
// dials' settings is predicted, and the cheapest predicted to reach E (or the most accurate
// predicted within S) is chosen.
//
// The prediction takes the dials as independent: the squared errors add (RMSE = the root of
// the sum of the dials' mean squared errors), and the times multiply: the plain render's time
// at the full size, times each dial's ratio to it.
//   - The plain render's time is its rays (scaled by the pixel count) times a CPU cost per ray
//     calibrated by the pilot itself, from every pilot render whose rays cost what the plain
//     render's do (the plain one and the depth, cutoff and thresholds sweeps): their summed
//     time over their summed rays. One render of a few milliseconds, timed on a shared
//     machine, is off by tens of percent; a few dozen summed are not.
//   - The depth, cutoff and thresholds dials change how many rays are traced, not what a ray
//     costs: a setting's ratio is its counted rays over the plain render's, exact and free of
//     timing noise (timed ratios of such short renders, multiplied over three dials, put the
//     prediction off by a factor of 2 to 5 on mirror and glass scenes).
//   - The aa dial (adaptive's work per sample grows as its threshold falls) and the
//     tessellation dial (more triangles per ray) change what a ray costs: their ratio is the
//     setting's CPU time (the least of 3 runs) over the plain render's as calibrated above.
//   - The aa dial's error and extra rays lie along edges, whose share of the pixels falls as
//     1 / width: its mean squared error and its extra time are scaled by pilot width / full
//     width.
// How often the prediction holds is measured in docs/accuracy.md.

#include "cli/accuracy/dials.hpp"
#include "cli/accuracy/scene_variants.hpp"
#include "cli/commands.hpp"
#include "image/image.hpp"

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
  double timeRatio = 1;         // its CPU time over the plain render's (predicted at the full size)
};

struct ChosenDial {
  Dial dial = Dial::aa;
  PilotSetting chosen;
};

struct SettingsChoice {
  ImageSize pilotSize;
  double pilotSeconds = 0;            // the pilot's own time, all renders
  double secondsPerRay = 0;           // the plain render's CPU cost per ray, as calibrated
  std::vector<ChosenDial> dials;      // the live dials, in Dial order
  std::vector<std::string> mootDials;  // "depth: why", the dials left as they are
  bool goalMet = false;               // predicted to meet the goal (else the nearest)
  double predictedRmse = 0;
  double predictedSeconds = 0;  // CPU seconds

  // The settings to render with.
  AntialiasingSettings antialiasing() const;
  TracerDials tracer() const;
};

// The parts of the prediction, for the tests.

// A pilot render: its image, its CPU time (all threads; the least of the runs, as interference
// from other work on the machine only adds time) and the rays it traced (every kind, counted:
// the same in every run).
struct PilotRender {
  Image image;
  double cpuSeconds = 0;
  double rays = 0;
};

// One setting of a dial as the pilot rendered it: its error against the dial's reference (8-bit
// steps squared, at the pilot's size), its time and rays.
struct PilotTrial {
  Trial trial;
  double meanSquaredError = 0;
  PilotRender render;
};

// Whether a dial's settings change what a ray costs: the aa dial's (adaptive's bookkeeping per
// sample grows as its threshold falls) and the tessellation dial's (more triangles to test per
// ray). The others change only how many rays are traced, each shaded as in the plain render.
bool costPerRayVaries(Dial dial);

// CPU seconds per ray of the plain render's kind, from the pilot's renders that trace such rays
// (the plain one, and those of the dials in `live` whose cost per ray does not vary, `trials`
// in the same order): the sum of their times over the sum of their rays.
double plainSecondsPerRay(const PilotRender& plain, const std::vector<Dial>& live,
                          const std::vector<std::vector<PilotTrial>>& trials);

// A dial's settings as predicted at the full size, the ones worth choosing (no other both
// faster and more accurate), fastest first: each one's time ratio to the plain render is its
// rays over the plain render's where the cost per ray does not vary, else its CPU time over
// the plain render's as `secondsPerRay` prices it; the aa dial's error and extra time are
// scaled by `edgeScale` (pilot width / full width).
std::vector<PilotSetting> predictedSettings(const DialInfo& dial, const std::vector<PilotTrial>& trials,
                                            const PilotRender& plain, double secondsPerRay,
                                            double edgeScale);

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
