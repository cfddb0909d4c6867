#include "cli/accuracy/measurement.hpp"

#include "cli/accuracy/number_text.hpp"
#include "image/image.hpp"
#include "platform/atomic_file.hpp"
#include "platform/temporary_directory.hpp"
#include "povray/pov_export.hpp"
#include "povray/povray_runner.hpp"
#include "render/default_camera.hpp"
#include "render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace hillray::cli::accuracy {
namespace {

namespace fs = std::filesystem;

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The converged references, each rendered once when a row first needs it: a filtered aa row is
// measured against the reference with its own filter, a tracer dial's rows against the dial's.
class References {
 public:
  References(TrialRenders& renders, const RenderSettings& base) : renders_(renders), base_(base) {}

  // Throws, naming the reference, if it cannot be rendered; tried once, not for every row.
  const Measured& get(const Trial& reference) {
    const std::string name = reference.method + " " + reference.setting;
    auto found = rendered_.find(name);
    if (found != rendered_.end()) return found->second;
    if (const auto failed = failed_.find(name); failed != failed_.end()) {
      throw std::runtime_error(failed->second);
    }
    RenderSettings settings = base_;
    settings.antialiasing = reference.antialiasing;
    try {
      return rendered_.emplace(name, renders_.render("reference " + name, reference.tracer, settings, 1))
          .first->second;
    } catch (const std::exception& error) {
      failed_[name] = "its reference (" + name + ") did not render: " + error.what();
      throw std::runtime_error(failed_[name]);
    }
  }

  const Measured* find(const Trial& reference) const {
    const auto found = rendered_.find(reference.method + " " + reference.setting);
    return found == rendered_.end() ? nullptr : &found->second;
  }

 private:
  TrialRenders& renders_;
  RenderSettings base_;
  std::map<std::string, Measured> rendered_;   // by "method setting"
  std::map<std::string, std::string> failed_;  // "method setting" -> why it could not render
};

// The rows of one dial's sweep, each against its reference.
void measureSweep(const DialInfo& dial, const DialContext& context, TrialRenders& renders,
                  const RenderSettings& base, const AccuracyOptions& options,
                  References& references, Measurements& result) {
  for (const Trial& trial : dial.sweep(context)) {
    RenderSettings settings = base;
    settings.antialiasing = trial.antialiasing;
    try {
      const Measured measured =
          renders.render(trial.method + " " + trial.setting, trial.tracer, settings, options.runs);
      const Image& against = references.get(dial.reference(context, trial)).image;
      Row row{trial.method, trial.setting, filterText(trial.antialiasing.filter),
              measured.samplesPerPixel, measured.seconds, measureError(measured.image, against)};
      row.dial = std::string(dial.name);
      row.errorMap = errorMap(measured.image, against);
      result.rows.push_back(std::move(row));
    } catch (const std::exception& error) {
      result.notes.push_back("Skipped " + trial.method + " " + trial.setting + ": " +
                             error.what() + ".");
    }
  }
}

std::string filteredReferencesNote(const AccuracyOptions& options, const References& references,
                                   bool& anyFiltered) {
  std::ostringstream note;
  note << "Filtered rows (setting `n=3 tent`: jitter with `--filter tent` at its default "
          "radius) are measured against a reference rendered with that same filter (jitter "
       << options.referenceSamples << "x" << options.referenceSamples
       << ", the reference's seed;";
  const char* separator = " ";
  for (const FilterKind kind : kFilters) {
    const Measured* reference =
        references.find(referenceTrial(options.referenceSamples, defaultFilter(kind)));
    if (!reference) continue;
    anyFiltered = true;
    note << separator << filterKindInfo(kind).name << " " << number(reference->seconds, 3) << " s";
    separator = ", ";
  }
  note << "), edge pixels included, so they measure sampling error rather than the filter's "
          "blur. Their errors are not comparable with the other rows', which share the box "
          "reference.";
  return note.str();
}

// POV-Ray's own +AM1/+AM2 on the exported scene, timed as whole processes and measured
// against the box reference.
void measurePovray(const Scene& scene, const RenderSettings& base, const AccuracyOptions& options,
                   const Image& boxReference, Measurements& result) {
  // The exported scene and POV-Ray's image, removed when the rows are measured.
  const platform::TemporaryDirectory scratch(options.outputDirectory, ".hillray-accuracy-");
  const fs::path pov = scratch.path() / "scene.pov";
  platform::writeTextFileAtomically(pov,
                                    exportPov(scene, cameraFor(scene), base.width, base.height));
  for (const PovrayTrial& trial : povrayTrials()) {
    std::cerr << "hillray: accuracy: " << trial.method << " " << trial.setting << "\n";
    try {
      std::vector<double> times;
      Image8 image8;
      for (int run = 0; run < options.runs; ++run) {
        const auto start = std::chrono::steady_clock::now();
        image8 = renderWithPovray(pov, base.width, base.height, scratch.path() / "povray.png",
                                  trial.options);
        times.push_back(secondsSince(start));
      }
      const Image image = linearImage(image8);
      Row row{trial.method, trial.setting, "box", 0, median(times),
              measureError(image, boxReference)};
      row.errorMap = errorMap(image, boxReference);
      result.rows.push_back(std::move(row));
    } catch (const std::exception& error) {
      result.notes.push_back("Skipped " + trial.method + " " + trial.setting + ": " + error.what());
    }
  }
}


// The aa dial: the catalogue against the box reference (and the filtered references), then
// POV-Ray's own rows.
void measureAntialiasing(const DialContext& context, SceneVariants& scenes, TrialRenders& renders,
                         const RenderSettings& base, const AccuracyOptions& options,
                         References& references, Measurements& result) {
  const DialInfo& dial = dialInfo(Dial::aa);
  DialResult measured{Dial::aa, "", referenceTrial(options.referenceSamples), 0};
  const Measured& boxReference = references.get(measured.reference);
  measured.referenceSeconds = boxReference.seconds;
  result.dials.push_back(measured);

  measureSweep(dial, context, renders, base, options, references, result);
  bool anyFiltered = false;
  const std::string filtered = filteredReferencesNote(options, references, anyFiltered);
  if (anyFiltered) result.notes.push_back(filtered);

  if (options.noPovray) {
    result.notes.push_back(
        "POV-Ray's rows (povray-am1, povray-am2) were not asked for (--no-povray).");
  } else if (!renders.runsPovray()) {
    // (recording the renders hillray makes: POV-Ray's are not among them)
  } else if (povrayAvailable()) {
    measurePovray(scenes.base(), base, options, boxReference.image, result);
    result.notes.push_back(
        "POV-Ray rows: the whole `povray` process is timed (parsing and start-up included), "
        "with `+A<a> +AM<m> +R<r> -J`; its samples per pixel are not known here (?). Its image is "
        "8-bit, so its error includes rounding to 8 bits (about 0.29 steps RMSE on its own).");
  } else {
    result.notes.push_back("POV-Ray's rows (povray-am1, povray-am2) are not measured: `povray` is "
                           "not installed (scripts/install-deps).");
  }
}

}  // namespace

