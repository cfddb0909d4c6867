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

// How measure() has its hillray renders made: here, one after another (LocalTrialRenders), or
// by the ranks of an MPI job (distributed_accuracy.hpp), which first runs measure() with a
// recorder to learn every render it will ask for.
class TrialRenders {
 public:
  virtual ~TrialRenders() = default;
  // The scene with `tracer` (SceneVariants::with) rendered `runs` times with `settings`
  // (renderTimed); `label` names it in progress lines ("reference jitter n=16", "grid n=3").
  // Throws what the render throws.
  virtual Measured render(const std::string& label, const TracerDials& tracer, const RenderSettings& settings,
                          int runs) = 0;
  // A line of progress that is not a render ("dial depth skipped: ..."), for stderr.
  virtual void progress(const std::string& line) = 0;
  // Whether POV-Ray's rows are run (not while recording).
  virtual bool runsPovray() const { return true; }
};

// Renders each trial here when asked, printing "hillray: accuracy: LABEL" on stderr first.
class LocalTrialRenders : public TrialRenders {
 public:
  explicit LocalTrialRenders(SceneVariants& scenes) : scenes_(scenes) {}
  Measured render(const std::string& label, const TracerDials& tracer, const RenderSettings& settings,
                  int runs) override;
  void progress(const std::string& line) override;

 private:
  SceneVariants& scenes_;
};

// Renders and measures every setting of every dial asked for, printing progress on stderr.
// POV-Ray's scratch files go in a temporary directory under options.outputDirectory, removed
// before this returns. Throws if the aa dial's box-filtered reference cannot be rendered; a
// trial that fails (or whose reference does) is skipped with a note.
Measurements measure(SceneVariants& scenes, const AccuracyOptions& options);
// The same, with the hillray renders made by `renders` (the order of the rows, notes and
// errors is the same whoever renders).
Measurements measure(SceneVariants& scenes, const AccuracyOptions& options, TrialRenders& renders);

}  // namespace hillray::cli::accuracy
