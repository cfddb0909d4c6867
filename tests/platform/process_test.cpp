// platform/process.hpp: the one way another program is run: its status, working directory,
// output file, environment and stdin, and every failure to start it reported.
#include "platform/process.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

namespace hillray::platform {
namespace {

namespace fs = std::filesystem;
using testing_support::readFile;
using testing_support::ScratchDirectory;

fs::path shell() {
  const std::optional<fs::path> sh = findExecutable("sh");
  if (!sh) throw std::runtime_error("no sh on PATH");
  return *sh;
}

ProcessSpec shellScript(const std::string& script, const fs::path& output) {
  ProcessSpec spec;
  spec.executable = shell();
  spec.arguments = {"sh", "-c", script};
  spec.outputFile = output;
  return spec;
}

TEST(FindExecutable, SearchesPathForExecutableFilesOnly) {
  const std::optional<fs::path> sh = findExecutable("sh");
  ASSERT_TRUE(sh.has_value());
  EXPECT_EQ(sh->filename(), "sh");
  EXPECT_FALSE(findExecutable("hillray-no-such-program").has_value());

  ScratchDirectory dir("hillray-process");
  std::ofstream(dir.path() / "not-executable") << "#!/bin/sh\n";
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", (dir.path().string() + ":" + saved).c_str(), 1);
  const bool found = findExecutable("not-executable").has_value();
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_FALSE(found) << "a file without execute permission is not a program";
}

TEST(RunProcess, ReportsTheExitStatusAndCollectsBothOutputs) {
  ScratchDirectory dir("hillray-process");
  const fs::path log = dir.path() / "out.log";
  const ProcessExit ended = runProcess(shellScript("echo out; echo err >&2; exit 3", log));
  EXPECT_FALSE(ended.succeeded());
  EXPECT_EQ(ended.describe(), "exit status 3");
  EXPECT_EQ(readFile(log), "out\nerr\n");
  EXPECT_TRUE(runProcess(shellScript("true", log)).succeeded());
  EXPECT_EQ(readFile(log), "") << "the output file is truncated";
}

TEST(RunProcess, RunsInTheWorkingDirectoryWithStdinFromDevNull) {
  ScratchDirectory dir("hillray-process");
  fs::create_directory(dir.path() / "work here");
  const fs::path log = dir.path() / "out.log";
  // `cat` ends at once on /dev/null; on a terminal it would wait.
  ProcessSpec spec = shellScript("pwd; cat; echo end", log);
  spec.workingDirectory = dir.path() / "work here";
  ASSERT_TRUE(runProcess(spec).succeeded());
  EXPECT_EQ(readFile(log), (dir.path() / "work here").string() + "\nend\n");
}

TEST(RunProcess, SetsEnvironmentVariablesReplacingTheCallers) {
  ScratchDirectory dir("hillray-process");
  const fs::path log = dir.path() / "out.log";
  ::setenv("HILLRAY_PROCESS_TEST", "the caller's", 1);
  ::setenv("HILLRAY_PROCESS_TEST_KEPT", "kept", 1);
  ProcessSpec spec =
      shellScript("env | grep -c '^HILLRAY_PROCESS_TEST='; echo \"$HILLRAY_PROCESS_TEST\";"
                  " echo \"$HILLRAY_PROCESS_TEST_KEPT\"",
                  log);
  spec.environment = {{"HILLRAY_PROCESS_TEST", "the child's"}};
  const ProcessExit ended = runProcess(spec);
  ::unsetenv("HILLRAY_PROCESS_TEST");
  ::unsetenv("HILLRAY_PROCESS_TEST_KEPT");
  ASSERT_TRUE(ended.succeeded()) << readFile(log);
  EXPECT_EQ(readFile(log), "1\nthe child's\nkept\n");
}

TEST(RunProcess, DescribesDeathBySignal) {
  ScratchDirectory dir("hillray-process");
  const ProcessExit ended = runProcess(shellScript("kill -9 $$", dir.path() / "out.log"));
  EXPECT_FALSE(ended.succeeded());
  EXPECT_EQ(ended.describe(), "killed by signal 9");
}

TEST(RunProcess, AProgramThatCannotStartIsAnErrorNamingIt) {
  ScratchDirectory dir("hillray-process");
  ProcessSpec missing;
  missing.executable = dir.path() / "absent";
  missing.arguments = {"absent"};
  try {
    runProcess(missing);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot run '" + missing.executable.string() + "': No such file or directory");
  }

  ProcessSpec nowhere = shellScript("true", dir.path() / "out.log");
  nowhere.workingDirectory = dir.path() / "no such directory";
  EXPECT_THROW(runProcess(nowhere), std::runtime_error);

  ProcessSpec unwritable = shellScript("true", dir.path() / "no such directory" / "out.log");
  EXPECT_THROW(runProcess(unwritable), std::runtime_error);

  ProcessSpec noArguments;
  noArguments.executable = shell();
  EXPECT_THROW(runProcess(noArguments), std::runtime_error);
}

}  // namespace
}  // namespace hillray::platform
