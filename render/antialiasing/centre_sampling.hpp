#pragma once
// `--aa none`: one ray through each pixel centre, its colour the pixel's.

#include "render/antialiasing/antialiaser.hpp"

namespace hillray {

class CentreSampling final : public Antialiaser {
 public:
  void renderTile(const Tile& tile, const SampleTracer& trace, Image& image) const override;
};

}  // namespace hillray
