// The terminal workflow as a user meets it: interrupting a render and continuing it to the
// same bytes, region and crop, pictures on a (pseudo-)terminal and the terminal restored after
// Ctrl-C, `hillray view`, and `hillray watch` following real edits of the scene's files.
#include "image/image_io.hpp"
#include "tests/cli/cli_test_support.hpp"
#include "tests/support/occurrences.hpp"
#include "tests/support/pseudo_terminal.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

namespace hillray {
namespace {

namespace fs = std::filesystem;
using cli_test::CliTest;
using testing_support::CommandResult;
using testing_support::escapeSequences;
using testing_support::readFile;
using testing_support::runOnTerminal;
using testing_support::TerminalRun;
using testing_support::TerminalRunOptions;

// Writes as an editor saving by rename does: a new file, renamed over the old one.
void saveByRename(const fs::path& path, const std::string& text) {
  const fs::path temporary = path.string() + ".swp";
  std::ofstream(temporary, std::ios::binary) << text;
  fs::rename(temporary, path);
}

bool waitFor(const std::function<bool()>& condition, std::chrono::seconds timeout = std::chrono::seconds(30)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return condition();
}

// 256 x 192: 48 tiles, slow enough per tile (16 samples a pixel) that a stop after a few
// tiles leaves most of them unrendered.
const char* const scene =
    "camera { eye 0 0 6 look 0 0 0 }\n"
    "light 4 5 6 1 1 1\n"
    "include \"colours.sdl\"\n"
    "push translate -1.5 0 0 cube pop\n"
    "ambient .2 .2 .2 diffuse .2 .3 .9 reflectivity .3\n"
    "push translate 1.5 0 0 sphere pop\n";
const char* const colours = "ambient .2 .05 .05 diffuse .9 .2 .1 specular .5 .5 .5 specularExponent 30\n";
const std::string size = " --width 256 --height 192";

// hillray() runs with stdin from /dev/null and stderr a file, not a terminal.
class TerminalWorkflowTest : public CliTest {
 protected:
  void SetUp() override {
    commandOptions_.stdinFromNull = true;
    write("scene.sdl", scene);
    write("colours.sdl", colours);
  }

  TerminalRun onTerminal(const std::vector<std::string>& arguments, TerminalRunOptions options = {}) {
    std::vector<std::string> argv{HILLRAY_BINARY};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    options.directory = directory_;
    options.environment.push_back("TERM=xterm-256color");
    options.environment.push_back("COLORTERM=truecolor");
    for (const char* name : {"KITTY_WINDOW_ID", "TERM_PROGRAM", "LC_TERMINAL", "TMUX"}) {
      options.environment.push_back(std::string(name) + "=");  // as if unset (empty says nothing)
    }
    return runOnTerminal(argv, options);
  }
};

// ---- interrupt and continue -------------------------------------------------------------

class InterruptAndContinueTest : public TerminalWorkflowTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(InterruptAndContinueTest, TheContinuedImageHasTheUninterruptedBytes) {
  const std::string options = size + " " + GetParam();
  const std::string extension = ".png";
  const CommandResult whole = hillray("render scene.sdl -o whole" + extension + options);
  ASSERT_EQ(whole.status, 0) << whole.err;

  const CommandResult stopped =
      hillray("render scene.sdl -o part" + extension + options + " --threads 1", "HILLRAY_TEST_INTERRUPT_AFTER_TILES=3");
  ASSERT_EQ(stopped.status, 130) << stopped.err;
  EXPECT_NE(stopped.err.find("interrupted: "), std::string::npos) << stopped.err;
  EXPECT_NE(stopped.err.find("--continue finishes the image"), std::string::npos) << stopped.err;
  ASSERT_TRUE(fs::exists(directory_ / ("part" + extension)));
  ASSERT_TRUE(fs::exists(directory_ / ("part" + extension + ".hillray-state")));
  const std::string partial = readFile(directory_ / ("part" + extension));
  EXPECT_NE(partial, readFile(directory_ / ("whole" + extension)));  // most tiles are still black

  // A continued render stopped again keeps the tiles of both runs (its state is written from
  // its frame of doubles, the first from the file's quantised samples).
  const CommandResult stoppedAgain = hillray("render scene.sdl -o part" + extension + options + " --threads 1 --continue",
                                             "HILLRAY_TEST_INTERRUPT_AFTER_TILES=3");
  ASSERT_EQ(stoppedAgain.status, 130) << stoppedAgain.err;
  EXPECT_NE(stoppedAgain.err.find("interrupted: 6 of "), std::string::npos) << stoppedAgain.err;

