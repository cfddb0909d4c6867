#pragma once
// The subcommands of `hillray`. Each returns the process exit status (cli/exit_status.hpp);
// errors in the user's input are reported on stderr in the file:line:col form.

#include "cli/image_region.hpp"
#include "cli/terminal_pictures.hpp"
#include "interpreter/read_policy.hpp"
#include "render/antialiasing/antialiasing.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hillray::cli {

struct ImageSize {
  int width = 640;
  int height = 480;
};

// The most pixels --width times --height may make: an image of this size holds 1.5 GB of
// colour while it is rendered, and writing it takes more. Larger is refused before any work.
inline constexpr long long maxImagePixels = 8192LL * 8192LL;

// --color: whether diagnostics are coloured. auto: when stderr is a terminal, NO_COLOR is
// unset or empty and TERM is not "dumb".
enum class ColourChoice { automatic, always, never };

// How a command reports (every command that reads a scene takes these).
struct MessageOptions {
  ColourChoice colour = ColourChoice::automatic;
  bool quiet = false;             // -q: no progress bar and no "wrote ..." lines
  bool warningsAsErrors = false;  // --warnings-as-errors: a warning fails the command
};

// What every command that reads a scene takes.
struct SceneInput {
  std::filesystem::path scene;
  std::vector<std::filesystem::path> includeDirectories;  // -I DIR, searched before HILLRAY_PATH
  int teapotTessellation = 8;  // --teapot-tessellation N: quads per Bezier patch side
  ReadAccess readAccess;       // --allow-read DIR, --io unrestricted (interpreter/read_policy.hpp)
  std::vector<std::string> definitions;  // -D NAME=VALUE, in the order given
  MessageOptions messages;
};

struct RenderOptions {
  SceneInput input;
  // -o; empty: the scene's name with .png, in the current directory. With --frames, a %d or
  // %0Nd in it is the frame number, else the number goes before the extension (cli/frames.hpp).
  std::filesystem::path output;
  std::string frames;  // --frames A:B; empty: one image, clock 0
  ImageSize size;
  AntialiasingSettings antialiasing;  // --aa and its options (cli/antialiasing_options.hpp)
  std::vector<AntialiasingOption> antialiasingGiven;  // the options given, refused if they do not apply
  int threads = 0;
  bool statistics = false;  // --stats: print POV-Ray-style render statistics to stderr
  bool noShadows = false;   // --no-shadows: lights are never occluded (quick previews)
  int maxDepth = -1;        // --max-depth N: overrides maxRecursionDepth (-1: the scene's)
  bool alpha = false;       // --alpha: write coverage as the image's alpha channel
  int bitDepth = 8;         // --bit-depth 8|16, for formats of integer samples
  bool bitDepthGiven = false;  // --bit-depth was given: refused for a format of float samples
  // --target-rmse E / --time-budget S: the settings are chosen by a pilot
  // (cli/accuracy/target_render.hpp); --verify renders the converged reference too.
  std::optional<double> targetRmse;
  std::optional<double> timeBudget;
  bool verify = false;
  // The terminal workflow (cli/render_job.hpp, docs/terminal.md).
  PreviewChoice preview;              // --preview
  bool continueRender = false;        // --continue: finish from OUT.hillray-state
  std::optional<RegionSpec> region;   // --region x0:y0:x1:y1 (none: the whole frame)
  bool crop = false;                  // --crop: write only the region
};

struct CheckOptions {
  SceneInput input;
  bool json = false;
  // --diagnostics json: every error and warning as JSON on stdout (docs/diagnostics-json.md)
  // instead of text on stderr.
  bool diagnosticsJson = false;
};

struct ExportOptions {
  SceneInput input;
  std::filesystem::path output;
  ImageSize size;
};

struct CompareOptions {
  SceneInput input;
  ImageSize size;
  int threads = 0;
  // Both renders antialiased alike: none, pov1 or pov2 (POV-Ray's -A, +AM1, +AM2).
  AntialiasingSettings antialiasing;
  std::vector<AntialiasingOption> antialiasingGiven;
  std::filesystem::path differenceImage;  // empty: <scene stem>-diff.png
  std::filesystem::path heatMap;          // empty: not written
  std::filesystem::path sideBySide;       // empty: not written
  std::filesystem::path povrayImage;      // empty: not kept
  std::filesystem::path hillrayImage;     // empty: not kept
  int worstPixels = 5;                    // --worst N: the N pixels that differ most
  std::optional<double> minMatch;         // --min-match P: exit status 3 below P % equal
};

int renderCommand(const RenderOptions& options);
int checkCommand(const CheckOptions& options);
int exportPovCommand(const ExportOptions& options);
int compareCommand(const CompareOptions& options);

}  // namespace hillray::cli
