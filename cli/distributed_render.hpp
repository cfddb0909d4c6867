#pragma once
// `hillray render` shared between the ranks of an MPI job (mpirun -np N, srun): the same
// image, byte for byte, as one process makes, from any number of ranks.
//
//   1. Rank 0 loads the scene and sends it, with every file it read, to the other ranks
//      (cluster/scene_bundle.hpp): the ranks need not share a file system, and all of them
//      render the very bytes rank 0 read, even if a file is edited while the job starts.
//   2. Tiles are dealt by rank 0 on request (cluster/tile_dealer.hpp), a few at a time (as
//      many as the asking rank has threads), and each rank asks for its next tiles while it
//      renders the last ones; rank 0 renders tiles too, on threads of its own, while its main
//      thread answers the others.
//   3. Each finished tile comes back to rank 0 as the renderer's float64 pixels
//      (cluster/tile_messages.hpp); rank 0 shows the progress of all ranks and writes OUT
//      once, atomically, when every tile is in.
//
// If a rank fails (an error in a tile, a scene it cannot load) or the job is stopped (Ctrl-C,
// SIGTERM: what mpirun and Slurm send when a rank dies or the job is cancelled), rank 0 names
// the rank and its tiles, writes no OUT, and keeps the finished tiles in OUT.hillray-state,
// from which the same command with --continue (distributed or not) finishes the image.

#include "cli/commands.hpp"
#include "cli/frames.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace hillray::cli {

// Why `render` should be distributed: "--distributed", or the launcher's variable
// (cluster/mpi_launch.hpp); none for a plain render.
std::optional<std::string> distributedLaunch(const RenderOptions& options);

// --frames A:B under mpirun: the frames are rendered one after another, each frame's tiles
// shared between the ranks as a single image's are (rank 0 evaluates the frame's scene, with
// its clock, and sends it and its files to the others; it writes each frame's file when its
// last tile is in). With --continue a finished frame is skipped and the interrupted one
// continued, as in one process; a failure or a signal ends the job at that frame, and no
// later frame is started.
struct FramesToRender {
  std::filesystem::path output;  // the -o name, with or without a frame number (cli/frames.hpp)
  FrameRange range;
};

// The exit status of a rank's part of the job: rank 0's is the job's (0; 1 for an error,
// naming the rank and the tile; interruptedExitStatus when stopped by a signal); the other
// ranks end with 0 once they have told rank 0 whatever went wrong with them. Throws what
// renderCommand reports (a scene error on rank 0, MPI not built in).
// options.output is the image's file (frames: none, each frame's file is named from
// frames->output).
int distributedRender(const RenderOptions& options, const std::optional<FramesToRender>& frames);

}  // namespace hillray::cli
