#include "cluster/tile_messages.hpp"

#include "cluster/byte_stream.hpp"

#include <stdexcept>
#include <type_traits>

namespace hillray::cluster {

static_assert(std::is_trivially_copyable_v<ThreadCounters>);

std::string encodeCount(int count) {
  ByteWriter out;
  out.put<std::int32_t>(count);
  return out.take();
}

int decodeCount(const std::string& bytes) {
  ByteReader in(bytes, "work request");
  const int count = in.get<std::int32_t>();
  in.finish();
  return count;
}

std::string encodeTileList(const std::vector<int>& tiles) {
  ByteWriter out;
  out.put<std::int32_t>(static_cast<std::int32_t>(tiles.size()));
  for (const int tile : tiles) out.put<std::int32_t>(tile);
  return out.take();
}

std::vector<int> decodeTileList(const std::string& bytes) {
  ByteReader in(bytes, "work");
  const int count = in.get<std::int32_t>();
  if (count < 0 || static_cast<std::size_t>(count) * 4 != in.left()) throw std::runtime_error("a malformed work message");
  std::vector<int> tiles(static_cast<std::size_t>(count));
  for (int& tile : tiles) tile = in.get<std::int32_t>();
  return tiles;
}

std::string encodeTileDone(int index, const Tile& tile, const Image& image, std::uint64_t raysSoFar) {
  ByteWriter out;
  out.put<std::int32_t>(index);
  out.put<std::uint64_t>(raysSoFar);
  const bool alpha = !image.alpha.empty();
  for (int y = tile.y0; y < tile.y1; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * image.width;
    out.putRaw(&image.pixels[row + tile.x0], sizeof(Color) * static_cast<std::size_t>(tile.x1 - tile.x0));
    if (alpha) out.putRaw(&image.alpha[row + tile.x0], sizeof(double) * static_cast<std::size_t>(tile.x1 - tile.x0));
  }
  return out.take();
}

TileDoneHeader decodeTileDoneHeader(const std::string& bytes) {
  ByteReader in(bytes, "tile");
  TileDoneHeader header;
  header.index = in.get<std::int32_t>();
  header.raysSoFar = in.get<std::uint64_t>();
  return header;
}

void applyTileDone(const std::string& bytes, const std::vector<Tile>& tiles, Image& image) {
  static_assert(sizeof(Color) == 3 * sizeof(double));
  ByteReader in(bytes, "tile");
  const int index = in.get<std::int32_t>();
  in.get<std::uint64_t>();
  if (index < 0 || static_cast<std::size_t>(index) >= tiles.size()) {
    throw std::runtime_error("a tile message names tile " + std::to_string(index) + ", not a tile of the frame");
  }
  const Tile& tile = tiles[static_cast<std::size_t>(index)];
  const bool alpha = !image.alpha.empty();
  const std::size_t width = static_cast<std::size_t>(tile.x1 - tile.x0);
  const std::size_t perPixel = sizeof(Color) + (alpha ? sizeof(double) : 0);
  if (in.left() != perPixel * width * static_cast<std::size_t>(tile.y1 - tile.y0)) {
    throw std::runtime_error("a malformed tile message (tile " + std::to_string(index) + ")");
  }
  for (int y = tile.y0; y < tile.y1; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * image.width;
    in.getRaw(&image.pixels[row + tile.x0], sizeof(Color) * width);
    if (alpha) in.getRaw(&image.alpha[row + tile.x0], sizeof(double) * width);
  }
}

std::string encodeFailure(const Failure& failure) {
  ByteWriter out;
  out.put<std::int32_t>(failure.tile);
  out.putText(failure.what);
  return out.take();
}

Failure decodeFailure(const std::string& bytes) {
  ByteReader in(bytes, "failure");
  Failure failure;
  failure.tile = in.get<std::int32_t>();
  failure.what = in.getText();
  in.finish();
  return failure;
}

std::string encodeRankStatistics(const RankStatistics& statistics) {
  ByteWriter out;
  out.put(statistics.counters);
  out.put(statistics.seconds);
  out.put(statistics.waitingSeconds);
  out.put(statistics.sendingSeconds);
  out.put<std::int32_t>(statistics.tiles);
  return out.take();
}

RankStatistics decodeRankStatistics(const std::string& bytes) {
  ByteReader in(bytes, "statistics");
  RankStatistics statistics;
  statistics.counters = in.get<ThreadCounters>();
  statistics.seconds = in.get<double>();
  statistics.waitingSeconds = in.get<double>();
  statistics.sendingSeconds = in.get<double>();
  statistics.tiles = in.get<std::int32_t>();
  in.finish();
  return statistics;
}

}  // namespace hillray::cluster