  // Another thread count changes nothing.
  const CommandResult continued =
      hillray("render scene.sdl -o part" + extension + options + " --threads 2 --continue");
  ASSERT_EQ(continued.status, 0) << continued.err;
  EXPECT_NE(continued.err.find("continuing part"), std::string::npos) << continued.err;
  EXPECT_EQ(readFile(directory_ / ("part" + extension)), readFile(directory_ / ("whole" + extension)));
  EXPECT_FALSE(fs::exists(directory_ / ("part" + extension + ".hillray-state")));
}

INSTANTIATE_TEST_SUITE_P(Options, InterruptAndContinueTest,
                         ::testing::Values("--aa grid --samples 4", "--aa pov1 --threshold 0.05",
                                           "--aa adaptive",
                                           "--aa jitter --samples 2 --filter gaussian:1.5 --alpha --bit-depth 16",
                                           "--aa grid --samples 4 --region 40:30:200:150 --crop",
                                           // A region's edges cut the first tiles finished (those
                                           // of row 1) through the cube's and the sphere's edges.
                                           "--aa grid --samples 4 --region 100:50:230:140",
                                           "--aa grid --samples 4 --region 100:50:230:140 --alpha",
                                           "--aa pov1 --threshold 0.05 --region 100:50:230:140 --alpha --bit-depth 16",
                                           "--aa grid --samples 4 --region 100:50:230:140 --crop --alpha"));

TEST_F(TerminalWorkflowTest, ContinueRefusesAChangedOptionOrFile) {
  const std::string options = size + " --aa grid";
  ASSERT_EQ(hillray("render scene.sdl -o out.png" + options + " --samples 4 --threads 1",
                    "HILLRAY_TEST_INTERRUPT_AFTER_TILES=2").status,
            130);
  const fs::path state = directory_ / "out.png.hillray-state";
  ASSERT_TRUE(fs::exists(state));

  const CommandResult otherOption = hillray("render scene.sdl -o out.png" + options + " --samples 3 --continue");
  EXPECT_EQ(otherOption.status, 1);
  EXPECT_NE(otherOption.err.find("cannot continue from 'out.png.hillray-state': the render options differ "
                                 "(--samples was 4, now 3)"),
            std::string::npos)
      << otherOption.err;
  EXPECT_NE(otherOption.err.find("render without --continue to start again"), std::string::npos);

  write("colours.sdl", "ambient .2 .05 .05 diffuse .1 .9 .1\n");
  const CommandResult edited = hillray("render scene.sdl -o out.png" + options + " --samples 4 --continue");
  EXPECT_EQ(edited.status, 1);
  EXPECT_NE(edited.err.find("colours.sdl' has changed since"), std::string::npos) << edited.err;
  EXPECT_TRUE(fs::exists(state));  // a refusal leaves the state for the right command line

  write("colours.sdl", colours);
  EXPECT_EQ(hillray("render scene.sdl -o out.png" + options + " --samples 4 --continue").status, 0);
}

TEST_F(TerminalWorkflowTest, ContinueWithoutAStateRendersTheWholeImage) {
  const CommandResult run = hillray("render scene.sdl -o out.png --width 40 --height 30 --continue");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("no out.png.hillray-state to continue from: rendering the whole image"), std::string::npos);
  EXPECT_TRUE(fs::exists(directory_ / "out.png"));
}

TEST_F(TerminalWorkflowTest, AFreshRenderRemovesAStaleState) {
  ASSERT_EQ(hillray("render scene.sdl -o out.png --aa grid --samples 4 --threads 1" + size,
                    "HILLRAY_TEST_INTERRUPT_AFTER_TILES=1").status,
            130);
  ASSERT_TRUE(fs::exists(directory_ / "out.png.hillray-state"));
  ASSERT_EQ(hillray("render scene.sdl -o out.png --width 40 --height 30").status, 0);
  EXPECT_FALSE(fs::exists(directory_ / "out.png.hillray-state"));
}

// ---- region and crop --------------------------------------------------------------------

TEST_F(TerminalWorkflowTest, ARegionIsAWindowOntoTheWholeRender) {
  const std::string options = " --width 96 --height 64 --aa pov1";
  ASSERT_EQ(hillray("render scene.sdl -o whole.png" + options).status, 0);
  const CommandResult region = hillray("render scene.sdl -o region.png" + options + " --region 20:10:70:50");
  ASSERT_EQ(region.status, 0) << region.err;
  ASSERT_EQ(hillray("render scene.sdl -o crop.png" + options + " --region 20:10:70:50 --crop").status, 0);
  ASSERT_EQ(hillray("render scene.sdl -o fraction.png" + options + " --region 0.25:0.25:0.75:1.0 --crop").status, 0);

  const Image8 whole = readImage8(directory_ / "whole.png");
  const Image8 inFrame = readImage8(directory_ / "region.png");
  const Image8 cropped = readImage8(directory_ / "crop.png");
  ASSERT_EQ(inFrame.width, 96);
  ASSERT_EQ(inFrame.height, 64);
  ASSERT_EQ(cropped.width, 50);
  ASSERT_EQ(cropped.height, 40);
  int differentInside = 0, litOutside = 0, cropDifferent = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 96; ++x) {
      const bool inside = x >= 20 && x < 70 && y >= 10 && y < 50;
      for (int c = 0; c < 3; ++c) {
        if (inside && inFrame.value(x, y, c) != whole.value(x, y, c)) ++differentInside;
        if (!inside && inFrame.value(x, y, c) != 0) ++litOutside;
        if (inside && cropped.value(x - 20, y - 10, c) != whole.value(x, y, c)) ++cropDifferent;
      }
    }
  }
  EXPECT_EQ(differentInside, 0);
  EXPECT_EQ(litOutside, 0);
  EXPECT_EQ(cropDifferent, 0);
  const Image8 fraction = readImage8(directory_ / "fraction.png");
  EXPECT_EQ(fraction.width, 48);
  EXPECT_EQ(fraction.height, 48);
  EXPECT_EQ(fraction.value(0, 0, 0), whole.value(24, 16, 0));
}

