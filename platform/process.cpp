#include "platform/process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <system_error>

extern char** environ;

namespace hillray::platform {
namespace {

namespace fs = std::filesystem;

// The caller's environment with the spec's variables replaced (appended after the others).
std::vector<std::string> childEnvironment(const ProcessSpec& spec) {
  std::vector<std::string> variables;
  for (char** entry = environ; entry != nullptr && *entry != nullptr; ++entry) {
    const std::string_view variable = *entry;
    const bool replaced = std::any_of(spec.environment.begin(), spec.environment.end(),
                                      [&](const auto& setting) {
                                        const std::string& name = setting.first;
                                        return variable.size() > name.size() &&
                                               variable.compare(0, name.size(), name) == 0 &&
                                               variable[name.size()] == '=';
                                      });
    if (!replaced) variables.emplace_back(variable);
  }
  for (const auto& [name, value] : spec.environment) variables.push_back(name + "=" + value);
  return variables;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> result;
  for (std::string& s : strings) result.push_back(s.data());
  result.push_back(nullptr);
  return result;
}

// The file actions of one spawn, destroyed with the object.
class FileActions {
 public:
  FileActions() { initialised_ = posix_spawn_file_actions_init(&actions_) == 0; }
  ~FileActions() {
    if (initialised_) posix_spawn_file_actions_destroy(&actions_);
  }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  bool initialised() const { return initialised_; }
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
  bool initialised_ = false;
};

}  // namespace

std::optional<fs::path> findExecutable(std::string_view name) {
  const char* pathVariable = std::getenv("PATH");
  if (pathVariable == nullptr) return std::nullopt;
  const std::string_view path = pathVariable;
  size_t start = 0;
  while (start <= path.size()) {
    const size_t end = std::min(path.find(':', start), path.size());
    const std::string_view directory = path.substr(start, end - start);
    const fs::path candidate = fs::path(directory.empty() ? "." : directory) / name;
    std::error_code error;
    if (fs::is_regular_file(candidate, error) && ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    start = end + 1;
  }
  return std::nullopt;
}

bool ProcessExit::succeeded() const {
  return WIFEXITED(waitStatus) && WEXITSTATUS(waitStatus) == 0;
}

std::string ProcessExit::describe() const {
  if (WIFEXITED(waitStatus)) return "exit status " + std::to_string(WEXITSTATUS(waitStatus));
  if (WIFSIGNALED(waitStatus)) return "killed by signal " + std::to_string(WTERMSIG(waitStatus));
  return "wait status " + std::to_string(waitStatus);
}

ProcessExit runProcess(const ProcessSpec& spec) {
  const auto failure = [&](const std::string& why) {
    return std::runtime_error("cannot run '" + spec.executable.string() + "': " + why);
  };
  if (spec.arguments.empty()) throw failure("no arguments (argv[0] is needed)");
  // The output file is opened by the child after it changes directory, so a relative name
  // is made absolute here, where it means what the caller meant.
  const fs::path output = spec.outputFile.empty() ? fs::path("/dev/null")
                                                  : fs::absolute(spec.outputFile);
  constexpr mode_t kOutputMode = 0644;
  FileActions actions;
  posix_spawn_file_actions_t* const steps = actions.get();
  if (!actions.initialised() ||
      (!spec.workingDirectory.empty() &&
       posix_spawn_file_actions_addchdir_np(steps, spec.workingDirectory.c_str()) != 0) ||
      posix_spawn_file_actions_addopen(steps, STDIN_FILENO, "/dev/null", O_RDONLY, 0) != 0 ||
      posix_spawn_file_actions_addopen(steps, STDOUT_FILENO, output.c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, kOutputMode) != 0 ||
      posix_spawn_file_actions_adddup2(steps, STDOUT_FILENO, STDERR_FILENO) != 0) {
    throw failure("cannot prepare its standard input and output");
  }

  std::vector<std::string> arguments = spec.arguments;
  std::vector<std::string> environment = childEnvironment(spec);
  std::vector<char*> argv = pointers(arguments);
  std::vector<char*> envp = pointers(environment);
  pid_t child = 0;
  const int spawnError =
      posix_spawn(&child, spec.executable.c_str(), steps, nullptr, argv.data(), envp.data());
  if (spawnError != 0) throw failure(std::strerror(spawnError));
  int status = 0;
  while (::waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) {
      throw failure(std::string("waiting for it failed: ") + std::strerror(errno));
    }
  }
  return ProcessExit{status};
}

}  // namespace hillray::platform
