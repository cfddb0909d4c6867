// `hillray` and the files a scene may read (docs/language.md, "Files a scene may read"): the
// refusal a user sees, --allow-read and --io on every command that reads a scene, a FIFO as
// the scene, and the examples and the corpus loading with the defaults, writing nothing but
// the output they are asked for.
#include "tests/support/command_runner.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <sys/stat.h>

namespace hillray {
namespace {

namespace fs = std::filesystem;
using testing_support::CommandResult;
using testing_support::readFile;
using testing_support::writeFile;

std::set<std::string> entriesOf(const fs::path& directory) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(directory)) names.insert(entry.path().filename().string());
  return names;
}

class CliReadAccessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(work());
    fs::create_directories(outside());
  }

  // The scenes' folder (and the current directory of each run, which then holds only what
  // hillray wrote: the runner keeps stdout and stderr elsewhere); a folder beside it.
  fs::path work() const { return base_.path() / "work"; }
  fs::path outside() const { return base_.path() / "outside"; }

  // Runs hillray with `arguments` (shell-quoted where needed) in work(), for at most a minute.
  CommandResult hillray(const std::string& arguments) {
    testing_support::CommandOptions options(work());
    options.timeoutSeconds = 60;
    return testing_support::runHillray(arguments, options);
  }

  testing_support::ScratchDirectory base_{"hillray-read-access-test"};
};

const std::string marker = "SECRET-MARKER-c41e";

TEST_F(CliReadAccessTest, TheIssuesLeakIsRefusedAtTheStatementWithoutShowingTheFile) {
  writeFile(work() / "leak.sdl", "include \"/etc/passwd\"\n");
  const CommandResult run = hillray("check leak.sdl");
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err.rfind("leak.sdl:1:9: error: `include` may not read `/etc/passwd`: it lies outside the "
                          "directories a scene may read\ninclude \"/etc/passwd\"\n        ^\n",
                          0),
            0u)
      << run.err;
  EXPECT_EQ(run.err.find("root:"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("--allow-read DIR"), std::string::npos) << run.err;

  const std::string hostname = readFile("/etc/hostname");
  writeFile(work() / "host.sdl", "mesh /etc/hostname\n");
  const CommandResult mesh = hillray("check host.sdl");
  EXPECT_EQ(mesh.status, 1);
  EXPECT_NE(mesh.err.find("host.sdl:1:6: error: `mesh` may not read `/etc/hostname`"), std::string::npos) << mesh.err;
  const std::string firstLine = hostname.substr(0, hostname.find('\n'));
  if (!firstLine.empty()) {
    EXPECT_EQ(mesh.err.find(firstLine), std::string::npos) << mesh.err;
  }
}

TEST_F(CliReadAccessTest, AllowReadAndIoUnrestrictedLetItBeRead) {
  writeFile(outside() / "chair.sdl", "! " + marker + "\ncube\n");
  writeFile(work() / "room.sdl", "light 1 2 3 1 1 1\ninclude \"" + (outside() / "chair.sdl").string() + "\"\n");
  const CommandResult refused = hillray("check room.sdl");
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.err.find("room.sdl:2:9: error: `include` may not read"), std::string::npos) << refused.err;
  EXPECT_EQ(refused.err.find(marker), std::string::npos) << refused.err;

  const CommandResult allowed = hillray("check room.sdl --allow-read '" + outside().string() + "'");
  EXPECT_EQ(allowed.status, 0) << allowed.err;
  EXPECT_NE(allowed.out.find("objects: 1"), std::string::npos) << allowed.out;
  // Repeatable; the flags go before the scene too.
  const CommandResult twice =
      hillray("check --allow-read /usr --allow-read '" + outside().string() + "' room.sdl");
  EXPECT_EQ(twice.status, 0) << twice.err;
  const CommandResult unrestricted = hillray("check room.sdl --io unrestricted");
  EXPECT_EQ(unrestricted.status, 0) << unrestricted.err;
  EXPECT_EQ(hillray("check room.sdl --io restricted").status, 1);
  EXPECT_NE(hillray("check room.sdl --io everything").status, 0);
  EXPECT_NE(hillray("check room.sdl --allow-read /no/such/directory").status, 0);

  // render and export-pov take them as check does.
  EXPECT_EQ(hillray("render room.sdl -o room.png --width 8 --height 6").status, 1);
  EXPECT_FALSE(fs::exists(work() / "room.png"));
  EXPECT_EQ(hillray("render room.sdl -o room.png --width 8 --height 6 --allow-read '" + outside().string() + "'").status, 0);
  EXPECT_EQ(hillray("export-pov room.sdl -o room.pov --io unrestricted").status, 0);
  EXPECT_TRUE(fs::exists(work() / "room.pov"));
}

TEST_F(CliReadAccessTest, EveryCommandThatReadsASceneTakesTheFlags) {
  for (const std::string command : {"render", "watch", "check", "export-pov", "compare", "accuracy"}) {
    SCOPED_TRACE(command);
    const CommandResult help = hillray(command + " --help");
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("--allow-read"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("--io"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("unrestricted"), std::string::npos) << help.out;
  }
}

TEST_F(CliReadAccessTest, AFifoAsTheSceneIsRefusedNotWaitedOn) {
  ASSERT_EQ(::mkfifo((work() / "pipe.sdl").c_str(), 0600), 0);
  const CommandResult run = hillray("check pipe.sdl");
  EXPECT_EQ(run.status, 1) << "124 is timeout's: hillray waited on the FIFO";
  EXPECT_NE(run.err.find("cannot read scene file 'pipe.sdl': it is a FIFO, not a regular file"), std::string::npos)
      << run.err;
}

// Every example renders with the defaults, and the current directory then holds the image
// asked for and nothing else (nothing a scene says writes a file); the examples' folder is
// unchanged. Every corpus scene checks with -I for its data without a read refusal.
TEST_F(CliReadAccessTest, TheExamplesAndTheCorpusLoadWithTheDefaultsAndWriteOnlyTheOutput) {
  const fs::path examples = fs::path(HILLRAY_SOURCE_DIR) / "examples";
  const std::set<std::string> before = entriesOf(examples);
  int seen = 0;
  for (const auto& entry : fs::directory_iterator(examples)) {
    if (entry.path().extension() != ".sdl") continue;
    SCOPED_TRACE(entry.path());
    ++seen;
    const CommandResult run = hillray("render '" + entry.path().string() + "' -o out.png --width 16 --height 12");
    EXPECT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(run.err.find("may not read"), std::string::npos) << run.err;
    EXPECT_EQ(entriesOf(work()), std::set<std::string>{"out.png"});
    fs::remove(work() / "out.png");
  }
  EXPECT_GT(seen, 0);
  EXPECT_EQ(entriesOf(examples), before);

  const fs::path corpus = fs::path(HILLRAY_SHARED_DIR) / "corpus" / "hill";
  if (!fs::is_directory(corpus / "scenes")) GTEST_SKIP() << "../shared/corpus/hill is absent";
  for (const auto& entry : fs::directory_iterator(corpus / "scenes")) {
    SCOPED_TRACE(entry.path());
    const CommandResult run = hillray("check '" + entry.path().string() + "' -I '" + (corpus / "data").string() +
                                      "' -I '" + (corpus / "meshes").string() + "'");
    EXPECT_TRUE(run.status == 0 || run.status == 1) << run.err;
    EXPECT_EQ(run.err.find("may not read"), std::string::npos) << run.err;
  }
  EXPECT_TRUE(entriesOf(work()).empty());
}

}  // namespace
}  // namespace hillray
