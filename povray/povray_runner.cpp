#include "povray/povray_runner.hpp"

#include "image/image_io.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <deque>
#include <fcntl.h>
#include <fstream>
#include <optional>
#include <spawn.h>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <system_error>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace hillray {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPovrayExecutable = "povray";
constexpr int kLogTailLines = 30;  // enough for POV-Ray's parse error and its context

// Fixed names inside the private working directory: POV-Ray's command line splits options
// at spaces and its I/O restrictions (/etc/povray/3.7/povray.conf) permit the current
// directory, so it is run there on plain relative names whatever the caller's paths are.
constexpr const char* kSceneName = "scene.pov";
constexpr const char* kImageName = "render.png";
constexpr const char* kIniName = "hermetic.ini";
constexpr const char* kLogName = "povray.log";

// The reference recipe (povray-reference.md section 0), also written to the ini file that
// POVINI points at so that no ./povray.ini, ~/.povray/3.7/povray.ini or system povray.ini
// (Debian's sets Display=On) is read.
constexpr const char* kHermeticIni =
    "; Written by hillray for one POV-Ray run; POVINI points here so that no other\n"
    "; povray.ini is read. The command line repeats these settings.\n"
    "Display=Off\n"
    "Antialias=Off\n"
    "Output_File_Type=N\n"
    "Bits_Per_Color=8\n"
    "File_Gamma=1.0\n"
    "Dither=Off\n"
    "Output_Alpha=Off\n";

// POV-Ray's standard include files (colors.inc, ...), where Debian installs them; the system
// povray.ini that would name them is not read.
constexpr const char* kStandardIncludeDirectory = "/usr/share/povray-3.7/include";

// The ini text: the fixed settings, then include paths so that a hand-written scene's
// #include still finds the standard files and files beside the scene (which is rendered
// from a copy in the working directory).
std::string hermeticIni(const fs::path& povFile) {
  std::string ini = kHermeticIni;
  std::error_code error;
  if (fs::is_directory(kStandardIncludeDirectory, error)) {
    ini += std::string("Library_Path=\"") + kStandardIncludeDirectory + "\"\n";
  }
  const fs::path sceneDirectory = fs::absolute(povFile, error).parent_path();
  if (!error) ini += "Library_Path=\"" + sceneDirectory.string() + "\"\n";
  return ini;
}

