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

struct Measured {
  Image image;
  double seconds = 0;
  double samplesPerPixel = 0;
};

// Renders `runs` times; the first run's image, the median time.
Measured renderTimed(const Scene& scene, RenderSettings settings, int runs) {
  Measured result;
  std::vector<double> times;
  for (int run = 0; run < runs; ++run) {
    RenderStatistics statistics;
    settings.statistics = &statistics;
    const auto start = std::chrono::steady_clock::now();
    Image image = renderScene(scene, settings);
    times.push_back(secondsSince(start));
    if (run == 0) {
      result.image = std::move(image);
      const double pixels = static_cast<double>(settings.width) * settings.height;
      result.samplesPerPixel = static_cast<double>(statistics.rays(RayKind::primary)) / pixels;
    }
  }
  result.seconds = median(times);
  return result;
}

// The converged references, one per reconstruction filter, each rendered once when a row
// first needs it: a filtered row is measured against the reference with its own filter.
class References {
 public:
  References(const Scene& scene, const RenderSettings& base, int samplesPerAxis)
      : scene_(scene), base_(base), samplesPerAxis_(samplesPerAxis) {}

  // Throws, naming the reference, if it cannot be rendered; tried once, not for every row.
  const Measured& forFilter(const std::string& filter) {
    auto found = rendered_.find(filter);
    if (found != rendered_.end()) return found->second;
    if (const auto failed = failed_.find(filter); failed != failed_.end()) {
      throw std::runtime_error(failed->second);
    }
    const Trial reference = referenceTrial(samplesPerAxis_, filter);
    std::cerr << "hillray: accuracy: reference " << reference.method << " " << reference.setting
              << "\n";
    RenderSettings settings = base_;
    settings.antialiasing = reference.antialiasing;
    try {
      return rendered_.emplace(filter, renderTimed(scene_, settings, 1)).first->second;
    } catch (const std::exception& error) {
      failed_[filter] = "its reference (" + reference.method + " " + reference.setting +
                        ") did not render: " + error.what();
      throw std::runtime_error(failed_[filter]);
    }
  }

  // Rendered, not counting the box reference.
  bool anyFiltered() const { return rendered_.size() > 1; }
  const Measured* find(const std::string& filter) const {
    const auto found = rendered_.find(filter);
    return found == rendered_.end() ? nullptr : &found->second;
  }

 private:
  const Scene& scene_;
  RenderSettings base_;
  int samplesPerAxis_;
  std::map<std::string, Measured> rendered_;
  std::map<std::string, std::string> failed_;  // filter -> why it could not render
};

void measureTrials(const Scene& scene, const RenderSettings& base, const AccuracyOptions& options,
                   References& references, Measurements& result) {
  for (const Trial& trial : trials()) {
    std::cerr << "hillray: accuracy: " << trial.method << " " << trial.setting << "\n";
    RenderSettings settings = base;
    settings.antialiasing = trial.antialiasing;
    try {
      const Measured measured = renderTimed(scene, settings, options.runs);
      const Image& against = references.forFilter(trial.antialiasing.filter).image;
      result.rows.push_back({trial.method, trial.setting, trial.antialiasing.filter,
                             measured.samplesPerPixel, measured.seconds,
                             measureError(measured.image, against)});
    } catch (const std::exception& error) {
      result.notes.push_back("Skipped " + trial.method + " " + trial.setting + ": " +
                             error.what() + ".");
    }
  }
}

std::string filteredReferencesNote(const AccuracyOptions& options, const References& references) {
  std::ostringstream note;
  note << "Filtered rows (setting `n=3 tent`: jitter with `--filter tent` at its default "
          "radius) are measured against a reference rendered with that same filter (jitter "
       << options.referenceSamples << "x" << options.referenceSamples
       << ", the reference's seed;";
  const char* separator = " ";
  for (const char* filter : kFilters) {
    const Measured* reference = references.find(filter);
    if (!reference) continue;
    note << separator << filter << " " << number(reference->seconds, 3) << " s";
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
      result.rows.push_back({trial.method, trial.setting, "box", 0, median(times),
                             measureError(linearImage(image8), boxReference)});
    } catch (const std::exception& error) {
      result.notes.push_back("Skipped " + trial.method + " " + trial.setting + ": " + error.what());
    }
  }
}

}  // namespace

Measurements measure(const Scene& scene, const AccuracyOptions& options) {
  RenderSettings base;
  base.width = options.size.width;
  base.height = options.size.height;
  base.threads = options.threads;

  Measurements result;
  References references(scene, base, options.referenceSamples);
  result.reference = referenceTrial(options.referenceSamples, "box");
  const Measured& boxReference = references.forFilter("box");
  result.referenceSeconds = boxReference.seconds;

  measureTrials(scene, base, options, references, result);
  if (references.anyFiltered()) result.notes.push_back(filteredReferencesNote(options, references));

  if (options.noPovray) {
    result.notes.push_back(
        "POV-Ray's rows (povray-am1, povray-am2) were not asked for (--no-povray).");
  } else if (povrayAvailable()) {
    measurePovray(scene, base, options, boxReference.image, result);
    result.notes.push_back(
        "POV-Ray rows: the whole `povray` process is timed (parsing and start-up included), "
        "with `+A<a> +AM<m> +R<r> -J`; its samples per pixel are not known here (?). Its image is "
        "8-bit, so its error includes rounding to 8 bits (about 0.29 steps RMSE on its own).");
  } else {
    result.notes.push_back("POV-Ray's rows (povray-am1, povray-am2) are not measured: `povray` is "
                           "not installed (scripts/install-deps).");
  }
  return result;
}

}  // namespace hillray::cli::accuracy