TEST_F(TerminalWorkflowTest, ARegionOutsideTheFrameOrACropWithoutOneIsRefused) {
  const CommandResult outside = hillray("render scene.sdl -o out.png --width 40 --height 30 --region 0:0:41:30");
  EXPECT_EQ(outside.status, 1);
  EXPECT_NE(outside.err.find("--region 0:0:41:30 reaches outside the 40x30 frame"), std::string::npos) << outside.err;
  EXPECT_FALSE(fs::exists(directory_ / "out.png"));
  const CommandResult malformed = hillray("render scene.sdl -o out.png --region 1:2:3");
  EXPECT_NE(malformed.status, 0);
  EXPECT_NE(malformed.err.find("x0:y0:x1:y1"), std::string::npos) << malformed.err;
  const CommandResult crop = hillray("render scene.sdl -o out.png --crop");
  EXPECT_NE(crop.status, 0);
  EXPECT_NE(crop.err.find("--region"), std::string::npos) << crop.err;
}

// ---- pictures and the terminal ----------------------------------------------------------

// The last escape sequence written shows the cursor again, after the colours are reset.
void expectTerminalRestored(const std::string& output) {
  const std::vector<std::string> sequences = escapeSequences(output);
  ASSERT_GE(sequences.size(), 2u);
  EXPECT_EQ(sequences.back(), "\033[?25h");
  EXPECT_EQ(sequences[sequences.size() - 2], "\033[0m");
  EXPECT_NE(std::find(sequences.begin(), sequences.end(), "\033[?25l"), sequences.end());  // was hidden
}

TEST_F(TerminalWorkflowTest, OnATerminalTheFinishedImageIsShownAndTheTerminalRestored) {
  TerminalRunOptions options;
  options.columns = 40;
  options.rows = 20;
  const TerminalRun run = onTerminal({"render", "scene.sdl", "-o", "out.png", "--width", "64", "--height", "48",
                                      "--preview", "symbols"},
                                     options);
  ASSERT_FALSE(run.timedOut);
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("\033[38;2;"), std::string::npos);  // coloured symbols
  EXPECT_NE(run.output.find("hillray: wrote out.png"), std::string::npos);
  expectTerminalRestored(run.output);
}

