#pragma once
// The subcommands of `hillray`. Each returns the process exit status; errors in the user's
// input are reported on stderr in the file:line:col form and give a non-zero status.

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

// What every command that reads a scene takes.
struct SceneInput {
  std::filesystem::path scene;
  std::vector<std::filesystem::path> includeDirectories;  // -I DIR, searched before HILLRAY_PATH
  int teapotTessellation = 8;  // --teapot-tessellation N: quads per Bezier patch side
  ReadAccess readAccess;       // --allow-read DIR, --io unrestricted (interpreter/read_policy.hpp)
};

struct RenderOptions {
  SceneInput input;
  std::filesystem::path output;
  ImageSize size;
  AntialiasingSettings antialiasing;  // --aa and its options (cli/antialiasing_options.hpp)
  int threads = 0;
  bool statistics = false;  // --stats: print POV-Ray-style render statistics to stderr
  bool noShadows = false;   // --no-shadows: lights are never occluded (quick previews)
  int maxDepth = -1;        // --max-depth N: overrides maxRecursionDepth (-1: the scene's)
  bool alpha = false;       // --alpha: write coverage as the image's alpha channel
  int bitDepth = 8;         // --bit-depth 8|16, for formats of integer samples
  // The terminal workflow (cli/render_job.hpp, docs/terminal.md).
  PreviewChoice preview;              // --preview
  bool continueRender = false;        // --continue: finish from OUT.hillray-state
  std::optional<RegionSpec> region;   // --region x0:y0:x1:y1 (none: the whole frame)
  bool crop = false;                  // --crop: write only the region
  // --distributed: share the render between MPI ranks even if no launcher is seen in the
  // environment (cli/distributed_render.hpp, docs/cluster.md).
  bool distributed = false;
};

struct CheckOptions {
  SceneInput input;
  bool json = false;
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
  std::filesystem::path differenceImage;  // empty: <scene stem>-diff.png
  std::filesystem::path povrayImage;      // empty: not kept
  std::filesystem::path hillrayImage;     // empty: not kept
};

int renderCommand(const RenderOptions& options);
int checkCommand(const CheckOptions& options);
int exportPovCommand(const ExportOptions& options);
int compareCommand(const CompareOptions& options);

}  // namespace hillray::cli
