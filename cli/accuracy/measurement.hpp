#pragma once
// The measuring of `hillray accuracy`: for each dial asked for (dials.hpp) that the scene does
// not make moot, renders each setting of its sweep, timing it (the median of several runs), and
// measures its error against the dial's converged reference (for the aa dial, the reference
// with the row's reconstruction filter) (image/image_error.hpp); for the aa dial, runs POV-Ray's
// own antialiasing when it is installed. The rows are written by the writers beside this.

#include "cli/accuracy/accuracy_command.hpp"
#include "cli/accuracy/dials.hpp"
#include "cli/accuracy/scene_variants.hpp"
#include "cli/accuracy/trials.hpp"
#include "image/error_map.hpp"
#include "image/image_error.hpp"
#include "render/renderer.hpp"
#include "render/scene.hpp"

#include <string>
#include <vector>

namespace hillray::cli::accuracy {

// One measured trial: a row of the tables.
struct Row {
  std::string method;
  std::string setting;
  // The reconstruction filter, and so the reference the row is measured against.
  std::string filter = "box";
  double samplesPerPixel = 0;  // primary rays over pixels; 0: not known (POV-Ray's rows)
  double seconds = 0;          // the median of the timing runs
  ImageError error;
  std::string dial = "aa";     // the dial the row turns (dials.hpp's name)
  Image8 errorMap = {};        // where its error lies (image/error_map.hpp); empty: none made
};

// A dial asked for: measured, or skipped as moot.
struct DialResult {
  Dial dial = Dial::aa;
  std::string mootReason;       // why it was skipped; "" when measured
  Trial reference;              // its converged reference (aa: the box-filtered one)
  double referenceSeconds = 0;  // its render time
};

struct Measurements {
  std::vector<Row> rows;  // dial by dial, each in its sweep's order (aa: POV-Ray's last)
  std::vector<DialResult> dials;  // in the order asked for
  // Paragraphs for accuracy.md, in order: the dials skipped and why, the rows skipped and why,
  // how the filtered rows' references and POV-Ray's rows were made (or why POV-Ray's were not).
  std::vector<std::string> notes;
};

// A render: its image (the first run's), its time (the median of the runs: wall clock, and the
// process's CPU time, all threads, which a loaded machine disturbs less) and its primary rays
// per pixel.
struct Measured {
  Image image;
  double seconds = 0;
  double cpuSeconds = 0;
  double samplesPerPixel = 0;
};
Measured renderTimed(const Scene& scene, RenderSettings settings, int runs);

// Renders and measures every setting of every dial asked for, printing progress on stderr.
// POV-Ray's scratch files go in a temporary directory under options.outputDirectory, removed
// before this returns. Throws if the aa dial's box-filtered reference cannot be rendered; a
// trial that fails (or whose reference does) is skipped with a note.
Measurements measure(SceneVariants& scenes, const AccuracyOptions& options);

}  // namespace hillray::cli::accuracy
