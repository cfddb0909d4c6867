#include "cli/progress_bar.hpp"

#include <unistd.h>

#include <cstdio>

namespace hillray::cli {
namespace {

constexpr int barWidth = 40;

}  // namespace

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)),
      enabled_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::fputc('\n', stderr);
}

void ProgressBar::update(int done, int total) {
  if (!enabled_ || total <= 0) return;
  const double fraction = static_cast<double>(done) / total;
  const int filled = static_cast<int>(fraction * barWidth);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string bar(static_cast<size_t>(filled), '#');
  bar.resize(barWidth, '.');
  std::fprintf(stderr, "\r%s [%s] %3d%%  %.1fs", label_.c_str(), bar.c_str(),
               static_cast<int>(fraction * 100.0), seconds);
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace hillray::cli
