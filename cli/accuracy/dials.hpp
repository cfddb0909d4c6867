#pragma once
// The dials of `hillray accuracy --dial`: the settings that trade error for time. A closed list
// (Dial), one row each in the table of dials.cpp, which holds everything the command knows of a
// dial: its name as --dial spells it, its sweep of settings (coarse to fine), the converged
// reference each setting is measured against, when a scene makes it moot (and why), and the
// render options that give a setting. A missing row, or one out of order, is a build error.
//
//   aa            antialiasing: the catalogue of trials.hpp against a jitter n x n reference
//   depth         maxRecursionDepth (render --max-depth), against depth 64
//   cutoff        the ray weight cut-off (Hill's fixed 1/255), against 0
//   thresholds    minReflectivity and minTransparency together, against 0
//   tessellation  the teapot's quads per patch side (--teapot-tessellation), against 64
//
// Each tracer dial is turned alone: the other dials keep the scene's values and the
// antialiasing is the command's (DialContext), the same for the sweep and its reference, so a
// row's error is that dial's alone.

#include "cli/accuracy/trials.hpp"
#include "render/scene.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hillray::cli::accuracy {

enum class Dial : std::uint8_t {
  aa,
  depth,
  cutoff,
  thresholds,
  tessellation,
  count  // not a dial: the number of them
};

// What the sweeps and references are made from.
struct DialContext {
  AntialiasingSettings antialiasing;  // the tracer dials' (all their rows and their reference)
  int referenceSamples = 16;          // the aa reference: jitter n x n
};

struct DialInfo {
  Dial dial;
  std::string_view name;     // as --dial spells it
  std::string_view summary;  // what it turns, a few words
  // The aa dial's error, and the extra rays it spends, lie along edges: a share of the pixels
  // that shrinks as the resolution grows (render --target-rmse scales them; the tracer dials'
  // errors are spread over areas and are taken as they are).
  bool alongEdges;
  // Its settings, coarse to fine (the error falls down the list, not necessarily strictly).
  std::vector<Trial> (*sweep)(const DialContext& context);
  // What render --target-rmse chooses from: the sweep, or a part of it worth choosing.
  std::vector<Trial> (*pilotSweep)(const DialContext& context);
  // The converged reference `row` is measured against.
  Trial (*reference)(const DialContext& context, const Trial& row);
  // Why the scene makes the dial do nothing at every setting of its sweep; "" when it does
  // something. Decided from the scene's materials and shapes (the live-effect analysis).
  std::string (*mootReason)(const Scene& scene);
  // How a user gets the setting: render options ("--max-depth 5"), or what to write instead.
  std::string (*howToSet)(const Trial& setting);
};

// Every dial, in Dial order.
std::span<const DialInfo> dials();
const DialInfo& dialInfo(Dial dial);
// The dial --dial names; nothing for an unknown name.
std::optional<Dial> parseDial(std::string_view name);
// "aa, depth, cutoff, thresholds or tessellation".
std::string dialNames();

}  // namespace hillray::cli::accuracy
