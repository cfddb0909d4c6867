#pragma once
// The subcommands of `hillray`. Each returns the process exit status; errors in the user's
// input are reported on stderr in the file:line:col form and give a non-zero status.

#include "render/antialiasing.hpp"

#include <filesystem>
#include <string>

namespace hillray::cli {

struct ImageSize {
  int width = 640;
  int height = 480;
};

struct RenderOptions {
  std::filesystem::path scene;
  std::filesystem::path output;
  ImageSize size;
  std::string antialiasing = "none";
  int samples = 3;
  int threads = 0;
};

struct ExportOptions {
  std::filesystem::path scene;
  std::filesystem::path output;
  ImageSize size;
};

struct CompareOptions {
  std::filesystem::path scene;
  ImageSize size;
  int threads = 0;
  std::filesystem::path differenceImage;  // empty: <scene stem>-diff.png
  std::filesystem::path povrayImage;      // empty: not kept
  std::filesystem::path hillrayImage;     // empty: not kept
};

int renderCommand(const RenderOptions& options);
int checkCommand(const std::filesystem::path& scene);
int exportPovCommand(const ExportOptions& options);
int compareCommand(const CompareOptions& options);

}  // namespace hillray::cli
