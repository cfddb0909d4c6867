#pragma once
// Running another program (POV-Ray, gnuplot) to its end, the one way hillray does it:
// posix_spawn, no shell, stdin from /dev/null, stdout and stderr into a file, every step's
// return code checked.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hillray::platform {

// The executable file `name` in the first directory of $PATH that has one (an empty entry
// is the current directory); nullopt if none, or if PATH is not set.
std::optional<std::filesystem::path> findExecutable(std::string_view name);

struct ProcessSpec {
  std::filesystem::path executable;    // run as given: no $PATH search (findExecutable does that)
  std::vector<std::string> arguments;  // argv, argv[0] included
  std::filesystem::path workingDirectory;  // empty: the caller's
  // Receives stdout and stderr, created or truncated; relative to the caller's current
  // directory, not workingDirectory.
  std::filesystem::path outputFile;
  // Set in the child's copy of the caller's environment, replacing variables of that name.
  std::vector<std::pair<std::string, std::string>> environment;
};

// How a process ended.
struct ProcessExit {
  int waitStatus = 0;  // as waitpid gives it
  bool succeeded() const;  // exited with status 0
  // "exit status 1", "killed by signal 9".
  std::string describe() const;
};

// Runs the program and waits for it. Throws std::runtime_error "cannot run 'EXECUTABLE': why"
// when it cannot be started (including when outputFile cannot be prepared), or when waiting
// for it fails.
ProcessExit runProcess(const ProcessSpec& spec);

}  // namespace hillray::platform
