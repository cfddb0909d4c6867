#include "tests/support/command_runner.hpp"

#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <sys/wait.h>

#include <cstdlib>

namespace hillray::testing_support {

CommandResult runCommand(const std::string& command, const CommandOptions& options) {
  const ScratchDirectory capture("hillray-test-command");
  const std::filesystem::path out = capture.path() / "stdout.txt";
  const std::filesystem::path err = capture.path() / "stderr.txt";
  std::string line;
  if (!options.directory.empty()) line += "cd '" + options.directory.string() + "' && ";
  if (!options.prefix.empty()) line += options.prefix + " ";
  if (options.timeoutSeconds > 0) line += "timeout " + std::to_string(options.timeoutSeconds) + " ";
  line += command + " >'" + out.string() + "' 2>'" + err.string() + "'";
  if (options.stdinFromNull) line += " </dev/null";
  const int raw = std::system(line.c_str());
  CommandResult result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = readFile(out);
  result.err = readFile(err);
  return result;
}

std::string hillrayCommand() { return "'" HILLRAY_BINARY "' "; }

CommandResult runHillray(const std::string& arguments, const CommandOptions& options) {
  return runCommand(hillrayCommand() + arguments, options);
}

bool programInstalled(const std::string& program) {
  return std::system(("command -v '" + program + "' >/dev/null 2>&1").c_str()) == 0;
}

}  // namespace hillray::testing_support
