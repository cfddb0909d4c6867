#pragma once
// The messages of a distributed render (cli/distributed_render.cpp), their tags and bytes.
//
//   worker -> rank 0   workRequest  int32 count              "give me up to count tiles"
//   rank 0 -> worker   work         int32 n, n x int32 tile   the tiles; none: the frame is done
//   worker -> rank 0   tileDone     int32 tile, uint64 rays so far on this rank, then the
//                                   tile's pixels row by row: r g b (and alpha) as float64
//   worker -> rank 0   failed       int32 tile (-1: before any tile), text: what went wrong
//   worker -> rank 0   stopping     (empty) this rank was sent SIGINT or SIGTERM
//   worker -> rank 0   statistics   the rank's counters, render seconds and tiles
//   rank 0 -> worker   stop         (empty) render nothing more and end
//   worker -> rank 0   stopped      (empty) the answer to stop: nothing more comes from me
//                                   (rank 0 receives until then, so no send is left hanging)
//
// A tile's pixels travel as the renderer's own float64 values, so the image rank 0 assembles
// holds exactly the numbers a single process computes and is quantised once, at the end.

#include "image/image.hpp"
#include "render/antialiasing/antialiaser.hpp"
#include "render/render_statistics.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hillray::cluster {

// trialDone is `hillray accuracy`'s: a trial's result (cli/accuracy/distributed_accuracy.cpp),
// dealt as `work` with the trial's number for a tile's.
enum class Tag : int { workRequest = 1, work, tileDone, failed, stopping, statistics, stop, stopped, trialDone };

std::string encodeCount(int count);
int decodeCount(const std::string& bytes);

std::string encodeTileList(const std::vector<int>& tiles);
std::vector<int> decodeTileList(const std::string& bytes);

// `tile` (frame tile `index`) of `image`, with alpha when the image has it.
std::string encodeTileDone(int index, const Tile& tile, const Image& image, std::uint64_t raysSoFar);
struct TileDoneHeader {
  int index = -1;
  std::uint64_t raysSoFar = 0;
};
TileDoneHeader decodeTileDoneHeader(const std::string& bytes);
// Copies the pixels of a tileDone message into `image` at frame tile `tiles[index]`; throws
// std::runtime_error for a tile that is not the frame's or a message of the wrong size.
void applyTileDone(const std::string& bytes, const std::vector<Tile>& tiles, Image& image);

struct Failure {
  int tile = -1;
  std::string what;
};
std::string encodeFailure(const Failure& failure);
Failure decodeFailure(const std::string& bytes);

struct RankStatistics {
  ThreadCounters counters;
  double seconds = 0.0;         // in the renderer
  double waitingSeconds = 0.0;  // waiting for tiles (from asking to having them)
  double sendingSeconds = 0.0;  // sending finished tiles
  int tiles = 0;
};
std::string encodeRankStatistics(const RankStatistics& statistics);
RankStatistics decodeRankStatistics(const std::string& bytes);

}  // namespace hillray::cluster
