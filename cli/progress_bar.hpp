#pragma once
// Progress of a render on stderr. On a terminal: one line redrawn in place (carriage return,
// erase to the end of the line), never longer than the terminal is wide, so it never wraps
// into stacked lines; its width is asked again at every redraw, so resizing the window is
// followed. Elsewhere (a log file, a pipe, a batch job): one line every few seconds.

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>
#include <unistd.h>

namespace hillray::cli {

struct Progress {
  int done = 0;         // tiles finished, with those finished before the clock started
  int total = 0;        // tiles to finish
  int doneAtStart = 0;  // tiles already finished when the clock started (a continued render)
  double seconds = 0.0;     // since the start
  std::uint64_t rays = 0;   // traced since the start
  std::string note;     // shown in place of the ETA and rate ("stopping")
};

// The bar as it is drawn: "LABEL [####......] 45% 12.3s ETA 15.0s 1.23M rays/s", at most
// `columns - 1` characters (a line that reaches the last column wraps in some terminals).
// Parts that do not fit are dropped in this order: the rate, the elapsed time, the label, the
// ETA, the bar; the percentage stays (empty if even that does not fit).
std::string progressLine(std::string_view label, const Progress& progress, int columns);

// The line written every few seconds when not on a terminal:
// "hillray: LABEL 45% (97 of 216 tiles), 12.3 s, ETA 15 s, 1.23M rays/s".
std::string progressLogLine(std::string_view label, const Progress& progress);

class ProgressBar {
 public:
  struct Options {
    int fd = STDERR_FILENO;
    std::chrono::milliseconds logInterval{5000};  // between lines when not on a terminal
    int doneAtStart = 0;                          // Progress::doneAtStart
  };

  explicit ProgressBar(std::string label) : ProgressBar(std::move(label), Options{}) {}
  ProgressBar(std::string label, Options options);
  ~ProgressBar();  // finish()

  void update(int done, int total, std::uint64_t rays = 0);
  // As update, at the time given (for tests).
  void updateAt(std::chrono::steady_clock::time_point now, int done, int total, std::uint64_t rays);
  // Shown in place of the ETA from now on; redraws at once.
  void setNote(std::string note);
  // Draws the line again as it was (after something else was written above it).
  void redraw();
  // Ends the bar's line on a terminal; nothing more is drawn after. Called again: nothing.
  void finish();

  bool onTerminal() const { return terminal_; }
  bool drawn() const { return drawn_; }

 private:
  void draw();

  std::string label_;
  Options options_;
  bool terminal_;
  bool drawn_ = false;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDraw_{};
  Progress progress_;
  size_t lastLength_ = 0;  // of the line drawn last, on a dumb terminal
};

}  // namespace hillray::cli
