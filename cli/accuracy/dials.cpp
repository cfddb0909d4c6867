#include "cli/accuracy/dials.hpp"

#include "cli/accuracy/number_text.hpp"
#include "render/effects.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>

namespace hillray::cli::accuracy {
namespace {

// The converged settings (issue: depth 64 is also the interpreter's largest maxRecursionDepth).
constexpr int kReferenceDepth = 64;
constexpr double kReferenceCutoff = 0.0;
constexpr double kReferenceThreshold = 0.0;
constexpr int kReferenceTessellation = 64;

constexpr int kDepths[] = {0, 1, 2, 3, 4, 5, 6, 8, 12, 16, 24, 32};
// Powers of two around Hill's 1/255, largest first; each written as 1/N.
constexpr int kCutoffDenominators[] = {8, 16, 32, 64, 128, 255, 1024, 4096};
constexpr double kThresholds[] = {0.9, 0.75, 0.5, 0.25, 0.1, 0.05, 0.02};
constexpr int kTessellations[] = {1, 2, 4, 8, 16, 32};
// render --target-rmse chooses the antialiasing among none and hillray's adaptive method, which
// beats every other method in the same time on every scene measured (docs/antialiasing.md).
constexpr double kPilotAdaptiveThresholds[] = {0.2, 0.1, 0.05, 0.02, 0.01, 0.005};

std::string text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

Trial tracerTrial(const DialContext& context, std::string method, std::string setting,
                  TracerDials dials) {
  return {std::move(method), std::move(setting), context.antialiasing, dials};
}

template <typename Visit>
void forEachMaterial(const std::vector<SceneObject>& objects, Visit&& visit) {
  for (const SceneObject& object : objects) {
    visit(object.material);
    if (object.isBoolean()) forEachMaterial(object.operands, visit);
  }
}

bool secondaryRays(const Effects& effects) {
  return effects.has(Effects::reflection) || effects.has(Effects::refraction);
}

// --- aa -----------------------------------------------------------------------------------

std::vector<Trial> aaSweep(const DialContext&) { return trials(); }

std::vector<Trial> aaPilotSweep(const DialContext&) {
  std::vector<Trial> list{{"none", "-", AntialiasingSettings{}, {}}};
  for (const double threshold : kPilotAdaptiveThresholds) {
    AntialiasingSettings settings;
    settings.method = AntialiasingMethod::adaptive;
    settings.threshold = threshold;
    list.push_back({"adaptive", "a=" + text(threshold), settings, {}});
  }
  return list;
}

Trial aaReference(const DialContext& context, const Trial& row) {
  return referenceTrial(context.referenceSamples, row.antialiasing.filter);
}

std::string neverMoot(const Scene&) { return ""; }

std::string aaHowToSet(const Trial& setting) {
  const AntialiasingSettings& aa = setting.antialiasing;
  std::string options = "--aa " + std::string(antialiasingMethod(aa.method).name);
  if (aa.threshold) options += " --threshold " + text(*aa.threshold);
  const AntialiasingMethodInfo& info = antialiasingMethod(aa.method);
  if (info.uses(AntialiasingOption::samples)) options += " --samples " + std::to_string(aa.samplesPerAxis);
  if (info.uses(AntialiasingOption::depth)) options += " --depth " + std::to_string(aa.depth);
  if (info.uses(AntialiasingOption::filter) && aa.filter != ReconstructionFilter{}) {
    options += " --filter " + filterText(aa.filter);
  }
  return options;
}

// --- depth --------------------------------------------------------------------------------

std::vector<Trial> depthSweep(const DialContext& context) {
  std::vector<Trial> list;
  for (const int depth : kDepths) {
    list.push_back(tracerTrial(context, "depth", std::to_string(depth), {.maxRecursionDepth = depth}));
  }
  return list;
}

Trial depthReference(const DialContext& context, const Trial&) {
  return tracerTrial(context, "depth", std::to_string(kReferenceDepth),
                     {.maxRecursionDepth = kReferenceDepth});
}

// Whether some material's reflectivity or transparency is above the scene's threshold.
std::string noSecondaryRays(const Scene& scene, int depth) {
  if (secondaryRays(liveEffects(scene, true, depth))) return "";
  std::ostringstream why;
  why << "no material's reflectivity is above minReflectivity " << scene.settings.minReflectivity
      << " nor its transparency above minTransparency " << scene.settings.minTransparency
      << ": no reflected or refracted rays";
  return why.str();
}

std::string depthMoot(const Scene& scene) {
  const std::string why = noSecondaryRays(scene, kReferenceDepth);
  return why.empty() ? "" : why + " at any depth";
}

std::string depthHowToSet(const Trial& setting) {
  return "--max-depth " + std::to_string(*setting.tracer.maxRecursionDepth);
}

// --- cutoff -------------------------------------------------------------------------------

std::vector<Trial> cutoffSweep(const DialContext& context) {
  std::vector<Trial> list;
  for (const int n : kCutoffDenominators) {
    list.push_back(tracerTrial(context, "cutoff", "1/" + std::to_string(n),
                               {.weightCutoff = 1.0 / n}));
  }
  return list;
}

Trial cutoffReference(const DialContext& context, const Trial&) {
  return tracerTrial(context, "cutoff", text(kReferenceCutoff), {.weightCutoff = kReferenceCutoff});
}

// Moot without secondary rays; and without refraction (whose straight-on rays through equal
// indices add factors without adding levels), when no path of maxRecursionDepth mirror rays
// can fall below the largest cut-off swept: each ray's weight is a product of at most that
// many traced reflectivities.
std::string cutoffMoot(const Scene& scene) {
  const int depth = scene.settings.maxRecursionDepth;
  const std::string why = noSecondaryRays(scene, depth);
  if (!why.empty()) return why + " at the scene's maxRecursionDepth " + std::to_string(depth);
  if (liveEffects(scene, true, depth).has(Effects::refraction)) return "";
  double smallest = 1.0;
  forEachMaterial(scene.objects, [&](const Material& m) {
    if (tracesReflection(m, scene.settings)) smallest = std::min(smallest, m.reflectivity);
  });
  const double lightest = std::pow(smallest, depth);
  const double largestCutoff = 1.0 / kCutoffDenominators[0];
  if (lightest < largestCutoff) return "";
  std::ostringstream out;
  out << "no ray's weight falls below " << number(lightest, 4)
      << " (the smallest traced reflectivity " << smallest << " to the power maxRecursionDepth "
      << depth << "), above every cut-off swept";
  return out.str();
}

std::string cutoffHowToSet(const Trial& setting) {
  return "no render option (hillray traces with Hill's 1/255; this setting: " + setting.setting + ")";
}

// --- thresholds ---------------------------------------------------------------------------

std::vector<Trial> thresholdsSweep(const DialContext& context) {
  std::vector<Trial> list;
  for (const double t : kThresholds) {
    list.push_back(tracerTrial(context, "thresholds", text(t), {.thresholds = t}));
  }
  return list;
}

Trial thresholdsReference(const DialContext& context, const Trial&) {
  return tracerTrial(context, "thresholds", text(kReferenceThreshold),
                     {.thresholds = kReferenceThreshold});
}

// Every threshold from 0 to the largest swept traces the same rays unless some reflectivity or
// transparency lies in (0, largest].
std::string thresholdsMoot(const Scene& scene) {
  const int depth = scene.settings.maxRecursionDepth;
  if (depth == 0) return "maxRecursionDepth is 0: no reflected or refracted rays at any threshold";
  const double largest = kThresholds[0];
  bool changes = false;
  forEachMaterial(scene.objects, [&](const Material& m) {
    for (const double c : {m.reflectivity, m.transparency}) {
      if (c > 0.0 && c <= largest) changes = true;
    }
  });
  if (changes) return "";
  return "every reflectivity and transparency is 0 or above " + text(largest) +
         ", the largest threshold swept: every threshold traces the same rays";
}

std::string thresholdsHowToSet(const Trial& setting) {
  return "in the scene: minReflectivity " + setting.setting + " minTransparency " + setting.setting;
}

// --- tessellation -------------------------------------------------------------------------

std::vector<Trial> tessellationSweep(const DialContext& context) {
  std::vector<Trial> list;
  for (const int n : kTessellations) {
    list.push_back(tracerTrial(context, "tessellation", std::to_string(n), {.teapotTessellation = n}));
  }
  return list;
}

Trial tessellationReference(const DialContext& context, const Trial&) {
  return tracerTrial(context, "tessellation", std::to_string(kReferenceTessellation),
                     {.teapotTessellation = kReferenceTessellation});
}

std::string tessellationMoot(const Scene& scene) {
  const auto counts = scene.objectCountsByKind();
  const auto teapots = counts.find("teapot");
  return teapots == counts.end() || teapots->second == 0 ? "the scene has no teapot" : "";
}

std::string tessellationHowToSet(const Trial& setting) {
  return "--teapot-tessellation " + std::to_string(*setting.tracer.teapotTessellation);
}

constexpr DialInfo kDials[] = {
    {Dial::aa, "aa", "antialiasing: method and setting", true, aaSweep, aaPilotSweep, aaReference,
     neverMoot, aaHowToSet},
    {Dial::depth, "depth", "maxRecursionDepth", false, depthSweep, depthSweep, depthReference,
     depthMoot, depthHowToSet},
    {Dial::cutoff, "cutoff", "the ray weight cut-off (Hill's 1/255)", false, cutoffSweep,
     cutoffSweep, cutoffReference, cutoffMoot, cutoffHowToSet},
    {Dial::thresholds, "thresholds", "minReflectivity and minTransparency", false,
     thresholdsSweep, thresholdsSweep, thresholdsReference, thresholdsMoot, thresholdsHowToSet},
    {Dial::tessellation, "tessellation", "the teapot's quads per patch side", false,
     tessellationSweep, tessellationSweep, tessellationReference, tessellationMoot,
     tessellationHowToSet},
};

constexpr bool rowsComplete() {
  for (size_t i = 0; i < std::size(kDials); ++i) {
    const DialInfo& row = kDials[i];
    if (size_t(row.dial) != i || row.name.empty() || row.name == "all" || !row.sweep ||
        !row.pilotSweep || !row.reference || !row.mootReason || !row.howToSet) {
      return false;
    }
    for (size_t j = 0; j < i; ++j) {
      if (kDials[j].name == row.name) return false;
    }
  }
  return true;
}
static_assert(std::size(kDials) == size_t(Dial::count), "every Dial needs its row");
static_assert(rowsComplete(), "dial rows are in Dial order, complete, with distinct names");

}  // namespace

std::span<const DialInfo> dials() { return kDials; }

const DialInfo& dialInfo(Dial dial) { return kDials[size_t(dial)]; }

std::optional<Dial> parseDial(std::string_view name) {
  for (const DialInfo& row : kDials) {
    if (row.name == name) return row.dial;
  }
  return std::nullopt;
}

std::string dialNames() {
  std::string names;
  for (size_t i = 0; i < std::size(kDials); ++i) {
    names += (i == 0 ? "" : i + 1 == std::size(kDials) ? " or " : ", ") + std::string(kDials[i].name);
  }
  return names;
}

}  // namespace hillray::cli::accuracy
