#include "render/antialiasing/centre_sampling.hpp"

namespace hillray {

void CentreSampling::renderTile(const Tile& tile, const SampleTracer& trace, Image& image) const {
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) image.at(x, y) = trace(x + 0.5, y + 0.5);
  }
}

}  // namespace hillray
