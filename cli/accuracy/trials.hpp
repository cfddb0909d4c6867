#pragma once
// The trial catalogue of `hillray accuracy`'s antialiasing dial: which antialiasing methods are
// measured at which settings, the reference each is measured against, and POV-Ray's own runs;
// and what a trial of any dial renders with. Only lists: the measuring is measurement.hpp's,
// the other dials' sweeps are dials.hpp's.

#include "render/antialiasing/antialiasing.hpp"
#include "render/scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace hillray::cli::accuracy {

// What the tracer dials (dials.hpp) set for a trial; unset: the scene's own (and for the
// tessellation, the command's --teapot-tessellation).
struct TracerDials {
  std::optional<int> maxRecursionDepth = {};
  std::optional<double> weightCutoff = {};
  std::optional<double> thresholds = {};  // minReflectivity and minTransparency alike
  std::optional<int> teapotTessellation = {};
  bool operator==(const TracerDials&) const = default;
};

// `settings` with the dials' values in place of the scene's.
SceneSettings withDials(SceneSettings settings, const TracerDials& dials);

// One hillray render to time and measure: its method and setting as the tables show them
// ("jitter", "n=3 tent"; "depth", "5"), and the settings it renders with.
struct Trial {
  std::string method;
  std::string setting;
  AntialiasingSettings antialiasing;
  TracerDials tracer = {};
};

// One POV-Ray render: its method ("povray-am1"), setting ("a=0.3 r=3") and the options given
// to povray after the reference recipe's.
struct PovrayTrial {
  std::string method;
  std::string setting;
  std::vector<std::string> options;
};

// The reconstruction filters swept with jitter, at their default radii
// (render/antialiasing/reconstruction_filter.hpp); each has a reference of its own.
inline constexpr FilterKind kFilters[] = {FilterKind::tent, FilterKind::gaussian, FilterKind::mitchell};

// Every hillray trial, in the order of the tables: no antialiasing; grid, jitter and random;
// jitter with each filter; pov1 and pov2; adaptive.
std::vector<Trial> trials();

// The converged reference for rows with `filter`: jittered samples (so no trial's regular grid
// lines up with it), samplesPerAxis x samplesPerAxis per pixel, with a seed of its own,
// reconstructed with that filter.
Trial referenceTrial(int samplesPerAxis, const ReconstructionFilter& filter = {});

// POV-Ray's +AM1 and +AM2 at the settings of hillray's pov1 and pov2 trials.
std::vector<PovrayTrial> povrayTrials();

}  // namespace hillray::cli::accuracy
