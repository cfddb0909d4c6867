#pragma once
// Running a command line as a user's shell does, for the tests that run the `hillray` binary
// (or mpirun, vim, script...): in a directory of the test's choosing, with its stdout and
// stderr captured in files of the runner's own, outside that directory, so that the directory
// holds only what the command wrote.

#include <filesystem>
#include <string>
#include <utility>

namespace hillray::testing_support {

struct CommandResult {
  int status = -1;  // the exit status; -1 when the shell did not exit normally
  std::string out;  // everything written to stdout
  std::string err;  // everything written to stderr
};

struct CommandOptions {
  CommandOptions() = default;
  explicit CommandOptions(std::filesystem::path runIn) : directory(std::move(runIn)) {}

  std::filesystem::path directory;  // the current directory of the run; empty: the test's
  std::string prefix;  // put before the command: variables ("NO_COLOR=1") or a wrapper ("nice")
  int timeoutSeconds = 0;           // stopped by timeout(1) after this long (status 124); 0: never
  bool stdinFromNull = false;       // stdin from /dev/null rather than the test's own
};

// Runs `command` (shell text, quoted where needed) with sh (std::system):
// `cd DIRECTORY && PREFIX [timeout N] COMMAND >OUT 2>ERR [</dev/null]`.
CommandResult runCommand(const std::string& command, const CommandOptions& options = {});

// The start of a command line that runs the hillray binary under test: "'/path/to/hillray' ".
std::string hillrayCommand();

// runCommand(hillrayCommand() + arguments, options).
CommandResult runHillray(const std::string& arguments, const CommandOptions& options = {});

// Whether `program` is found on PATH (`command -v`), for the tests that skip without it.
bool programInstalled(const std::string& program);

}  // namespace hillray::testing_support
