#include "render/antialiasing.hpp"

#include <stdexcept>

namespace hillray {

AntialiasingMethod parseAntialiasingMethod(const std::string& name) {
  if (name == "none") return AntialiasingMethod::none;
  if (name == "grid") return AntialiasingMethod::grid;
  throw std::invalid_argument("unknown antialiasing method '" + name + "' (known: none, grid)");
}

std::unique_ptr<Antialiaser> makeAntialiaser(const AntialiasingSettings& settings) {
  switch (settings.method) {
    case AntialiasingMethod::none:
      return std::make_unique<CentreSampling>();
    case AntialiasingMethod::grid:
      return std::make_unique<GridSupersampling>(settings.samplesPerAxis);
  }
  throw std::invalid_argument("unknown antialiasing method");
}

void CentreSampling::renderTile(const Tile& tile, const SampleTracer& trace, Image& image) const {
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) image.at(x, y) = trace(x + 0.5, y + 0.5);
  }
}

GridSupersampling::GridSupersampling(int samplesPerAxis) : samplesPerAxis_(samplesPerAxis) {
  if (samplesPerAxis < 1) throw std::invalid_argument("grid antialiasing needs at least 1 sample");
}

void GridSupersampling::renderTile(const Tile& tile, const SampleTracer& trace,
                                   Image& image) const {
  const int n = samplesPerAxis_;
  const double step = 1.0 / n;
  const double weight = 1.0 / (static_cast<double>(n) * n);
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      Color sum(0.0);
      for (int sy = 0; sy < n; ++sy) {
        for (int sx = 0; sx < n; ++sx) {
          sum += trace(x + (sx + 0.5) * step, y + (sy + 0.5) * step);
        }
      }
      image.at(x, y) = sum * weight;
    }
  }
}

}  // namespace hillray