// A render that draws a picture keeps its frame of linear colour (the picture is made from
// it); off a terminal each tile is quantised into the file's samples as it finishes: the files
// are the same bytes (odd sizes whose last tiles are partial, alpha, 16 bits, PPM, a cropped
// region, several antialiasing methods, 1 and 3 threads).
TEST_F(TerminalWorkflowTest, TheFileOfQuantisedTilesHasTheBytesOfTheWholeFrames) {
  const std::vector<std::vector<std::string>> cases{
      {"--width", "67", "--height", "45", "--aa", "pov2", "--threads", "1"},
      {"--width", "67", "--height", "45", "--aa", "adaptive", "--alpha", "--threads", "3"},
      {"--width", "50", "--height", "33", "--aa", "jitter", "--samples", "2", "--filter", "gaussian:1.5",
       "--alpha", "--bit-depth", "16"},
      {"--width", "70", "--height", "41", "--aa", "pov1", "--region", "5:3:61:40", "--crop", "--alpha"},
      {"--width", "70", "--height", "41", "--aa", "none", "--region", "5:3:61:40", "--threads", "3"},
  };
  for (const char* extension : {".png", ".ppm"}) {
    for (const std::vector<std::string>& options : cases) {
      const bool alpha = std::find(options.begin(), options.end(), "--alpha") != options.end();
      if (alpha && std::string(extension) == ".ppm") continue;  // PPM holds no alpha
      std::vector<std::string> drawn{"render", "scene.sdl", "-o", std::string("drawn") + extension, "--preview",
                                     "symbols"};
      drawn.insert(drawn.end(), options.begin(), options.end());
      TerminalRunOptions terminal;
      terminal.columns = 40;
      terminal.rows = 20;
      const TerminalRun run = onTerminal(drawn, terminal);
      ASSERT_FALSE(run.timedOut);
      ASSERT_EQ(run.status, 0) << run.output;
      std::string command = std::string("render scene.sdl -o tiles") + extension;
      for (const std::string& option : options) command += " " + option;
      const CommandResult tiles = hillray(command);
      ASSERT_EQ(tiles.status, 0) << tiles.err;
      EXPECT_EQ(readFile(directory_ / (std::string("tiles") + extension)),
                readFile(directory_ / (std::string("drawn") + extension)))
          << command;
    }
  }
}

// A render that is to draw a picture opens libchafa before it starts: without the module it
// stops at once with the module's error, and leaves the terminal as it found it.
TEST_F(TerminalWorkflowTest, AMissingPictureModuleStopsTheRenderBeforeItStarts) {
  for (const char* preview : {"symbols", "live,symbols"}) {
    TerminalRunOptions options;
    const std::string missing = (directory_ / "no-such-module.so").string();
    options.environment.push_back("HILLRAY_CHAFA_MODULE=" + missing);
    const TerminalRun run = onTerminal({"render", "scene.sdl", "-o", "out.png", "--width", "64", "--height", "48",
                                        "--preview", preview},
                                       options);
    ASSERT_FALSE(run.timedOut) << preview;
    EXPECT_EQ(run.status, 1) << preview << run.output;
    EXPECT_NE(run.output.find("libchafa, which hillray uses to draw pictures in the terminal, is not available"),
              std::string::npos)
        << preview << run.output;
    EXPECT_NE(run.output.find(missing), std::string::npos) << preview << run.output;
    EXPECT_EQ(run.output.find("\033[?25l"), std::string::npos) << preview;  // the cursor never hidden
    EXPECT_EQ(run.output.find("hillray: wrote"), std::string::npos) << preview;
    EXPECT_FALSE(fs::exists(directory_ / "out.png")) << preview;
  }
}

TEST_F(TerminalWorkflowTest, AutoSpeaksWhatTheEnvironmentNamesAndNothingOffATerminal) {
  TerminalRunOptions options;
  options.environment.push_back("KITTY_WINDOW_ID=3");
  // The base environment empties KITTY_WINDOW_ID; this later entry wins.
  std::vector<std::string> argv{HILLRAY_BINARY, "render", "scene.sdl", "-o", "out.png", "--width", "64",
                                "--height", "48"};
  options.directory = directory_;
  options.environment.push_back("TERM=xterm-256color");
  const TerminalRun run = runOnTerminal(argv, options);
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("\033_Ga=T"), std::string::npos);
  expectTerminalRestored(run.output);

  const CommandResult plain = hillray("render scene.sdl -o out.png --width 64 --height 48", "KITTY_WINDOW_ID=3");
  EXPECT_EQ(plain.status, 0);
  EXPECT_EQ(plain.err.find('\033'), std::string::npos) << plain.err;
  const CommandResult asked = hillray("render scene.sdl -o out.png --width 64 --height 48 --preview kitty");
  EXPECT_EQ(asked.err.find('\033'), std::string::npos);  // escape sequences only ever go to a terminal
}

