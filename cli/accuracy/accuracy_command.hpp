#pragma once
// `hillray accuracy SCENE -o DIR`: what antialiasing accuracy costs. Renders a converged
// reference, then each antialiasing method at a range of settings, timing each (median of
// several runs) and measuring its error against the reference (image/image_error.hpp).
// jitter is also swept with the tent, gaussian and mitchell reconstruction filters; those rows
// are measured against a reference rendered with the same filter, and the best-setting picks
// leave them out.
// Writes DIR/accuracy.csv, DIR/accuracy.md and (with gnuplot) DIR/accuracy.png, and prints
// the best setting for a target error and for a time budget.
//
// The parts, in the order the data flows: trials.hpp (the catalogue: what is measured),
// measurement.hpp (rendering, timing, measuring, POV-Ray's rows), summary.hpp (the best
// settings, stdout), and the writers csv_writer.hpp, markdown_writer.hpp, gnuplot_writer.hpp.

#include "cli/commands.hpp"

#include <filesystem>
#include <optional>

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
};

int accuracyCommand(const AccuracyOptions& options);

}  // namespace hillray::cli
