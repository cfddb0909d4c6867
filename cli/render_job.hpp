#pragma once
// One render of a loaded scene to its image file, as `hillray render` and `hillray watch` make
// it: the tiles of the region (all of them by default) are rendered with a progress bar and
// the picture in the terminal (cli/render_display.hpp); Ctrl-C stops handing out tiles, and
// the finished ones are kept: the image holds them (the rest black) and a state file beside it
// (cli/render_state.hpp) lets `render --continue` finish the same image, byte for byte.

#include "cli/commands.hpp"
#include "cli/frames.hpp"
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

// What the image depends on: the scene, every file it read, the names bound before it ran (-D,
// and `clock` under --frames), the options that change OUT's bytes (not the thread count,
// which changes nothing).
RenderIdentity renderIdentity(const Evaluation& evaluation, const NamedValues& names,
                              const RenderOptions& options, const Tile& region);

// An output image the command cannot write (its extension, options its format cannot hold:
// --bit-depth 16 for 8-bit formats, --bit-depth at all for float ones, --alpha where there is
// no alpha channel) is a usage error (UsageError), found before any time is spent.
void checkRenderOutput(const std::filesystem::path& path, const RenderOptions& options);

// Whether `region` is the whole of `frame` (then the frame is written as it is).
bool coversFrame(const Tile& region, const Image& frame);

// The image as written: the frame with everything outside `region` black (alpha 0), or with
// `crop` the region alone.
Image outputImage(const Image& frame, const Tile& region, bool crop);

// The state a render starts from: with --continue and a state file beside OUT, its finished
// tiles and their pixels (throws std::runtime_error if the state belongs to another scene,
// file version, names or options); else no tile finished. Says on stderr which, with
// --continue, unless -q.
RenderState startingState(const Evaluation& evaluation, const NamedValues& names, const RenderOptions& options,
                          const Tile& region, const TileRenderer& renderer, int wantedTiles);

// The same, but with no frame made when no state is continued from: the state's image is
// then empty (0x0), and tiles empty.
RenderState continuedState(const Evaluation& evaluation, const NamedValues& names, const RenderOptions& options,
                           const Tile& region, int wantedTiles);

// The tiles of `wanted` not in `finished`, in `wanted`'s order.
std::vector<int> tilesLeft(const std::vector<int>& wanted, const std::vector<int>& finished);

// Renders the scene `evaluation` made (evaluated with `names` bound) and writes
// options.output (and on an interrupt the state file); returns the exit status (0, or
// interruptedExitStatus). Under -q no progress bar and no "wrote" line. Throws for errors, as
// the commands report them.
int renderToFile(const Evaluation& evaluation, const NamedValues& names, const RenderOptions& options);

// --frames: the range, checked against the command line (-D clock is refused: --frames sets
// it) and the first frame's output name against the options (checkRenderOutput). Throws
// UsageError.
FrameRange checkedFrameRange(const RenderOptions& options, const std::filesystem::path& output);

// With --continue, the frames of `range` already done, in order: each one's image (named from
// `output`) is written whole (it exists and has no state file beside it). Says so on stderr in
// one line (unless -q). The interrupted frame (with a state file) is not done: it is continued.
std::vector<int> finishedFrames(const RenderOptions& options, const std::filesystem::path& output,
                                const FrameRange& range);

// Renders the frames of `range` in turn, each with its clock (cli/frames.hpp), to the files
// `output` names (with --continue, a finished frame skipped); stops at the first frame that
// does not end with exit status 0 and returns that status.
int renderFrames(const RenderOptions& options, const std::filesystem::path& output, const FrameRange& range);

}  // namespace hillray::cli
