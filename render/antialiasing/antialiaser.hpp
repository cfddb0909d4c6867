#pragma once
// What every antialiasing method is: something that renders a tile of pixels from a tracer of
// camera rays. Methods work a tile at a time (not a pixel at a time) because POV-Ray's adaptive
// methods look at neighbouring pixels within a block, and a filter reaches into neighbouring
// pixels. The list of methods is antialiasing.hpp's.

#include "image/color.hpp"
#include "image/image.hpp"

#include <functional>

namespace hillray {

// A rectangle of pixels [x0, x1) x [y0, y1).
struct Tile {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// Traces the camera ray through continuous image position (x, y); pixel (i, j) covers
// [i, i+1] x [j, j+1], so its centre is (i + 0.5, j + 0.5).
using SampleTracer = std::function<Color(double x, double y)>;

class Antialiaser {
 public:
  virtual ~Antialiaser() = default;
  // Writes the colour of every pixel of `tile` into `image`. Called concurrently for
  // different tiles: implementations keep no mutable state, and a pixel's colour depends only
  // on the scene and the settings, never on the tile order or the thread.
  virtual void renderTile(const Tile& tile, const SampleTracer& trace, Image& image) const = 0;
};

}  // namespace hillray
