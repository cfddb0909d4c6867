#pragma once
// One render of a loaded scene to its image file, as `hillray render` and `hillray watch` make
// it: the tiles of the region (all of them by default) are rendered with a progress bar and
// the picture in the terminal (cli/render_display.hpp); Ctrl-C stops handing out tiles, and
// the finished ones are kept: the image holds them (the rest black) and a state file beside it
// (cli/render_state.hpp) lets `render --continue` finish the same image, byte for byte.

#include "cli/commands.hpp"
#include "cli/render_state.hpp"
#include "cli/scene_loading.hpp"
#include "image/image.hpp"
#include "render/renderer.hpp"

namespace hillray::cli {

// The exit status of a render stopped by Ctrl-C (SIGINT) or SIGTERM: 128 + SIGINT, as a shell
// reports a program killed by it.
inline constexpr int interruptedExitStatus = 130;

// The renderer's settings from the command line's options.
RenderSettings renderSettingsFor(const RenderOptions& options);

// The pixels --region names (the whole frame without one). Throws std::invalid_argument.
Tile renderRegion(const RenderOptions& options);

// What the image depends on: the scene, every file it read, the names bound before it ran (-D,
// and `clock` under --frames), the options that change OUT's bytes (not the thread count,
// which changes nothing).
RenderIdentity renderIdentity(const Evaluation& evaluation, const NamedValues& names,
                              const RenderOptions& options, const Tile& region);

// An output image the command cannot write (its extension, options its format cannot hold:
// --bit-depth 16 for 8-bit formats, --bit-depth at all for float ones, --alpha where there is
// no alpha channel) is a usage error (UsageError), found before any time is spent.
void checkRenderOutput(const std::filesystem::path& path, const RenderOptions& options);

// The image as written: the frame with everything outside `region` black (alpha 0), or with
// `crop` the region alone.
Image outputImage(const Image& frame, const Tile& region, bool crop);

// Renders the scene `evaluation` made (evaluated with `names` bound) and writes
// options.output (and on an interrupt the state file); returns the exit status (0, or
// interruptedExitStatus). Under -q no progress bar and no "wrote" line. Throws for errors, as
// the commands report them.
int renderToFile(const Evaluation& evaluation, const NamedValues& names, const RenderOptions& options);

}  // namespace hillray::cli
