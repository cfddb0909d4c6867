#include "cli/accuracy/target_render.hpp"

#include "cli/accuracy/measurement.hpp"
#include "cli/accuracy/number_text.hpp"
#include "cli/accuracy/pilot.hpp"
#include "image/image_error.hpp"
#include "image/image_io.hpp"

#include <cstdio>
#include <iostream>

namespace hillray::cli {

int renderToGoal(const RenderOptions& options) {
  using namespace accuracy;
  const ImageWriteOptions writeOptions{options.bitDepth, options.alpha};
  checkImageOutputPath(options.output, writeOptions);
  SceneVariants scenes(options.input);
  const AccuracyGoal goal{options.targetRmse, options.timeBudget};
  const SettingsChoice choice = chooseSettings(scenes, options.size, options.threads, goal);

  std::printf("pilot: %dx%d, %s s, %s CPU ns per ray\n", choice.pilotSize.width, choice.pilotSize.height,
              number(choice.pilotSeconds, 3).c_str(), number(choice.secondsPerRay * 1e9, 0).c_str());
  for (const std::string& moot : choice.mootDials) std::printf("left as it is: %s\n", moot.c_str());
  for (const ChosenDial& dial : choice.dials) {
    const DialInfo& info = dialInfo(dial.dial);
    const PilotSetting& chosen = dial.chosen;
    std::printf("chosen %s: %s %s (%s): RMSE %s alone, time x%s\n", std::string(info.name).c_str(),
                chosen.trial.method.c_str(), chosen.trial.setting.c_str(),
                info.howToSet(chosen.trial).c_str(),
                number(std::sqrt(chosen.meanSquaredError), 3).c_str(),
                number(chosen.timeRatio, 2).c_str());
  }
  const std::string goalText = goal.targetRmse ? "target RMSE " + number(*goal.targetRmse, 3)
                                               : "time budget " + number(*goal.timeBudget, 3) + " CPU s";
  std::printf("predicted: RMSE %s, %s CPU s (%s: %s)\n", number(choice.predictedRmse, 4).c_str(),
              number(choice.predictedSeconds, 4).c_str(), goalText.c_str(),
              choice.goalMet ? "predicted to be met" : "no combination is predicted to meet it; the nearest");

  RenderSettings settings;
  settings.width = options.size.width;
  settings.height = options.size.height;
  settings.threads = options.threads;
  settings.shadows = !options.noShadows;
  settings.alpha = options.alpha;
  settings.antialiasing = choice.antialiasing();
  const Scene scene = scenes.with(choice.tracer());
  const Measured rendered = renderTimed(scene, settings, 1);
  writeImage(options.output, rendered.image, writeOptions);
  std::printf("rendered: %s CPU s, %s s\n", number(rendered.cpuSeconds, 4).c_str(),
              number(rendered.seconds, 4).c_str());
  std::cerr << "hillray: wrote " << options.output.string() << " (" << rendered.image.width << "x"
            << rendered.image.height << ")\n";

  if (options.verify) {
    const Trial reference = combinedReference(scenes.base());
    std::cerr << "hillray: verify: rendering the reference (" << reference.setting << ")\n";
    RenderSettings referenceSettings = settings;
    referenceSettings.alpha = false;
    referenceSettings.antialiasing = reference.antialiasing;
    const Measured converged = renderTimed(scenes.with(reference.tracer), referenceSettings, 1);
    const double achieved = measureError(rendered.image, converged.image).all.rmse;
    std::printf("verify: achieved RMSE %s against the reference (%s, %s s)", number(achieved, 4).c_str(),
                reference.setting.c_str(), number(converged.seconds, 3).c_str());
    if (goal.targetRmse) {
      std::printf(": target %s\n", achieved <= *goal.targetRmse ? "reached" : "missed");
    } else {
      std::printf("\n");
    }
  }
  return 0;
}

}  // namespace hillray::cli
