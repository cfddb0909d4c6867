#pragma once
// `hillray accuracy SCENE -o DIR [--dial aa|depth|cutoff|thresholds|tessellation|all]`: what
// accuracy costs, dial by dial (dials.hpp). For each dial asked for (default aa) that the scene
// does not make moot, renders a converged reference, then the dial's settings, timing each
// (median of several runs) and measuring its error against the reference
// (image/image_error.hpp). The aa dial renders each antialiasing method at a range of
// settings; jitter is also swept with the tent, gaussian and mitchell reconstruction filters,
// whose rows are measured against a reference rendered with the same filter, and the
// best-setting picks leave them out. The tracer dials render with --aa and its options.
// Writes DIR/accuracy.csv, DIR/accuracy.md and (with gnuplot) DIR/accuracy.png (one plot per
// dial), and prints the best setting for a target error and for a time budget.
//
// The parts, in the order the data flows: dials.hpp and trials.hpp (what is measured),
// scene_variants.hpp (the scene as each setting renders it), measurement.hpp (rendering,
// timing, measuring, POV-Ray's rows), summary.hpp (the best settings, stdout), and the writers
// csv_writer.hpp, markdown_writer.hpp, gnuplot_writer.hpp.

#include "cli/accuracy/dials.hpp"
#include "cli/commands.hpp"

#include <filesystem>
#include <optional>
#include <vector>

namespace hillray::cli {

struct AccuracyOptions {
  SceneInput input;
  std::filesystem::path outputDirectory;  // -o DIR, created if missing
  ImageSize size{160, 120};
  int runs = 3;                // timing runs per setting; the median is reported
  int referenceSamples = 16;   // reference: samples per axis (16 x 16 per pixel)
  int threads = 0;
  double targetRmse = 1.0;     // in 8-bit steps: report the fastest setting within it
  std::optional<double> timeBudget;  // seconds: report the most accurate setting within it
  bool noPovray = false;       // --no-povray: leave out POV-Ray's +AM1/+AM2 rows
  std::vector<accuracy::Dial> dials{accuracy::Dial::aa};  // --dial, in the order given ("all": every dial)
  AntialiasingSettings antialiasing;  // --aa and its options: the tracer dials' antialiasing
  // --distributed: share the renders between MPI ranks even if no launcher is seen in the
  // environment (distributed_accuracy.hpp, docs/cluster.md).
  bool distributed = false;
};

int accuracyCommand(const AccuracyOptions& options);

}  // namespace hillray::cli
