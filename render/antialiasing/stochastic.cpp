#include "render/antialiasing/stochastic.hpp"

#include "render/sample_hash.hpp"

#include <stdexcept>

namespace hillray {

JitteredSupersampling::JitteredSupersampling(int samplesPerAxis, std::uint64_t seed)
    : samplesPerAxis_(samplesPerAxis), seed_(seed) {
  if (samplesPerAxis < 1) throw std::invalid_argument("jitter antialiasing needs at least 1 sample");
}

void JitteredSupersampling::renderTile(const Tile& tile, const SampleTracer& trace,
                                       Image& image) const {
  const int n = samplesPerAxis_;
  const double step = 1.0 / n;
  const double weight = 1.0 / (static_cast<double>(n) * n);
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      Color sum(0.0);
      for (int sy = 0; sy < n; ++sy) {
        for (int sx = 0; sx < n; ++sx) {
          const auto sample = static_cast<std::uint32_t>(sy * n + sx);
          const double u = sampleUniform(seed_, x, y, sample, 0);
          const double v = sampleUniform(seed_, x, y, sample, 1);
          sum += trace(x + (sx + u) * step, y + (sy + v) * step);
        }
      }
      image.at(x, y) = sum * weight;
    }
  }
}

RandomSupersampling::RandomSupersampling(int samples, std::uint64_t seed)
    : samples_(samples), seed_(seed) {
  if (samples < 1) throw std::invalid_argument("random antialiasing needs at least 1 sample");
}

void RandomSupersampling::renderTile(const Tile& tile, const SampleTracer& trace,
                                     Image& image) const {
  const double weight = 1.0 / samples_;
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      Color sum(0.0);
      for (int s = 0; s < samples_; ++s) {
        const auto sample = static_cast<std::uint32_t>(s);
        sum += trace(x + sampleUniform(seed_, x, y, sample, 0),
                     y + sampleUniform(seed_, x, y, sample, 1));
      }
      image.at(x, y) = sum * weight;
    }
  }
}

}  // namespace hillray