Measured renderTimed(const Scene& scene, RenderSettings settings, int runs) {
  Measured result;
  std::vector<double> times, cpuTimes;
  for (int run = 0; run < runs; ++run) {
    RenderStatistics statistics;
    settings.statistics = &statistics;
    const std::clock_t cpuStart = std::clock();
    const auto start = std::chrono::steady_clock::now();
    Image image = renderScene(scene, settings);
    times.push_back(secondsSince(start));
    cpuTimes.push_back(double(std::clock() - cpuStart) / CLOCKS_PER_SEC);
    if (run == 0) {
      result.image = std::move(image);
      const double pixels = static_cast<double>(settings.width) * settings.height;
      result.samplesPerPixel = static_cast<double>(statistics.rays(RayKind::primary)) / pixels;
    }
  }
  result.seconds = median(times);
  result.cpuSeconds = median(cpuTimes);
  return result;
}

Measured LocalTrialRenders::render(const std::string& label, const TracerDials& tracer,
                                   const RenderSettings& settings, int runs) {
  std::cerr << "hillray: accuracy: " << label << "\n";
  const Scene scene = scenes_.with(tracer);
  return renderTimed(scene, settings, runs);
}

void LocalTrialRenders::progress(const std::string& line) { std::cerr << "hillray: accuracy: " << line << "\n"; }

Measurements measure(SceneVariants& scenes, const AccuracyOptions& options) {
  LocalTrialRenders renders(scenes);
  return measure(scenes, options, renders);
}

Measurements measure(SceneVariants& scenes, const AccuracyOptions& options, TrialRenders& renders) {
  RenderSettings base;
  base.width = options.size.width;
  base.height = options.size.height;
  base.threads = options.threads;
  const DialContext context{options.antialiasing, options.referenceSamples};

  Measurements result;
  References references(renders, base);
  for (const Dial dial : options.dials) {
    const DialInfo& info = dialInfo(dial);
    if (const std::string moot = info.mootReason(scenes.base()); !moot.empty()) {
      renders.progress("dial " + std::string(info.name) + " skipped: " + moot);
      result.dials.push_back({dial, moot, {}, 0});
      result.notes.push_back("Dial " + std::string(info.name) + " skipped: " + moot + ".");
      continue;
    }
    if (dial == Dial::aa) {
      measureAntialiasing(context, scenes, renders, base, options, references, result);
      continue;
    }
    DialResult measured{dial, "", info.reference(context, {}), 0};
    measureSweep(info, context, renders, base, options, references, result);
    if (const Measured* reference = references.find(measured.reference)) {
      measured.referenceSeconds = reference->seconds;
    }
    result.dials.push_back(measured);
  }
  return result;
}

}  // namespace hillray::cli::accuracy
