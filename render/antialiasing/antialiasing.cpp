#include "render/antialiasing/antialiasing.hpp"

#include "render/antialiasing/adaptive.hpp"
#include "render/antialiasing/filtered.hpp"
#include "render/antialiasing/pov_method1.hpp"
#include "render/antialiasing/pov_method2.hpp"
#include "render/antialiasing/stochastic.hpp"

#include <iterator>
#include <stdexcept>

namespace hillray {

AntialiasingMethod parseAntialiasingMethod(const std::string& name) {
  std::string known;
  for (size_t i = 0; i < std::size(antialiasingMethodNames); ++i) {
    if (name == antialiasingMethodNames[i]) return static_cast<AntialiasingMethod>(i);
    known += (i == 0 ? "" : ", ") + std::string(antialiasingMethodNames[i]);
  }
  throw std::invalid_argument("unknown antialiasing method '" + name + "' (known: " + known + ")");
}

int nominalSamplesPerPixel(const AntialiasingSettings& settings) {
  const int n = settings.samplesPerAxis;
  switch (settings.method) {
    case AntialiasingMethod::none:
      return 1;
    case AntialiasingMethod::grid:
    case AntialiasingMethod::jitter:
      return n * n;
    case AntialiasingMethod::random:
      return n;
    case AntialiasingMethod::pov1:
      return settings.depth * settings.depth + 1;
    case AntialiasingMethod::pov2: {
      const int side = (1 << (settings.depth - 1)) + 1;
      return side * side;
    }
    case AntialiasingMethod::adaptive:
      return (AdaptiveSampling::finestCellsPerPixelSide + 1) * (AdaptiveSampling::finestCellsPerPixelSide + 1);
  }
  return 1;
}

double defaultThreshold(AntialiasingMethod method) {
  return method == AntialiasingMethod::adaptive ? 0.05 : 0.3;
}

std::unique_ptr<Antialiaser> makeAntialiaser(const AntialiasingSettings& settings) {
  const ReconstructionFilter filter = parseReconstructionFilter(settings.filter);
  const double threshold = settings.threshold.value_or(defaultThreshold(settings.method));
  if (!filter.isPixelBox()) {
    switch (settings.method) {
      case AntialiasingMethod::grid:
      case AntialiasingMethod::jitter:
      case AntialiasingMethod::random:
        return std::make_unique<FilteredSupersampling>(settings, filter);
      default:
        throw std::invalid_argument("a reconstruction filter needs --aa grid, jitter or random");
    }
  }
  switch (settings.method) {
    case AntialiasingMethod::none:
      return std::make_unique<CentreSampling>();
    case AntialiasingMethod::grid:
      return std::make_unique<GridSupersampling>(settings.samplesPerAxis);
    case AntialiasingMethod::jitter:
      return std::make_unique<JitteredSupersampling>(settings.samplesPerAxis, settings.seed);
    case AntialiasingMethod::random:
      return std::make_unique<RandomSupersampling>(settings.samplesPerAxis, settings.seed);
    case AntialiasingMethod::pov1:
      return std::make_unique<PovMethod1>(threshold, settings.depth);
    case AntialiasingMethod::pov2:
      return std::make_unique<PovMethod2>(threshold, settings.depth);
    case AntialiasingMethod::adaptive:
      return std::make_unique<AdaptiveSampling>(threshold);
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
