#pragma once
// The antialiasing methods: a closed list (AntialiasingMethod), one row each in the table of
// antialiasing.cpp, which holds everything the rest of the program knows of a method: its name
// as --aa spells it, what each option means to it (and so which options apply), its default
// threshold, its nominal samples per pixel and how to make it. A missing row, or one out of
// order, is a build error. What a method is, is antialiaser.hpp's; the command line's options
// and help text are built from the table (cli/antialiasing_options.hpp).
//
// none: one ray per pixel centre (centre_sampling.hpp). grid / jitter / random: a sample pattern
// (sample_patterns.hpp), box-averaged or filtered (supersampling.hpp). pov1 / pov2: POV-Ray
// 3.7's adaptive methods (+AM1, +AM2, with -J), sample for sample (pov_method1.hpp,
// pov_method2.hpp). adaptive: hillray's own quadtree refinement (adaptive.hpp).

#include "render/antialiasing/antialiaser.hpp"
#include "render/antialiasing/reconstruction_filter.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace hillray {

enum class AntialiasingMethod : std::uint8_t {
  none,
  grid,
  jitter,
  random,
  pov1,
  pov2,
  adaptive,
  count  // not a method: the number of them
};

struct AntialiasingSettings {
  AntialiasingMethod method = AntialiasingMethod::none;
  int samplesPerAxis = 3;  // grid, jitter: n x n samples per pixel; random: n samples in all
  // pov1, pov2: POV-Ray's +A<threshold>; adaptive: the largest channel difference (linear
  // colour, 1 = full scale) a pixel may show and stay flat. Unset: the method's default.
  std::optional<double> threshold;
  int depth = 3;            // pov1, pov2: POV-Ray's +R<depth>, 1..9
  std::uint64_t seed = 0;   // jitter, random
  ReconstructionFilter filter;  // grid, jitter, random; the default box averages each pixel's own
};

// The settings a method may take besides its name, each an option of `hillray render`.
enum class AntialiasingOption : std::uint8_t {
  samples,
  threshold,
  depth,
  seed,
  filter,
  count  // not an option: the number of them
};

// What each option means to one method, as help text says it; empty: the option does not apply.
struct AntialiasingOptionMeanings {
  std::string_view samples = {}, threshold = {}, depth = {}, seed = {}, filter = {};
  std::string_view operator[](AntialiasingOption option) const;
};

// A method's row in the table.
struct AntialiasingMethodInfo {
  AntialiasingMethod method;
  std::string_view name;     // as --aa spells it
  std::string_view summary;  // a few words for --aa's help
  AntialiasingOptionMeanings options;
  double defaultThreshold;  // where the threshold applies (0 where it does not)
  // Samples per pixel where it supersamples (render statistics).
  int (*nominalSamplesPerPixel)(const AntialiasingSettings& settings);
  // Throws std::invalid_argument for settings the method cannot take.
  std::unique_ptr<Antialiaser> (*make)(const AntialiasingSettings& settings);

  bool uses(AntialiasingOption option) const { return !options[option].empty(); }
};

// Every method, in AntialiasingMethod order (the order help text lists them).
std::span<const AntialiasingMethodInfo> antialiasingMethods();
const AntialiasingMethodInfo& antialiasingMethod(AntialiasingMethod method);

// The method --aa calls `name`; throws std::invalid_argument naming the known methods otherwise.
AntialiasingMethod parseAntialiasingMethod(std::string_view name);

// The threshold the settings' method uses: the one given, or the method's default.
double thresholdOf(const AntialiasingSettings& settings);

// Samples per pixel the settings' method traces where it supersamples (for statistics): n x n
// for grid and jitter, n for random, R x R plus the centre for pov1, the (2^(R-1) + 1)^2 corners
// of its finest subdivision for pov2, and for adaptive the most one pixel can take (17 x 17).
int nominalSamplesPerPixel(const AntialiasingSettings& settings);

// Throws std::invalid_argument for settings the method cannot take, among them a filter other
// than the default box for a method the filter does not apply to.
std::unique_ptr<Antialiaser> makeAntialiaser(const AntialiasingSettings& settings);

}  // namespace hillray