TEST_F(TerminalWorkflowTest, AutoAsksAnUnnamedTerminalAndDrawsSixelWhenItSaysSo) {
  for (const bool sixel : {true, false}) {
    TerminalRunOptions options;
    options.pixelWidth = 800;
    options.pixelHeight = 480;
    bool answered = false;
    options.onOutput = [&](pid_t, const std::string& output, int master) {
      if (!answered && output.find("\033[c") != std::string::npos) {
        const std::string reply = sixel ? "\033[?62;4;22c" : "\033[?62;22c";
        ASSERT_EQ(::write(master, reply.data(), reply.size()), static_cast<ssize_t>(reply.size()));
        answered = true;
      }
    };
    const TerminalRun run = onTerminal({"render", "scene.sdl", "-o", "out.png", "--width", "64", "--height", "48"}, options);
    EXPECT_TRUE(answered);
    EXPECT_EQ(run.status, 0) << run.output;
    EXPECT_EQ(run.output.find("\033P") != std::string::npos, sixel);
    EXPECT_EQ(run.output.find("\033[38;2;") != std::string::npos, !sixel);  // symbols otherwise
    // The reply was read, not echoed, and the modes the query changed are back.
    EXPECT_EQ(run.output.find("?62;"), std::string::npos);
    EXPECT_NE(run.finalModes.c_lflag & ICANON, 0u);
    EXPECT_NE(run.finalModes.c_lflag & ECHO, 0u);
    expectTerminalRestored(run.output);
  }
}

TEST_F(TerminalWorkflowTest, ALivePictureIsRedrawnAndCtrlCRestoresTheTerminal) {
  TerminalRunOptions options;
  options.columns = 40;
  options.rows = 20;
  options.environment.push_back("HILLRAY_TEST_INTERRUPT_AFTER_TILES=6");
  const TerminalRun run = onTerminal({"render", "scene.sdl", "-o", "out.png", "--width", "256", "--height", "192",
                                      "--threads", "1", "--aa", "grid", "--samples", "4", "--preview", "live,kitty"},
                                     options);
  ASSERT_FALSE(run.timedOut);
  EXPECT_EQ(run.status, 130) << run.output;
  size_t pictures = 0;
  for (size_t at = run.output.find("\033_Ga=T"); at != std::string::npos; at = run.output.find("\033_Ga=T", at + 1)) {
    ++pictures;
  }
  EXPECT_GE(pictures, 2u);  // the first tile's, and the last one at the stop
  EXPECT_NE(run.output.find("\033_Ga=d"), std::string::npos);  // each redraw replaces the one before
  EXPECT_NE(run.output.find("interrupted: "), std::string::npos);
  expectTerminalRestored(run.output);
  EXPECT_TRUE(fs::exists(directory_ / "out.png.hillray-state"));
}

TEST_F(TerminalWorkflowTest, ARealCtrlCStopsTheRenderAndRestoresTheTerminal) {
  TerminalRunOptions options;
  options.columns = 40;
  options.rows = 20;
  bool sent = false;
  options.onOutput = [&](pid_t child, const std::string& output, int) {
    if (!sent && output.find("% ") != std::string::npos) {  // the bar is up: tiles are being rendered
      kill(child, SIGINT);
      sent = true;
    }
  };
  const TerminalRun run = onTerminal({"render", "scene.sdl", "-o", "out.png", "--width", "320", "--height", "240",
                                      "--threads", "1", "--aa", "grid", "--samples", "5", "--preview", "live,symbols"},
                                     options);
  ASSERT_TRUE(sent);
  ASSERT_FALSE(run.timedOut);
  EXPECT_EQ(run.status, 130) << run.output;
  expectTerminalRestored(run.output);
  // The bar, drawn over and over, never outgrew the 40 columns.
  for (size_t start = run.output.find('\r'); start != std::string::npos; start = run.output.find('\r', start + 1)) {
    const size_t end = run.output.find("\033[K", start);
    const size_t next = run.output.find_first_of("\r\n", start + 1);
    if (end == std::string::npos || end > next) continue;
    EXPECT_LE(end - start - 1, 39u) << run.output.substr(start + 1, end - start - 1);
  }
}