std::optional<fs::path> findOnPath(const std::string& name) {
  const char* pathVariable = std::getenv("PATH");
  if (pathVariable == nullptr) return std::nullopt;
  const std::string path = pathVariable;
  size_t start = 0;
  while (start <= path.size()) {
    const size_t end = std::min(path.find(':', start), path.size());
    const std::string directory = path.substr(start, end - start);
    const fs::path candidate = fs::path(directory.empty() ? "." : directory) / name;
    std::error_code error;
    if (fs::is_regular_file(candidate, error) && ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    start = end + 1;
  }
  return std::nullopt;
}

// A private directory beside the output image (so the result is renamed, never copied,
// across file systems), removed with everything in it when the render is over.
class WorkingDirectory {
 public:
  explicit WorkingDirectory(const fs::path& parent) {
    std::string pattern = (parent / ".hillray-povray-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("cannot create a working directory for POV-Ray in '" +
                               parent.string() + "': " + std::strerror(errno));
    }
    path_ = fs::absolute(pattern);
  }
  ~WorkingDirectory() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  WorkingDirectory(const WorkingDirectory&) = delete;
  WorkingDirectory& operator=(const WorkingDirectory&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void writeTextFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

// The last lines of POV-Ray's output, with the working copy's name replaced by the caller's.
std::string logTail(const fs::path& log, const fs::path& povFile) {
  const std::string workingName = std::string("'") + kSceneName + "'";
  const std::string callerName = "'" + povFile.string() + "'";
  std::ifstream in(log);
  std::deque<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    for (size_t at = line.find(workingName); at != std::string::npos;
         at = line.find(workingName, at + callerName.size())) {
      line.replace(at, workingName.size(), callerName);
    }
    lines.push_back(line);
    if (lines.size() > static_cast<size_t>(kLogTailLines)) lines.pop_front();
  }
  std::string tail;
  for (const std::string& line : lines) tail += "  " + line + "\n";
  return tail.empty() ? "  (POV-Ray printed nothing)\n" : tail;
}

// The parent's environment with POVINI replaced.
std::vector<std::string> childEnvironment(const fs::path& ini) {
  std::vector<std::string> variables;
  const std::string povini = "POVINI=";
  for (char** entry = environ; entry != nullptr && *entry != nullptr; ++entry) {
    if (std::strncmp(*entry, povini.c_str(), povini.size()) != 0) variables.emplace_back(*entry);
  }
  variables.push_back(povini + ini.string());
  return variables;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> result;
  for (std::string& s : strings) result.push_back(s.data());
  result.push_back(nullptr);
  return result;
}

// Runs `executable` with `arguments` in `directory`, stdin from /dev/null and stdout and
// stderr into `log`; returns the wait status. No shell is involved.
int runInDirectory(const fs::path& executable, std::vector<std::string> arguments,
                   std::vector<std::string> environment, const fs::path& directory,
                   const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  struct ActionsGuard {
    posix_spawn_file_actions_t* actions;
    ~ActionsGuard() { posix_spawn_file_actions_destroy(actions); }
  } actionsGuard{&actions};
  constexpr mode_t kLogMode = 0644;
  if (posix_spawn_file_actions_addchdir_np(&actions, directory.c_str()) != 0 ||
      posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0) != 0 ||
      posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, kLogMode) != 0 ||
      posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO) != 0) {
    throw std::runtime_error("cannot prepare to run POV-Ray");
  }

  std::vector<char*> argv = pointers(arguments);
  std::vector<char*> envp = pointers(environment);
  pid_t child = 0;
  const int spawnError =
      posix_spawn(&child, executable.c_str(), &actions, nullptr, argv.data(), envp.data());
  if (spawnError != 0) {
    throw std::runtime_error("cannot run '" + executable.string() +
                             "': " + std::strerror(spawnError));
  }
  int status = 0;
  while (::waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) {
      throw std::runtime_error(std::string("waiting for POV-Ray failed: ") +
                               std::strerror(errno));
    }
  }
  return status;
}

std::string describeStatus(int status) {
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  return "wait status " + std::to_string(status);
}

}  // namespace

bool povrayAvailable() { return findOnPath(kPovrayExecutable).has_value(); }

Image8 renderWithPovray(const fs::path& povFile, int width, int height,
                        const fs::path& outputPng, const std::vector<std::string>& extraOptions) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("POV-Ray image size must be positive, not " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
  const std::optional<fs::path> executable = findOnPath(kPovrayExecutable);
  if (!executable) throw std::runtime_error("POV-Ray ('povray') is not on PATH");

  const fs::path outputDirectory =
      outputPng.parent_path().empty() ? fs::path(".") : outputPng.parent_path();
  WorkingDirectory work(outputDirectory);
  const fs::path scene = work.path() / kSceneName;
  std::error_code copyError;
  fs::copy_file(povFile, scene, copyError);
  if (copyError) {
    throw std::runtime_error("cannot read POV-Ray scene '" + povFile.string() +
                             "': " + copyError.message());
  }
  const fs::path ini = work.path() / kIniName;
  writeTextFile(ini, hermeticIni(povFile));
  const fs::path log = work.path() / kLogName;

  std::vector<std::string> arguments = {
      kPovrayExecutable, "-D",       "-A",
      "+FN8",            "File_Gamma=1.0", "Dither=off",
      "-UA",             std::string("+I") + kSceneName,
      std::string("+O") + kImageName,
      "+W" + std::to_string(width), "+H" + std::to_string(height)};
  arguments.insert(arguments.end(), extraOptions.begin(), extraOptions.end());
  const int status =
      runInDirectory(*executable, arguments, childEnvironment(ini), work.path(), log);

  const fs::path rendered = work.path() / kImageName;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::exists(rendered)) {
    throw std::runtime_error("POV-Ray failed on '" + povFile.string() + "' (" +
                             describeStatus(status) +
                             (fs::exists(rendered) ? "" : ", no image written") +
                             "); the end of its output:\n" + logTail(log, povFile));
  }
  std::error_code renameError;
  fs::rename(rendered, outputPng, renameError);
  if (renameError) {
    throw std::runtime_error("cannot move POV-Ray's image onto '" + outputPng.string() +
                             "': " + renameError.message());
  }
  return readImage8(outputPng);
}

}  // namespace hillray
