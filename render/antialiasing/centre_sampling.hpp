#pragma once
// `--aa none`: one ray through each pixel centre, its colour the pixel's. Rendered in batches,
// the camera rays of a 4 x 4 block of pixels go through the scene as one packet.

#include "render/antialiasing/antialiaser.hpp"

namespace hillray {

class CentreSampling final : public Antialiaser {
 public:
  void renderTile(const Tile& tile, const SampleTracer& trace, ImageWindow image) const override;
  // The tile's pixels in blocks of batchSide x batchSide, one batch each.
  void renderTileInBatches(const Tile& tile, const SampleTracer& trace,
                           const SampleBatchTracer& traceBatch, ImageWindow image) const override;

  static constexpr int batchSide = 4;
};

}  // namespace hillray
