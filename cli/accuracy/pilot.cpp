#include "cli/accuracy/pilot.hpp"

#include "cli/accuracy/measurement.hpp"
#include "image/image_error.hpp"
#include "render/render_statistics.hpp"
#include "render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iostream>
#include <limits>
#include <map>

namespace hillray::cli::accuracy {
namespace {

constexpr int kPilotRuns = 3;          // timing runs per pilot setting; the least counts
constexpr int kReferenceSamples = 16;  // the aa reference: jitter 16 x 16, as `hillray accuracy`

// Merges the set fields of `from` into `into`.
void merge(TracerDials& into, const TracerDials& from) {
  if (from.maxRecursionDepth) into.maxRecursionDepth = from.maxRecursionDepth;
  if (from.weightCutoff) into.weightCutoff = from.weightCutoff;
  if (from.thresholds) into.thresholds = from.thresholds;
  if (from.teapotTessellation) into.teapotTessellation = from.teapotTessellation;
}

// Renders `runs` times: the first run's image and rays, the least CPU time.
PilotRender renderCounted(const Scene& scene, RenderSettings settings, int runs) {
  PilotRender result;
  for (int run = 0; run < runs; ++run) {
    RenderStatistics statistics;
    settings.statistics = &statistics;
    const std::clock_t start = std::clock();
    Image image = renderScene(scene, settings);
    const double seconds = double(std::clock() - start) / CLOCKS_PER_SEC;
    if (run == 0) {
      result.image = std::move(image);
      result.rays = double(statistics.totalRays());
      result.cpuSeconds = seconds;
    }
    result.cpuSeconds = std::min(result.cpuSeconds, seconds);
  }
  return result;
}

// One live dial's pilot: each setting, and each reference (a tracer dial's reference is a
// candidate too), with its error against the dial's reference.
std::vector<PilotTrial> pilotDial(const DialInfo& dial, SceneVariants& scenes, const RenderSettings& base) {
  const DialContext context{AntialiasingSettings{}, kReferenceSamples};
  std::map<std::string, PilotRender> references;
  std::vector<PilotTrial> trials;
  const auto render = [&](const Trial& trial, int runs) {
    RenderSettings settings = base;
    settings.antialiasing = trial.antialiasing;
    return renderCounted(scenes.with(trial.tracer), settings, runs);
  };
  for (const Trial& trial : dial.pilotSweep(context)) {
    const Trial reference = dial.reference(context, trial);
    const std::string key = reference.method + " " + reference.setting;
    if (!references.count(key)) {
      std::cerr << "hillray: pilot: reference " << key << "\n";
      references.emplace(key, render(reference, dial.dial == Dial::aa ? 1 : kPilotRuns));
      if (dial.dial != Dial::aa) trials.push_back({reference, 0.0, references.at(key)});
    }
    PilotRender result = render(trial, kPilotRuns);
    const double rmse = measureError(result.image, references.at(key).image).all.rmse;
    trials.push_back({trial, rmse * rmse, std::move(result)});
  }
  return trials;
}

// The settings no other is both faster and more accurate than, fastest first.
std::vector<PilotSetting> paretoFront(std::vector<PilotSetting> list) {
  std::stable_sort(list.begin(), list.end(), [](const PilotSetting& a, const PilotSetting& b) {
    return a.timeRatio < b.timeRatio ||
           (a.timeRatio == b.timeRatio && a.meanSquaredError < b.meanSquaredError);
  });
  std::vector<PilotSetting> front;
  for (const PilotSetting& setting : list) {
    if (front.empty() || setting.meanSquaredError < front.back().meanSquaredError) {
      front.push_back(setting);
    }
  }
  return front;
}

}  // namespace

bool costPerRayVaries(Dial dial) { return dial == Dial::aa || dial == Dial::tessellation; }

double plainSecondsPerRay(const PilotRender& plain, const std::vector<Dial>& live,
                          const std::vector<std::vector<PilotTrial>>& trials) {
  double seconds = plain.cpuSeconds, rays = plain.rays;
  for (size_t d = 0; d < live.size(); ++d) {
    if (costPerRayVaries(live[d])) continue;
    for (const PilotTrial& trial : trials[d]) {
      seconds += trial.render.cpuSeconds;
      rays += trial.render.rays;
    }
  }
  return rays > 0 ? seconds / rays : 0.0;
}

std::vector<PilotSetting> predictedSettings(const DialInfo& dial, const std::vector<PilotTrial>& trials,
                                            const PilotRender& plain, double secondsPerRay,
                                            double edgeScale) {
  std::vector<PilotSetting> settings;
  const double plainSeconds = secondsPerRay * plain.rays;
  for (const PilotTrial& trial : trials) {
    PilotSetting setting{trial.trial, trial.meanSquaredError, 1.0};
    if (!costPerRayVaries(dial.dial)) {
      setting.timeRatio = plain.rays > 0 ? trial.render.rays / plain.rays : 1.0;
    } else if (plainSeconds > 0) {
      setting.timeRatio = trial.render.cpuSeconds / plainSeconds;
    }
    if (dial.alongEdges) {
      setting.meanSquaredError *= edgeScale;
      setting.timeRatio = 1.0 + (setting.timeRatio - 1.0) * edgeScale;
    }
    settings.push_back(setting);
  }
  return paretoFront(std::move(settings));
}

AntialiasingSettings SettingsChoice::antialiasing() const {
  for (const ChosenDial& dial : dials) {
    if (dial.dial == Dial::aa) return dial.chosen.trial.antialiasing;
  }
  return {};
}

TracerDials SettingsChoice::tracer() const {
  TracerDials tracer;
  for (const ChosenDial& dial : dials) merge(tracer, dial.chosen.trial.tracer);
  return tracer;
}

ImageSize pilotSize(ImageSize full) {
  if (full.width <= kPilotWidth) return full;
  const int height = static_cast<int>(std::lround(double(full.height) * kPilotWidth / full.width));
  return {kPilotWidth, std::max(1, height)};
}

SettingsChoice chooseSettings(SceneVariants& scenes, ImageSize full, int threads,
                              const AccuracyGoal& goal) {
  const auto start = std::chrono::steady_clock::now();
  SettingsChoice choice;
  choice.pilotSize = pilotSize(full);
  RenderSettings base;
  base.width = choice.pilotSize.width;
  base.height = choice.pilotSize.height;
  base.threads = threads;
  std::cerr << "hillray: pilot at " << base.width << "x" << base.height << "\n";
  const PilotRender plain = renderCounted(scenes.base(), base, kPilotRuns);
  const double edgeScale = double(choice.pilotSize.width) / full.width;

  std::vector<Dial> live;
  std::vector<std::vector<PilotTrial>> trials;
  for (const DialInfo& dial : dials()) {
    if (const std::string moot = dial.mootReason(scenes.base()); !moot.empty()) {
      choice.mootDials.push_back(std::string(dial.name) + ": " + moot);
      continue;
    }
    live.push_back(dial.dial);
    trials.push_back(pilotDial(dial, scenes, base));
  }
  choice.secondsPerRay = plainSecondsPerRay(plain, live, trials);
  std::vector<std::vector<PilotSetting>> fronts;
  for (size_t d = 0; d < live.size(); ++d) {
    fronts.push_back(predictedSettings(dialInfo(live[d]), trials[d], plain, choice.secondsPerRay, edgeScale));
  }

  // Every combination of the fronts' settings, as an odometer over their indices.
  // The plain render at the full size: its rays scale with the pixel count.
  const double pixelScale = double(full.width) * full.height /
                            (double(choice.pilotSize.width) * choice.pilotSize.height);
  const double plainSeconds = choice.secondsPerRay * plain.rays * pixelScale;
  std::vector<size_t> index(fronts.size(), 0), best;
  double bestRmse = 0, bestSeconds = 0;
  bool bestMeets = false;
  for (bool more = true; more;) {
    double squared = 0, ratio = 1;
    for (size_t d = 0; d < fronts.size(); ++d) {
      squared += fronts[d][index[d]].meanSquaredError;
      ratio *= fronts[d][index[d]].timeRatio;
    }
    const double rmse = std::sqrt(squared);
    const double seconds = plainSeconds * ratio;
    const bool meets = goal.targetRmse ? rmse <= *goal.targetRmse
                                       : goal.timeBudget && seconds <= *goal.timeBudget;
    // Meeting the goal first; then, for a target the fastest, for a budget the most accurate;
    // short of the goal, the nearest to it.
    bool better = best.empty() || (meets && !bestMeets);
    if (!better && meets == bestMeets) {
      const bool byTime = goal.targetRmse ? meets : !meets;
      better = byTime ? seconds < bestSeconds || (seconds == bestSeconds && rmse < bestRmse)
                      : rmse < bestRmse || (rmse == bestRmse && seconds < bestSeconds);
    }
    if (better) {
      best = index;
      bestRmse = rmse;
      bestSeconds = seconds;
      bestMeets = meets;
    }
    more = false;
    for (size_t d = 0; d < fronts.size(); ++d) {
      if (++index[d] < fronts[d].size()) {
        more = true;
        break;
      }
      index[d] = 0;
    }
  }
  for (size_t d = 0; d < fronts.size(); ++d) choice.dials.push_back({live[d], fronts[d][best[d]]});
  choice.goalMet = bestMeets;
  choice.predictedRmse = bestRmse;
  choice.predictedSeconds = bestSeconds;
  choice.pilotSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return choice;
}

Trial combinedReference(const Scene& scene) {
  const DialContext context{AntialiasingSettings{}, kReferenceSamples};
  Trial reference = referenceTrial(kReferenceSamples);
  reference.method = "converged";
  std::string setting = reference.setting;
  for (const DialInfo& dial : dials()) {
    if (dial.dial == Dial::aa || !dial.mootReason(scene).empty()) continue;
    Trial own = dial.reference(context, {});
    if (dial.dial == Dial::cutoff) own.tracer.weightCutoff = kCombinedReferenceCutoff;
    merge(reference.tracer, own.tracer);
    setting += std::string(", ") + std::string(dial.name) + " " +
               (dial.dial == Dial::cutoff
                    ? "1/" + std::to_string(std::lround(1.0 / kCombinedReferenceCutoff))
                    : own.setting);
  }
  reference.setting = "jitter " + setting;
  return reference;
}

}  // namespace hillray::cli::accuracy
