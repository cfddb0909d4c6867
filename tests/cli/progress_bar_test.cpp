// The progress bar: never wider than the terminal, with ETA and rate where they fit; one line
// every few seconds when not on a terminal.
#include "cli/progress_bar.hpp"

#include "tests/support/pseudo_terminal.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <optional>
#include <string>

namespace hillray::cli {
namespace {

Progress halfWay() {
  Progress progress;
  progress.done = 97;
  progress.total = 216;
  progress.seconds = 12.3;
  progress.rays = 15'000'000;
  return progress;
}

std::string drain(int fd) {
  std::string text;
  char buffer[4096];
  for (;;) {
    const ssize_t got = read(fd, buffer, sizeof buffer);
    if (got <= 0) break;
    text.append(buffer, static_cast<size_t>(got));
  }
  return text;
}

TEST(ProgressBarTest, TheLineNeverReachesTheLastColumn) {
  for (int columns = 1; columns <= 200; ++columns) {
    for (const int done : {0, 1, 97, 215, 216}) {
      Progress progress = halfWay();
      progress.done = done;
      const std::string line = progressLine("rendering", progress, columns);
      EXPECT_LE(static_cast<int>(line.size()), columns - 1) << columns << ": " << line;
      if (columns >= 6) {
        EXPECT_NE(line.find('%'), std::string::npos) << columns;
      }
      EXPECT_EQ(line.find('\n'), std::string::npos);
    }
  }
}

TEST(ProgressBarTest, AWideLineHasBarPercentElapsedEtaAndRate) {
  const std::string line = progressLine("rendering", halfWay(), 120);
  EXPECT_EQ(line.rfind("rendering [", 0), 0u) << line;
  EXPECT_NE(line.find("]  44% 12.3s"), std::string::npos) << line;
  // 12.3 s for 97 tiles: 119 more take 15.1 s.
  EXPECT_NE(line.find("ETA 15.1s"), std::string::npos) << line;
  EXPECT_NE(line.find("1.22M rays/s"), std::string::npos) << line;
}

TEST(ProgressBarTest, ANarrowLineDropsTheRateFirstAndKeepsTheBar) {
  const std::string line = progressLine("rendering", halfWay(), 40);
  EXPECT_EQ(line.find("rays/s"), std::string::npos) << line;
  EXPECT_NE(line.find('['), std::string::npos) << line;
  EXPECT_NE(line.find("44%"), std::string::npos) << line;
}

TEST(ProgressBarTest, TheEtaCountsOnlyTilesOfThisRun) {
  Progress progress = halfWay();
  progress.doneAtStart = 90;  // a continued render: 7 tiles in 12.3 s
  EXPECT_NE(progressLine("rendering", progress, 120).find("ETA 3m29s"), std::string::npos)
      << progressLine("rendering", progress, 120);
}

TEST(ProgressBarTest, NotOnATerminalALineEveryInterval) {
  int pipeEnds[2];
  ASSERT_EQ(pipe2(pipeEnds, O_NONBLOCK), 0);
  const auto start = std::chrono::steady_clock::now();
  {
    ProgressBar bar("rendering", ProgressBar::Options{pipeEnds[1], std::chrono::milliseconds(5000), 0});
    EXPECT_FALSE(bar.onTerminal());
    using std::chrono::milliseconds;
    bar.updateAt(start + milliseconds(100), 1, 100, 10);
    bar.updateAt(start + milliseconds(4000), 40, 100, 10);
    bar.updateAt(start + milliseconds(5100), 50, 100, 10);  // a line
    bar.updateAt(start + milliseconds(9000), 60, 100, 10);
    bar.updateAt(start + milliseconds(10300), 70, 100, 10);  // a line
  }
  close(pipeEnds[1]);
  const std::string text = drain(pipeEnds[0]);
  close(pipeEnds[0]);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(text.find('\033'), std::string::npos);
  EXPECT_NE(text.find("hillray: rendering 50% (50 of 100 tiles)"), std::string::npos) << text;
  EXPECT_NE(text.find("hillray: rendering 70% (70 of 100 tiles)"), std::string::npos) << text;
}

// TERM as the test says, restored after.
class TermVariable {
 public:
  explicit TermVariable(const char* value) {
    if (const char* old = std::getenv("TERM")) saved_ = old;
    if (value) {
      setenv("TERM", value, 1);
    } else {
      unsetenv("TERM");
    }
  }
  ~TermVariable() {
    if (saved_) {
      setenv("TERM", saved_->c_str(), 1);
    } else {
      unsetenv("TERM");
    }
  }

 private:
  std::optional<std::string> saved_;
};

TEST(ProgressBarTest, OnADumbTerminalSpacesOverwriteTheOldLine) {
  const TermVariable dumb("dumb");
  int master = -1, slave = -1;
  ASSERT_EQ(openpty(&master, &slave, nullptr, nullptr, nullptr), 0);
  fcntl(master, F_SETFL, O_NONBLOCK);
  const auto start = std::chrono::steady_clock::now();
  {
    ProgressBar bar("rendering", ProgressBar::Options{slave, std::chrono::milliseconds(5000), 0});
    bar.updateAt(start + std::chrono::seconds(1), 1, 10, 0);
    bar.setNote("x");
    bar.updateAt(start + std::chrono::seconds(2), 2, 10, 0);
  }
  const std::string text = drain(master);
  close(slave);
  close(master);
  EXPECT_EQ(text.find('\033'), std::string::npos) << text;
  EXPECT_NE(text.find("\r"), std::string::npos);
}

TEST(ProgressBarTest, OnA40ColumnTerminalOneLineRedrawnInPlace) {
  const TermVariable term("xterm-256color");
  int master = -1, slave = -1;
  winsize size{};
  size.ws_col = 40;
  size.ws_row = 10;
  ASSERT_EQ(openpty(&master, &slave, nullptr, nullptr, &size), 0);
  fcntl(master, F_SETFL, O_NONBLOCK);
  const auto start = std::chrono::steady_clock::now();
  {
    ProgressBar bar("rendering", ProgressBar::Options{slave, std::chrono::milliseconds(5000), 0});
    EXPECT_TRUE(bar.onTerminal());
    for (int done = 0; done <= 300; ++done) {
      bar.updateAt(start + std::chrono::milliseconds(done * 200), done, 300, 1000ull * done);
    }
  }
  const std::string text = drain(master);
  close(slave);
  close(master);
  // The only newline ends the bar; each redraw is carriage return, line, erase to the end.
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.find('\n'), text.size() - 1) << text;
  size_t redraws = 0;
  for (size_t start = text.find('\r'); start != std::string::npos; start = text.find('\r', start + 1)) {
    const size_t end = text.find("\033[K", start);
    if (end == std::string::npos) continue;
    EXPECT_LE(end - start - 1, 39u) << text.substr(start + 1, end - start - 1);
    ++redraws;
  }
  EXPECT_GE(redraws, 300u);
}

}  // namespace
}  // namespace hillray::cli
