#pragma once
// The measuring of `hillray accuracy`: renders each trial of the catalogue (trials.hpp),
// timing it (the median of several runs), and measures its error against the converged
// reference with its reconstruction filter (image/image_error.hpp); runs POV-Ray's own
// antialiasing when it is installed. The rows are written by the writers beside this.

#include "cli/accuracy/accuracy_command.hpp"
#include "cli/accuracy/trials.hpp"
#include "image/image_error.hpp"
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
};

struct Measurements {
  std::vector<Row> rows;  // in the catalogue's order, POV-Ray's last
  // Paragraphs for accuracy.md, in order: the rows skipped and why, how the filtered rows'
  // references and POV-Ray's rows were made (or why POV-Ray's were not).
  std::vector<std::string> notes;
  Trial reference;                // the box-filtered reference, which most rows share
  double referenceSeconds = 0;    // its render time
};

// Renders and measures every trial, printing progress on stderr. POV-Ray's scratch files go in
// a temporary directory under options.outputDirectory, removed before this returns. Throws if
// the box-filtered reference cannot be rendered; a trial that fails (or whose filter's
// reference does) is skipped with a note.
Measurements measure(const Scene& scene, const AccuracyOptions& options);

}  // namespace hillray::cli::accuracy
