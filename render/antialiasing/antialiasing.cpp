#include "render/antialiasing/antialiasing.hpp"

#include "render/antialiasing/adaptive.hpp"
#include "render/antialiasing/centre_sampling.hpp"
#include "render/antialiasing/pov_method1.hpp"
#include "render/antialiasing/pov_method2.hpp"
#include "render/antialiasing/sample_patterns.hpp"
#include "render/antialiasing/supersampling.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace hillray {
namespace {

using Settings = AntialiasingSettings;
using Made = std::unique_ptr<Antialiaser>;

// grid, jitter and random: their pattern, reconstructed by the settings' filter.
template <SamplePlacement place>
Made makePatterned(const Settings& s) {
  return makeSupersampling(SamplePattern{place, s.samplesPerAxis, s.seed}, s.filter);
}

int one(const Settings&) { return 1; }
int squareOfSamples(const Settings& s) { return s.samplesPerAxis * s.samplesPerAxis; }
int samplesInAll(const Settings& s) { return s.samplesPerAxis; }

// What the options mean, where several methods share a meaning.
constexpr std::string_view samplesPerAxis = "samples per axis (n x n per pixel)";
constexpr std::string_view povThreshold = "colour difference that triggers supersampling, as POV-Ray's +A";
constexpr std::string_view seedOfPositions = "seed of the sample positions";
constexpr std::string_view filterOfSamples = "reconstruction filter";
constexpr double povDefaultThreshold = 0.3;  // POV-Ray's +A default

constexpr AntialiasingMethodInfo methods[] = {
    {AntialiasingMethod::none, "none", "one ray per pixel", {}, 0.0, one,
     [](const Settings&) -> Made { return std::make_unique<CentreSampling>(); }},
    {AntialiasingMethod::grid, "grid", "regular",
     {.samples = samplesPerAxis, .filter = filterOfSamples}, 0.0, squareOfSamples,
     makePatterned<gridSamples>},
    {AntialiasingMethod::jitter, "jitter", "stratified",
     {.samples = samplesPerAxis, .seed = seedOfPositions, .filter = filterOfSamples}, 0.0,
     squareOfSamples, makePatterned<jitterSamples>},
    {AntialiasingMethod::random, "random", "uniform",
     {.samples = "samples per pixel", .seed = seedOfPositions, .filter = filterOfSamples}, 0.0,
     samplesInAll, makePatterned<randomSamples>},
    {AntialiasingMethod::pov1, "pov1", "POV-Ray's +AM1 with -J",
     {.threshold = povThreshold, .depth = "R x R supersampling grid (POV-Ray's +R)"},
     povDefaultThreshold, [](const Settings& s) { return s.depth * s.depth + 1; },
     [](const Settings& s) -> Made { return std::make_unique<PovMethod1>(thresholdOf(s), s.depth); }},
    {AntialiasingMethod::pov2, "pov2", "POV-Ray's +AM2 with -J",
     {.threshold = povThreshold, .depth = "recursion depth (POV-Ray's +R)"}, povDefaultThreshold,
     [](const Settings& s) {
       const int side = (1 << (s.depth - 1)) + 1;
       return side * side;
     },
     [](const Settings& s) -> Made { return std::make_unique<PovMethod2>(thresholdOf(s), s.depth); }},
    // 0.05 is in linear colour, about 13 of 255 steps: on examples/showcase.sdl it gives an RMSE
    // near 0.3 steps at 640 x 480 for 1.7 rays per pixel (docs/antialiasing.md).
    {AntialiasingMethod::adaptive, "adaptive", "hillray's own: docs/antialiasing.md",
     {.threshold = "largest colour difference a flat pixel may show, linear, 1 = full scale"}, 0.05,
     [](const Settings&) {
       constexpr int side = AdaptiveSampling::finestCellsPerPixelSide + 1;
       return side * side;
     },
     [](const Settings& s) -> Made { return std::make_unique<AdaptiveSampling>(thresholdOf(s)); }},
};

constexpr bool rowsComplete() {
  for (size_t i = 0; i < std::size(methods); ++i) {
    const AntialiasingMethodInfo& row = methods[i];
    if (size_t(row.method) != i || row.name.empty() || row.make == nullptr ||
        row.nominalSamplesPerPixel == nullptr) {
      return false;
    }
    // A method the threshold applies to has a default; one it does not apply to has none.
    if (row.options.threshold.empty() != (row.defaultThreshold == 0.0)) return false;
    for (size_t j = 0; j < i; ++j) {
      if (methods[j].name == row.name) return false;
    }
  }
  return true;
}
static_assert(std::size(methods) == size_t(AntialiasingMethod::count),
              "every AntialiasingMethod needs its row");
static_assert(rowsComplete(),
              "method rows are in AntialiasingMethod order, complete, with distinct names");

// "a, b or c": the methods an option applies to.
std::string methodsUsing(AntialiasingOption option) {
  std::vector<std::string_view> names;
  for (const AntialiasingMethodInfo& row : methods) {
    if (row.uses(option)) names.push_back(row.name);
  }
  std::string text;
  for (size_t i = 0; i < names.size(); ++i) {
    text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + std::string(names[i]);
  }
  return text;
}

}  // namespace

std::string_view AntialiasingOptionMeanings::operator[](AntialiasingOption option) const {
  switch (option) {
    case AntialiasingOption::samples:
      return samples;
    case AntialiasingOption::threshold:
      return threshold;
    case AntialiasingOption::depth:
      return depth;
    case AntialiasingOption::seed:
      return seed;
    case AntialiasingOption::filter:
      return filter;
    case AntialiasingOption::count:
      break;
  }
  return {};
}

std::span<const AntialiasingMethodInfo> antialiasingMethods() { return methods; }

const AntialiasingMethodInfo& antialiasingMethod(AntialiasingMethod method) {
  if (size_t(method) >= std::size(methods)) throw std::invalid_argument("unknown antialiasing method");
  return methods[size_t(method)];
}

AntialiasingMethod parseAntialiasingMethod(std::string_view name) {
  std::string known;
  for (const AntialiasingMethodInfo& row : methods) {
    if (name == row.name) return row.method;
    known += (known.empty() ? "" : ", ") + std::string(row.name);
  }
  throw std::invalid_argument("unknown antialiasing method '" + std::string(name) + "' (known: " +
                              known + ")");
}

double thresholdOf(const AntialiasingSettings& settings) {
  return settings.threshold.value_or(antialiasingMethod(settings.method).defaultThreshold);
}

int nominalSamplesPerPixel(const AntialiasingSettings& settings) {
  return antialiasingMethod(settings.method).nominalSamplesPerPixel(settings);
}

std::unique_ptr<Antialiaser> makeAntialiaser(const AntialiasingSettings& settings) {
  const AntialiasingMethodInfo& row = antialiasingMethod(settings.method);
  if (settings.threshold && !std::isfinite(*settings.threshold)) {
    throw std::invalid_argument("the antialiasing threshold must be a finite number, not " +
                                std::to_string(*settings.threshold));
  }
  if (!settings.filter.isPixelBox() && !row.uses(AntialiasingOption::filter)) {
    throw std::invalid_argument("a reconstruction filter needs --aa " +
                                methodsUsing(AntialiasingOption::filter));
  }
  return row.make(settings);
}

}  // namespace hillray
