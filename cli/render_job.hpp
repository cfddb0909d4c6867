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

#include <vector>

namespace hillray::cli {

// The exit status of a render stopped by Ctrl-C (SIGINT) or SIGTERM: 128 + SIGINT, as a shell
// reports a program killed by it.
inline constexpr int interruptedExitStatus = 130;

// The renderer's settings from the command line's options.
RenderSettings renderSettingsFor(const RenderOptions& options);

// The pixels --region names (the whole frame without one). Throws std::invalid_argument.
Tile renderRegion(const RenderOptions& options);

// What the image depends on: the scene, every file it read, the options that change OUT's
// bytes (not the thread count, which changes nothing).
RenderIdentity renderIdentity(const LoadedScene& loaded, const RenderOptions& options, const Tile& region);

// The image as written: the frame with everything outside `region` black (alpha 0), or with
// `crop` the region alone.
Image outputImage(const Image& frame, const Tile& region, bool crop);

// The state a render starts from: with --continue and a state file beside OUT, its finished
// tiles and their pixels (throws std::runtime_error if the state belongs to another scene,
// file version or options); else no tile finished. Says on stderr which, with --continue.
RenderState startingState(const LoadedScene& loaded, const RenderOptions& options, const Tile& region,
                          const TileRenderer& renderer, int wantedTiles);

// The tiles of `wanted` not in `finished`, in `wanted`'s order.
std::vector<int> tilesLeft(const std::vector<int>& wanted, const std::vector<int>& finished);

// Renders and writes options.output (and on an interrupt the state file); returns the exit
// status (0, or interruptedExitStatus). Throws for errors, as the commands report them.
int renderToFile(const LoadedScene& loaded, const RenderOptions& options);

}  // namespace hillray::cli