TEST_F(TerminalWorkflowTest, ViewShowsImageFilesOnATerminalOrIntoAPipe) {
  ASSERT_EQ(hillray("render scene.sdl -o a.png --width 64 --height 48").status, 0);
  ASSERT_EQ(hillray("render scene.sdl -o b.ppm --width 32 --height 24").status, 0);
  write("broken.png", "not an image");
  const CommandResult piped = hillray("view a.png broken.png b.ppm");
  EXPECT_EQ(piped.status, 1);  // one could not be read; the others are shown
  EXPECT_NE(piped.out.find("a.png (64x48)\n"), std::string::npos) << piped.out;
  EXPECT_NE(piped.out.find("b.ppm (32x24)\n"), std::string::npos);
  EXPECT_NE(piped.out.find("\033[0m"), std::string::npos);  // symbols, into a pipe
  EXPECT_NE(piped.err.find("broken.png"), std::string::npos) << piped.err;

  TerminalRunOptions options;
  options.pixelWidth = 800;
  options.pixelHeight = 480;
  const TerminalRun sixel = onTerminal({"view", "a.png", "--preview", "sixel"}, options);
  EXPECT_EQ(sixel.status, 0) << sixel.output;
  EXPECT_NE(sixel.output.find("\033P"), std::string::npos);
  EXPECT_NE(sixel.output.find("a.png (64x48)"), std::string::npos);
}

// ---- watch ------------------------------------------------------------------------------

