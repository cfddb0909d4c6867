#pragma once
// The exit status of `hillray`, whatever the command (README.md, "Exit status"):
//   0  success
//   1  an error in the scene or its files, or a failure while rendering or writing (the
//      message says which); no output file is written
//   2  a usage error: an unknown option, a missing or malformed value, options that do not
//      apply to the chosen antialiasing method or output format
//   3  `compare --min-match P`: the images agree in fewer than P % of their values

#include <stdexcept>

namespace hillray::cli {

enum ExitStatus : int {
  exitSuccess = 0,
  exitSceneError = 1,
  exitUsageError = 2,
  exitBelowMinMatch = 3,
};

// A problem with the command line itself: reported as "hillray: error: ..." with exit status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown once diagnostics have been printed (warnings made errors by --warnings-as-errors):
// the command ends with exit status 1 and nothing more is printed.
class AlreadyReported : public std::exception {
 public:
  const char* what() const noexcept override { return "errors were reported"; }
};

}  // namespace hillray::cli
