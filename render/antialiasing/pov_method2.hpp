#pragma once
#include "render/antialiasing/antialiaser.hpp"

namespace hillray {

// POV-Ray 3.7's +AM2 with -J (tracetask.cpp, AdaptiveSupersamplingM2 and SubdivideOnePixel;
// povray-reference.md 4.4). The corners of every pixel of the tile are traced once (shared
// within the tile); each pixel is subdivided with level R - 1: if the level is positive and
// any of the 6 pairs of its 4 corners differ (pov_metric.hpp), the edge midpoints and centre
// not yet in the pixel's buffer are traced and each quadrant recurses with level - 1. A leaf
// (and a pixel never subdivided) is the mean of its 4 corners.
class PovMethod2 final : public Antialiaser {
 public:
  PovMethod2(double threshold, int depth);
  void renderTile(const Tile& tile, const SampleTracer& trace, ImageWindow image) const override;

 private:
  double threshold_;
  int depth_;
};

}  // namespace hillray
