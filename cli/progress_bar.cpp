#include "cli/progress_bar.hpp"

#include "platform/terminal.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace hillray::cli {
namespace {

constexpr int minimumBar = 8;   // fewer cells say nothing a percentage does not
constexpr int maximumBar = 40;  // more look like a wall
// A terminal's line is redrawn at most this often (tiles may finish thousands a second).
constexpr std::chrono::milliseconds redrawInterval{100};

template <typename... Args>
std::string format(const char* pattern, Args... args) {
  std::array<char, 64> buffer{};
  std::snprintf(buffer.data(), buffer.size(), pattern, args...);
  return buffer.data();
}

std::string duration(double seconds, bool spaced) {
  const char* space = spaced ? " " : "";
  if (seconds < 60.0) return format("%.1f%ss", seconds, space);
  const long whole = static_cast<long>(seconds);
  if (whole < 3600) return format("%ldm%02lds", whole / 60, whole % 60);
  return format("%ldh%02ldm", whole / 3600, whole / 60 % 60);
}

std::string rate(std::uint64_t rays, double seconds) {
  const double perSecond = rays / seconds;
  if (perSecond < 1e3) return format("%.0f rays/s", perSecond);
  if (perSecond < 1e6) return format("%.3gk rays/s", perSecond / 1e3);
  if (perSecond < 1e9) return format("%.3gM rays/s", perSecond / 1e6);
  return format("%.3gG rays/s", perSecond / 1e9);
}

int percent(const Progress& p) {
  if (p.total <= 0) return 100;
  return static_cast<int>(static_cast<long long>(p.done) * 100 / p.total);
}

std::string eta(const Progress& p, bool spaced) {
  const int doneNow = p.done - p.doneAtStart;
  if (doneNow <= 0 || p.done >= p.total || p.seconds <= 0.0) return {};
  return "ETA " + duration(p.seconds / doneNow * (p.total - p.done), spaced);
}

std::string rateText(const Progress& p) {
  if (p.rays == 0 || p.seconds <= 0.0) return {};
  return rate(p.rays, p.seconds);
}

}  // namespace

std::string progressLine(std::string_view label, const Progress& progress, int columns) {
  const int width = columns - 1;
  const std::string percentText = format("%3d%%", percent(progress));
  const std::string elapsed = duration(progress.seconds, false);
  const std::string remaining = progress.note.empty() ? eta(progress, false) : progress.note;
  const std::string rays = progress.note.empty() ? rateText(progress) : std::string();

  // From everything to the least, the first that fits.
  struct Parts {
    bool rate, elapsed, label, remaining, bar;
  };
  constexpr std::array<Parts, 6> levels{{{true, true, true, true, true},
                                         {false, true, true, true, true},
                                         {false, false, true, true, true},
                                         {false, false, false, true, true},
                                         {false, false, false, false, true},
                                         {false, false, false, false, false}}};
  for (const Parts& parts : levels) {
    std::string before = parts.label && !label.empty() ? std::string(label) + " " : std::string();
    std::string after = " " + percentText;
    if (parts.elapsed) after += " " + elapsed;
    if (parts.remaining && !remaining.empty()) after += " " + remaining;
    if (parts.rate && !rays.empty()) after += " " + rays;
    if (!parts.bar) {
      std::string line = percentText;
      if (parts.remaining && !remaining.empty()) line += " " + remaining;
      if (static_cast<int>(line.size()) <= width) return line;
      if (static_cast<int>(percentText.size()) <= width) return percentText;
      return {};
    }
    const int room = width - static_cast<int>(before.size() + after.size()) - 2;  // the brackets
    if (room < minimumBar) continue;
    const int cells = std::min(room, maximumBar);
    const int filled = progress.total > 0
                           ? static_cast<int>(static_cast<long long>(progress.done) * cells / progress.total)
                           : cells;
    std::string bar(static_cast<size_t>(std::clamp(filled, 0, cells)), '#');
    bar.resize(static_cast<size_t>(cells), '.');
    return before + "[" + bar + "]" + after;
  }
  return {};
}

std::string progressLogLine(std::string_view label, const Progress& progress) {
  std::string line = "hillray: " + std::string(label) + " " + std::to_string(percent(progress)) + "% (" +
                     std::to_string(progress.done) + " of " + std::to_string(progress.total) + " tiles), " +
                     duration(progress.seconds, true);
  const std::string remaining = progress.note.empty() ? eta(progress, true) : progress.note;
  if (!remaining.empty()) line += ", " + remaining;
  const std::string rays = rateText(progress);
  if (!rays.empty()) line += ", " + rays;
  return line + "\n";
}

ProgressBar::ProgressBar(std::string label, Options options)
    : label_(std::move(label)),
      options_(options),
      terminal_(platform::isTerminal(options.fd)),
      start_(std::chrono::steady_clock::now()) {
  progress_.doneAtStart = options.doneAtStart;
  progress_.done = options.doneAtStart;
  lastDraw_ = start_;
}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(int done, int total, std::uint64_t rays) {
  updateAt(std::chrono::steady_clock::now(), done, total, rays);
}

void ProgressBar::updateAt(std::chrono::steady_clock::time_point now, int done, int total, std::uint64_t rays) {
  if (finished_) return;
  progress_.done = done;
  progress_.total = total;
  progress_.rays = rays;
  progress_.seconds = std::chrono::duration<double>(now - start_).count();
  const auto sinceDraw = now - lastDraw_;
  if (terminal_) {
    if (drawn_ && done < total && sinceDraw < redrawInterval) return;
  } else if (sinceDraw < options_.logInterval) {
    return;
  }
  lastDraw_ = now;
  draw();
}

void ProgressBar::setNote(std::string note) {
  progress_.note = std::move(note);
  if (terminal_ && !finished_) draw();
}

void ProgressBar::redraw() {
  if (terminal_ && drawn_ && !finished_) draw();
}

void ProgressBar::draw() {
  if (terminal_) {
    const int columns = platform::terminalSizeOrDefault(options_.fd).columns;
    std::string line = progressLine(label_, progress_, columns);
    if (platform::dumbTerminal()) {
      // No "erase to the end of the line": spaces over what the last line left.
      const size_t length = line.size();
      line.resize(std::max(length, lastLength_), ' ');
      lastLength_ = length;
      platform::writeAll(options_.fd, "\r" + line);
    } else {
      platform::writeAll(options_.fd, "\r" + line + "\033[K");
    }
  } else {
    platform::writeAll(options_.fd, progressLogLine(label_, progress_));
  }
  drawn_ = true;
}

void ProgressBar::finish() {
  if (finished_) return;
  finished_ = true;
  if (terminal_ && drawn_) platform::writeAll(options_.fd, "\n");
}

}  // namespace hillray::cli
