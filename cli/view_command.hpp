#pragma once
// `hillray view IMAGE...`: shows image files (any format image/ reads) in the terminal, each
// under a line with its name and size, at the terminal's size.

#include "cli/terminal_pictures.hpp"

#include <filesystem>
#include <vector>

namespace hillray::cli {

struct ViewOptions {
  std::vector<std::filesystem::path> images;
  // auto: what the terminal on stdout speaks; symbols when stdout is not a terminal (a pipe
  // into `less -R`, a file).
  PreviewChoice::Format format = PreviewChoice::Format::automatic;
};

// 0 when every image was shown, 1 when one could not be read (the others are still shown),
// 130 when Ctrl-C stopped it between pictures.
int viewCommand(const ViewOptions& options);

}  // namespace hillray::cli
