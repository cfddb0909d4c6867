#include "render/antialiasing/centre_sampling.hpp"

#include <algorithm>
#include <cstddef>

namespace hillray {

void CentreSampling::renderTile(const Tile& tile, const SampleTracer& trace, ImageWindow image) const {
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) image.at(x, y) = trace(x + 0.5, y + 0.5);
  }
}

void CentreSampling::renderTileInBatches(const Tile& tile, const SampleTracer&,
                                         const SampleBatchTracer& traceBatch, ImageWindow image) const {
  SamplePosition positions[batchSide * batchSide];
  Color colours[batchSide * batchSide];
  for (int by = tile.y0; by < tile.y1; by += batchSide) {
    for (int bx = tile.x0; bx < tile.x1; bx += batchSide) {
      const int x1 = std::min(bx + batchSide, tile.x1), y1 = std::min(by + batchSide, tile.y1);
      std::size_t n = 0;
      for (int y = by; y < y1; ++y)
        for (int x = bx; x < x1; ++x) positions[n++] = SamplePosition{x + 0.5, y + 0.5};
      traceBatch(std::span<const SamplePosition>(positions, n), std::span<Color>(colours, n));
      n = 0;
      for (int y = by; y < y1; ++y)
        for (int x = bx; x < x1; ++x) image.at(x, y) = colours[n++];
    }
  }
}

}  // namespace hillray