// hillray watch in the background, stderr into a file.
class WatchProcess {
 public:
  WatchProcess(const fs::path& directory, const std::vector<std::string>& arguments)
      : log_(directory / "watch.log") {
    std::vector<std::string> copies{HILLRAY_BINARY, "watch"};
    copies.insert(copies.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& argument : copies) argv.push_back(argument.data());
    argv.push_back(nullptr);
    const std::string directoryText = directory.string();
    const std::string logText = log_.string();
    pid_ = fork();
    if (pid_ == 0) {
      const int log = open(logText.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int null = open("/dev/null", O_RDWR);
      if (log < 0 || null < 0 || chdir(directoryText.c_str()) != 0) _exit(126);
      dup2(null, STDIN_FILENO);
      dup2(null, STDOUT_FILENO);
      dup2(log, STDERR_FILENO);
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
  ~WatchProcess() {
    if (pid_ > 0 && !ended_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  std::string log() const { return readFile(log_); }
  int count(const std::string& text) const { return testing_support::occurrences(log(), text); }

  // Ctrl-C; the exit status.
  int interrupt() {
    kill(pid_, SIGINT);
    int raw = 0;
    waitpid(pid_, &raw, 0);
    ended_ = true;
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }

 private:
  fs::path log_;
  pid_t pid_ = -1;
  bool ended_ = false;
};

TEST_F(TerminalWorkflowTest, WatchRendersAgainWhenTheSceneOrAnIncludeIsSavedAndKeepsTheLastGoodImage) {
  const fs::path out = directory_ / "out.png";
  WatchProcess watch(directory_, {"scene.sdl", "-o", "out.png", "--width", "48", "--height", "32"});
  ASSERT_TRUE(waitFor([&] { return watch.count("hillray: watching 2 files") >= 1; })) << watch.log();
  const std::string first = readFile(out);
  ASSERT_FALSE(first.empty());

  // The scene, saved by rename as editors do.
  std::string moved = scene;
  moved.replace(moved.find("translate -1.5 0 0 cube"), 23, "translate -1.0 .5 0 cube");
  saveByRename(directory_ / "scene.sdl", moved);
  ASSERT_TRUE(waitFor([&] { return watch.count("hillray: wrote out.png") >= 2; })) << watch.log();
  const std::string second = readFile(out);
  EXPECT_NE(second, first);

  // The included file, written in place.
  write("colours.sdl", "ambient .05 .2 .05 diffuse .1 .9 .2\n");
  ASSERT_TRUE(waitFor([&] { return watch.count("hillray: wrote out.png") >= 3; })) << watch.log();
  const std::string third = readFile(out);
  EXPECT_NE(third, second);

  // An error: the diagnostic, and the last good image stays.
  write("colours.sdl", "ambient .05 .2\n");
  ASSERT_TRUE(waitFor([&] { return watch.count("is left as it was") >= 1; })) << watch.log();
  EXPECT_NE(watch.log().find("colours.sdl:1:"), std::string::npos) << watch.log();
  EXPECT_EQ(readFile(out), third);

  // Fixed: rendered again.
  write("colours.sdl", colours);
  ASSERT_TRUE(waitFor([&] { return watch.count("hillray: wrote out.png") >= 4; })) << watch.log();

  EXPECT_EQ(watch.interrupt(), 0);
  EXPECT_NE(watch.log().find("hillray: watch ended"), std::string::npos);
}

TEST_F(TerminalWorkflowTest, WatchSeesAMissingIncludeAppear) {
  write("scene.sdl", "include \"later.sdl\"\nlight 4 5 6 1 1 1\nsphere\n");
  WatchProcess watch(directory_, {"scene.sdl", "-o", "out.png", "--width", "32", "--height", "24"});
  ASSERT_TRUE(waitFor([&] { return watch.count("is left as it was") >= 1; })) << watch.log();
  EXPECT_NE(watch.log().find("`later.sdl` not found"), std::string::npos) << watch.log();
  EXPECT_FALSE(fs::exists(directory_ / "out.png"));
  // The scene is not saved again: the file appearing where it was looked for is enough.
  saveByRename(directory_ / "later.sdl", "diffuse 1 0 0\n");
  ASSERT_TRUE(waitFor([&] { return watch.count("hillray: wrote out.png") >= 1; })) << watch.log();
  const std::string red = readFile(directory_ / "out.png");
  write("later.sdl", "diffuse 0 1 0\n");
  ASSERT_TRUE(waitFor([&] { return watch.count("hillray: wrote out.png") >= 2; })) << watch.log();
  EXPECT_NE(readFile(directory_ / "out.png"), red);
  EXPECT_EQ(watch.interrupt(), 0);
}

TEST_F(TerminalWorkflowTest, WatchOnATerminalShowsPreviewAndImageAndRestoresTheTerminalOnCtrlC) {
  TerminalRunOptions options;
  options.columns = 60;
  options.rows = 20;
  bool sent = false;
  options.onOutput = [&](pid_t child, const std::string& output, int) {
    if (!sent && output.find("(Ctrl-C to quit)\r\n") != std::string::npos &&
        output.find("hillray: watching") != std::string::npos) {
      kill(child, SIGINT);
      sent = true;
    }
  };
  const TerminalRun run =
      onTerminal({"watch", "scene.sdl", "-o", "out.png", "--width", "64", "--height", "48", "--preview", "symbols"},
                 options);
  ASSERT_TRUE(sent) << run.output;
  ASSERT_FALSE(run.timedOut);
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("hillray watch: scene.sdl -> out.png"), std::string::npos);
  EXPECT_NE(run.output.find("\033[38;2;"), std::string::npos);
  expectTerminalRestored(run.output);
  EXPECT_TRUE(fs::exists(directory_ / "out.png"));
}

TEST_F(TerminalWorkflowTest, WatchTakesEveryOptionOfRenderButContinue) {
  const CommandResult render = hillray("render --help");
  const CommandResult watch = hillray("watch --help");
  ASSERT_EQ(render.status, 0);
  ASSERT_EQ(watch.status, 0);
  std::istringstream lines(render.out);
  std::string line;
  int checked = 0;
  while (std::getline(lines, line)) {
    const size_t dashes = line.find("--");
    if (dashes == std::string::npos || line.find_first_not_of(' ') != line.find('-')) continue;
    const std::string flag = line.substr(dashes, line.find_first_of(" ,", dashes) - dashes);
    // One image at a time: watch has no --continue, and no --frames (-D clock=T shows a frame).
    // --target-rmse, --time-budget and --verify choose a render's settings by a pilot
    // (docs/accuracy.md): one render, not watch's render on every change. --distributed: a
    // render shared between MPI ranks is a batch job (docs/cluster.md).
    if (flag == "--continue" || flag == "--frames" || flag == "--help" || flag == "--target-rmse" ||
        flag == "--time-budget" || flag == "--verify" || flag == "--distributed") {
      continue;
    }
    EXPECT_NE(watch.out.find(flag), std::string::npos) << flag << " is an option of render but not of watch";
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

}  // namespace
}  // namespace hillray
