#pragma once
// hillray's own adaptive antialiasing (`--aa adaptive`): one ray per pixel where the image is
// flat, and, where it is not, low-discrepancy samples added in rounds until the pixel's own
// error estimate falls below a target.
//
// 1. Every pixel of the tile, and of a one-pixel margin around it, is traced at its centre.
// 2. A pixel whose centre differs from any of its 8 neighbours' by at least `threshold` (POV-Ray's
//    metric: gamma-2.5-encoded |dr| + |dg| + |db|, render/antialiasing/pov_metric.hpp) is an edge
//    pixel; every other pixel keeps its single centre sample.
// 3. An edge pixel gets samples from the R2 low-discrepancy sequence (Roberts 2018: the 2D
//    Kronecker sequence of the plastic number), shifted per pixel by a hash of (seed, x, y)
//    so neighbouring pixels do not share patterns, in rounds of `roundSize`, up to
//    `maxSamples`. After each round the standard error of the pixel's mean (in the same
//    encoded space) is estimated from its samples; the pixel stops once that error is below
//    threshold / 4 (a quarter of a just-visible step, named below).
// The image is a pure function of the scene, the settings and the seed: thread count and
// tile order do not change it (the margin makes tile borders decide as interiors do).

#include "render/antialiasing.hpp"

namespace hillray {

class AdaptiveSampling final : public Antialiaser {
 public:
  // maxSamples >= 1 per pixel; threshold > 0.
  AdaptiveSampling(double threshold, int maxSamples, std::uint64_t seed);
  void renderTile(const Tile& tile, const SampleTracer& trace, Image& image) const override;

 private:
  double threshold_;
  int maxSamples_;
  std::uint64_t seed_;
};

}  // namespace hillray
