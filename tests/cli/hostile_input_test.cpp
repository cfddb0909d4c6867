// Hostile command lines (issue 16): sizes and thresholds refused before any work, and `-o`
// onto what is not a plain file: a symbolic link (followed, never replaced), a device (written
// through), a FIFO nobody reads (an error, not a wait), a directory (an error).

#include "tests/cli/cli_test_support.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace hillray::cli_test {
namespace {

// Each run stopped after a minute: a wait where an error is due fails, never hangs.
class HostileInput : public CliTest {
 protected:
  void SetUp() override {
    commandOptions_.timeoutSeconds = 60;
    write("scene.sdl", "camera { eye 0 0 6 look 0 0 0 }\nlight 4 5 6 1 1 1\nsphere\n");
  }

  // Whether the test directory holds anything but what the test made (a temporary file).
  std::string leftOver() const {
    std::string names;
    for (const auto& entry : fs::directory_iterator(directory_)) {
      if (entry.path().filename().string().find(".tmp-") != std::string::npos) names += entry.path().filename().string() + " ";
    }
    return names;
  }
};

TEST_F(HostileInput, AnImageTooLargeIsRefusedBeforeAnyPixelIsMade) {
  const CommandResult run = hillray("render scene.sdl -o out.png --width 65536 --height 65536");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("--width, --height: 65536x65536 is 4294967296 pixels; hillray makes images of at most "
                         "67108864 pixels (8192x8192)"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(directory_ / "out.png"));
  // The same status as a width out of range.
  EXPECT_EQ(hillray("render scene.sdl -o out.png --width 0").status, run.status);
  EXPECT_NE(hillray("export-pov scene.sdl -o out.pov --width 16384 --height 8192").status, 0);
  EXPECT_EQ(hillray("export-pov scene.sdl -o out.pov --width 8192 --height 8192").status, 0);
}

TEST_F(HostileInput, ANanThresholdIsRefusedForEveryMethod) {
  for (const char* method : {"none", "grid", "jitter", "random", "pov1", "pov2", "adaptive"}) {
    for (const char* value : {"nan", "NaN", "-nan", "inf"}) {
      const CommandResult run =
          hillray(std::string("render scene.sdl -o out.png --width 4 --height 3 --aa ") + method + " --threshold " + value);
      EXPECT_NE(run.status, 0) << method << " " << value;
      EXPECT_NE(run.err.find("--threshold"), std::string::npos) << method << " " << value << ": " << run.err;
      EXPECT_FALSE(fs::exists(directory_ / "out.png")) << method << " " << value;
    }
  }
}

TEST_F(HostileInput, OutputThroughASymbolicLinkWritesItsTargetAndKeepsTheLink) {
  fs::create_directory(directory_ / "real");
  std::ofstream(directory_ / "real" / "old.pov") << "old";
  fs::create_symlink("real/old.pov", directory_ / "link.pov");
  fs::create_symlink("link.pov", directory_ / "link2.pov");  // a link to a link
  fs::create_symlink("real/new.pov", directory_ / "dangling.pov");
  for (const char* name : {"link.pov", "link2.pov", "dangling.pov"}) {
    const CommandResult run = hillray(std::string("export-pov scene.sdl -o ") + name);
    EXPECT_EQ(run.status, 0) << name << ": " << run.err;
    EXPECT_TRUE(fs::is_symlink(directory_ / name)) << name;
  }
  EXPECT_NE(readFile(directory_ / "real" / "old.pov").find("sphere"), std::string::npos);
  EXPECT_NE(readFile(directory_ / "real" / "new.pov").find("sphere"), std::string::npos);
  EXPECT_EQ(fs::read_symlink(directory_ / "link.pov"), "real/old.pov");
  // The picture writer too.
  fs::create_symlink("real/picture.png", directory_ / "picture.png");
  EXPECT_EQ(hillray("render scene.sdl -o picture.png --width 4 --height 3").status, 0);
  EXPECT_TRUE(fs::is_symlink(directory_ / "picture.png"));
  EXPECT_TRUE(fs::is_regular_file(directory_ / "real" / "picture.png"));
  EXPECT_EQ(leftOver(), "");
  EXPECT_EQ(leftOver(), "");
}

TEST_F(HostileInput, ADeviceIsWrittenThroughNeverReplaced) {
  const CommandResult toNull = hillray("export-pov scene.sdl -o /dev/null");
  EXPECT_EQ(toNull.status, 0) << toNull.err;
  EXPECT_EQ(hillray("render scene.sdl -o /dev/null --width 4 --height 3").status, 2)  // no extension
      << "an image format needs the name's extension";
  struct stat null {};
  ASSERT_EQ(::stat("/dev/null", &null), 0);
  EXPECT_TRUE(S_ISCHR(null.st_mode));
  if (fs::exists("/dev/full")) {
    // Every write to /dev/full fails: the error says so, and /dev/full stays a device.
    const CommandResult toFull = hillray("export-pov scene.sdl -o /dev/full");
    EXPECT_EQ(toFull.status, 1);
    EXPECT_NE(toFull.err.find("cannot write '/dev/full': cannot write it: No space left on device"), std::string::npos)
        << toFull.err;
    struct stat full {};
    ASSERT_EQ(::stat("/dev/full", &full), 0);
    EXPECT_TRUE(S_ISCHR(full.st_mode));
  }
  // A pipe as the standard output, named through /dev/stdout.
  const CommandResult piped = testing_support::runCommand(
      testing_support::hillrayCommand() + "export-pov scene.sdl -o /dev/stdout | grep -c sphere", testing_support::CommandOptions(directory_));
  ASSERT_EQ(piped.status, 0);
  EXPECT_NE(piped.out, "0\n");
}

TEST_F(HostileInput, AFifoNobodyReadsIsAnErrorNotAWait) {
  ASSERT_EQ(::mkfifo((directory_ / "fifo.pov").c_str(), 0600), 0);
  const CommandResult run = hillray("export-pov scene.sdl -o fifo.pov");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("cannot write 'fifo.pov': no process is reading the FIFO or socket"), std::string::npos)
      << run.err;
  EXPECT_TRUE(fs::is_fifo(directory_ / "fifo.pov"));
  EXPECT_EQ(leftOver(), "");
}

TEST_F(HostileInput, ADirectoryIsAnError) {
  fs::create_directory(directory_ / "out.pov");
  const CommandResult run = hillray("export-pov scene.sdl -o out.pov");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("cannot write 'out.pov': it is a directory"), std::string::npos) << run.err;
  EXPECT_TRUE(fs::is_directory(directory_ / "out.pov"));
}

}  // namespace
}  // namespace hillray::cli_test
