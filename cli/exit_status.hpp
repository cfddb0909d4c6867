#pragma once
// The exit status of `hillray`, whatever the command (README.md, "Exit status"):
//   0  success
//   1  an error in the scene or its files, or a failure while rendering or writing (the
//      message says which); no output file is written
//   2  a usage error: an unknown option, a missing or malformed value, options that do not
//      apply to the chosen antialiasing method or output format
//   3  `compare --min-match P`: the images agree in fewer than P % of their values
//   130  stopped by Ctrl-C (128 + SIGINT): `render` keeps the finished tiles for --continue
// The table exitStatusMeanings says it in words, for the man page (man_page.hpp).

#include <stdexcept>

namespace hillray::cli {

enum ExitStatus : int {
  exitSuccess = 0,
  exitSceneError = 1,
  exitUsageError = 2,
  exitBelowMinMatch = 3,
  exitInterrupted = 130,  // 128 + SIGINT, what a shell reports for a process Ctrl-C ended
};

struct ExitStatusMeaning {
  ExitStatus status;
  const char* meaning;
};

inline constexpr ExitStatusMeaning exitStatusMeanings[] = {
    {exitSuccess, "success"},
    {exitSceneError,
     "an error in the scene or its files (reported as FILE:LINE:COLUMN with the line and a caret), "
     "or a failure while rendering or writing; no output file is written"},
    {exitUsageError,
     "a usage error: an unknown option, a missing or malformed value, an option that does not "
     "apply to the chosen antialiasing method or output format"},
    {exitBelowMinMatch, "compare --min-match P: fewer than P % of the channel values are equal"},
    {exitInterrupted,
     "stopped by Ctrl-C (128 + SIGINT): render writes the finished tiles to OUT and "
     "OUT.hillray-state, and the same command with --continue finishes the image; view stops "
     "between pictures (watch ends with 0)"},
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
