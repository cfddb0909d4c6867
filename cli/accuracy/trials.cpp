#include "cli/accuracy/trials.hpp"

#include <cstdint>
#include <sstream>

namespace hillray::cli::accuracy {
namespace {

// POV-Ray's methods at its default threshold (+A0.3) and below, with its default depth (+R3),
// and one deeper setting: the same for hillray's pov1/pov2 and for POV-Ray's own renders.
struct PovSetting {
  double threshold;
  int depth;
};
constexpr PovSetting kPovSettings[] = {{0.3, 3}, {0.1, 3}, {0.03, 3}, {0.1, 4}};
// hillray's own adaptive method, whose threshold is in linear colour (adaptive.hpp).
constexpr double kAdaptiveThresholds[] = {0.2, 0.1, 0.05, 0.02, 0.01};
constexpr int kGridSizes[] = {2, 3, 4};
// random takes n samples in all (not n x n): the same sample counts as grid's.
constexpr int kRandomSamples[] = {4, 9, 16};
// The reference's seed differs from every trial's, so no trial shares its sample positions.
constexpr std::uint64_t kReferenceSeedOffset = 0x5eed;

AntialiasingSettings supersampling(AntialiasingMethod method, int n,
                                   const ReconstructionFilter& filter = {}) {
  AntialiasingSettings settings;
  settings.method = method;
  settings.samplesPerAxis = n;
  settings.filter = filter;
  return settings;
}

// grid and jitter at n x n, random at n in all; box-filtered.
std::vector<Trial> supersamplingTrials() {
  std::vector<Trial> list;
  for (const AntialiasingMethod method : {AntialiasingMethod::grid, AntialiasingMethod::jitter}) {
    const std::string name(antialiasingMethod(method).name);
    for (int n : kGridSizes) {
      list.push_back({name, "n=" + std::to_string(n), supersampling(method, n)});
    }
  }
  for (int n : kRandomSamples) {
    list.push_back({"random", "n=" + std::to_string(n),
                    supersampling(AntialiasingMethod::random, n)});
  }
  return list;
}

// jitter at n x n with each wider reconstruction filter: setting "n=3 tent".
std::vector<Trial> filteredTrials() {
  std::vector<Trial> list;
  for (const FilterKind kind : kFilters) {
    const ReconstructionFilter filter = defaultFilter(kind);
    for (int n : kGridSizes) {
      list.push_back({"jitter", "n=" + std::to_string(n) + " " + filterText(filter),
                      supersampling(AntialiasingMethod::jitter, n, filter)});
    }
  }
  return list;
}

std::string povSettingName(const PovSetting& pov) {
  std::ostringstream setting;
  setting << "a=" << pov.threshold << " r=" << pov.depth;
  return setting.str();
}

// POV-Ray's methods 1 and 2 at kPovSettings.
std::vector<Trial> povTrials() {
  std::vector<Trial> list;
  for (const AntialiasingMethod method : {AntialiasingMethod::pov1, AntialiasingMethod::pov2}) {
    for (const PovSetting& pov : kPovSettings) {
      AntialiasingSettings settings;
      settings.method = method;
      settings.threshold = pov.threshold;
      settings.depth = pov.depth;
      const std::string setting = povSettingName(pov);
      list.push_back({std::string(antialiasingMethod(method).name), setting, settings});
    }
  }
  return list;
}

// hillray's own adaptive method at kAdaptiveThresholds.
std::vector<Trial> adaptiveTrials() {
  std::vector<Trial> list;
  for (double threshold : kAdaptiveThresholds) {
    AntialiasingSettings settings;
    settings.method = AntialiasingMethod::adaptive;
    settings.threshold = threshold;
    std::ostringstream setting;
    setting << "a=" << threshold;
    list.push_back({"adaptive", setting.str(), settings});
  }
  return list;
}

}  // namespace

SceneSettings withDials(SceneSettings settings, const TracerDials& dials) {
  if (dials.maxRecursionDepth) settings.maxRecursionDepth = *dials.maxRecursionDepth;
  if (dials.weightCutoff) settings.weightCutoff = *dials.weightCutoff;
  if (dials.thresholds) settings.minReflectivity = settings.minTransparency = *dials.thresholds;
  return settings;
}

std::vector<Trial> trials() {
  std::vector<Trial> list;
  list.push_back({"none", "-", AntialiasingSettings{}});
  for (const std::vector<Trial>& family :
       {supersamplingTrials(), filteredTrials(), povTrials(), adaptiveTrials()}) {
    list.insert(list.end(), family.begin(), family.end());
  }
  return list;
}

Trial referenceTrial(int samplesPerAxis, const ReconstructionFilter& filter) {
  AntialiasingSettings settings =
      supersampling(AntialiasingMethod::jitter, samplesPerAxis, filter);
  settings.seed = AntialiasingSettings{}.seed + kReferenceSeedOffset;
  const std::string setting = "n=" + std::to_string(samplesPerAxis) +
                              (filter == ReconstructionFilter{} ? "" : " " + filterText(filter));
  return {"jitter", setting, settings};
}

std::vector<PovrayTrial> povrayTrials() {
  std::vector<PovrayTrial> list;
  for (const char* method : {"1", "2"}) {
    for (const PovSetting& pov : kPovSettings) {
      std::ostringstream threshold;
      threshold << "+A" << pov.threshold;
      list.push_back({std::string("povray-am") + method, povSettingName(pov),
                      {threshold.str(), std::string("+AM") + method,
                       "+R" + std::to_string(pov.depth), "-J"}});
    }
  }
  return list;
}

}  // namespace hillray::cli::accuracy
