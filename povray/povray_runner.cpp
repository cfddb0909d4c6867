#include "povray/povray_runner.hpp"

#include "image/image_io.hpp"
#include "platform/atomic_file.hpp"
#include "platform/process.hpp"
#include "platform/temporary_directory.hpp"

#include <deque>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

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

}  // namespace

bool povrayAvailable() { return platform::findExecutable(kPovrayExecutable).has_value(); }

Image8 renderWithPovray(const fs::path& povFile, int width, int height,
                        const fs::path& outputPng, const std::vector<std::string>& extraOptions) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("POV-Ray image size must be positive, not " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
  const std::optional<fs::path> executable = platform::findExecutable(kPovrayExecutable);
  if (!executable) throw std::runtime_error("POV-Ray ('povray') is not on PATH");

  const fs::path outputDirectory =
      outputPng.parent_path().empty() ? fs::path(".") : outputPng.parent_path();
  // A private directory beside the output image (so the result is renamed, never copied,
  // across file systems), removed with everything in it when the render is over.
  const platform::TemporaryDirectory work(outputDirectory, ".hillray-povray-");
  const fs::path scene = work.path() / kSceneName;
  std::error_code copyError;
  fs::copy_file(povFile, scene, copyError);
  if (copyError) {
    throw std::runtime_error("cannot read POV-Ray scene '" + povFile.string() +
                             "': " + copyError.message());
  }
  const fs::path ini = work.path() / kIniName;
  platform::writeTextFileAtomically(ini, hermeticIni(povFile));
  const fs::path log = work.path() / kLogName;

  std::vector<std::string> arguments = {
      kPovrayExecutable, "-D",       "-A",
      "+FN8",            "File_Gamma=1.0", "Dither=off",
      "-UA",             std::string("+I") + kSceneName,
      std::string("+O") + kImageName,
      "+W" + std::to_string(width), "+H" + std::to_string(height)};
  arguments.insert(arguments.end(), extraOptions.begin(), extraOptions.end());
  platform::ProcessSpec run;
  run.executable = *executable;
  run.arguments = std::move(arguments);
  run.workingDirectory = work.path();
  run.outputFile = log;
  run.environment = {{"POVINI", ini.string()}};
  const platform::ProcessExit ended = platform::runProcess(run);

  const fs::path rendered = work.path() / kImageName;
  if (!ended.succeeded() || !fs::exists(rendered)) {
    throw std::runtime_error("POV-Ray failed on '" + povFile.string() + "' (" +
                             ended.describe() +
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
