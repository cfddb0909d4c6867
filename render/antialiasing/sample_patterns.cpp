#include "render/antialiasing/sample_patterns.hpp"

#include "render/sample_hash.hpp"

namespace hillray {

void gridSamples(int n, std::uint64_t, int x, int y, std::vector<SamplePoint>& points) {
  points.clear();
  const double step = 1.0 / n;
  for (int sy = 0; sy < n; ++sy) {
    for (int sx = 0; sx < n; ++sx) points.push_back({x + (sx + 0.5) * step, y + (sy + 0.5) * step});
  }
}

void jitterSamples(int n, std::uint64_t seed, int x, int y, std::vector<SamplePoint>& points) {
  points.clear();
  const double step = 1.0 / n;
  for (int sy = 0; sy < n; ++sy) {
    for (int sx = 0; sx < n; ++sx) {
      const auto sample = static_cast<std::uint32_t>(sy * n + sx);
      points.push_back({x + (sx + sampleUniform(seed, x, y, sample, 0)) * step,
                        y + (sy + sampleUniform(seed, x, y, sample, 1)) * step});
    }
  }
}

void randomSamples(int n, std::uint64_t seed, int x, int y, std::vector<SamplePoint>& points) {
  points.clear();
  for (int s = 0; s < n; ++s) {
    const auto sample = static_cast<std::uint32_t>(s);
    points.push_back({x + sampleUniform(seed, x, y, sample, 0), y + sampleUniform(seed, x, y, sample, 1)});
  }
}

}  // namespace hillray
