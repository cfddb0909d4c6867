#pragma once
#include "render/antialiasing/antialiaser.hpp"

namespace hillray {

// POV-Ray 3.7's +AM1 with -J (tracetask.cpp, NonAdaptiveSupersamplingM1; povray-reference.md
// 4.3). Each tile is one POV-Ray block: the row above it and the column left of it are traced
// at their centres as references and never supersampled. Each pixel's centre is compared
// (pov_metric.hpp) with its left and top neighbours as they stand (possibly supersampled
// already); if either differs it is supersampled, and so is a differing in-block neighbour not
// supersampled yet. Supersampling adds an R x R grid (offsets -1/2 + 1/(2R) + k/R) to the
// centre sample and divides by R*R + 1.
class PovMethod1 final : public Antialiaser {
 public:
  PovMethod1(double threshold, int depth);
  void renderTile(const Tile& tile, const SampleTracer& trace, ImageWindow image) const override;
  // The same pixels: the centres (and references) traced first in batches of 4 x 4 pixels,
  // each supersampled pixel's R x R grid a batch.
  void renderTileInBatches(const Tile& tile, const SampleTracer& trace,
                           const SampleBatchTracer& traceBatch, ImageWindow image) const override;

 private:
  void render(const Tile& tile, const SampleTracer& trace, const SampleBatchTracer* traceBatch,
              ImageWindow image) const;

  double threshold_;
  int depth_;
};

}  // namespace hillray
