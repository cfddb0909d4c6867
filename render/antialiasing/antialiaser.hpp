#pragma once
// What every antialiasing method is: something that renders a tile of pixels from a tracer of
// camera rays. Methods work a tile at a time (not a pixel at a time) because POV-Ray's adaptive
// methods look at neighbouring pixels within a block, and a filter reaches into neighbouring
// pixels. The list of methods is antialiasing.hpp's.

#include "image/color.hpp"
#include "image/image_window.hpp"

#include <functional>
#include <span>

namespace hillray {

// A rectangle of pixels [x0, x1) x [y0, y1).
struct Tile {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// Traces the camera ray through continuous image position (x, y); pixel (i, j) covers
// [i, i+1] x [j, j+1], so its centre is (i + 0.5, j + 0.5).
using SampleTracer = std::function<Color(double x, double y)>;

// An image position to trace, for a batch.
struct SamplePosition {
  double x = 0.0, y = 0.0;
};

// Traces a batch of camera rays at once: colours[i] is, bit for bit, what the SampleTracer
// of the same render gives at positions[i] (the renderer sends a batch's camera rays through
// the scene in packets: render/intersection.hpp). colours has positions' size.
using SampleBatchTracer =
    std::function<void(std::span<const SamplePosition> positions, std::span<Color> colours)>;

class Antialiaser {
 public:
  virtual ~Antialiaser() = default;
  // Writes the colour of every pixel of `tile` into `image`, a window of the frame that holds
  // at least the tile (the whole frame, or the tile alone: image/image_window.hpp), and writes
  // no other pixel. Called concurrently for different tiles: implementations keep no mutable
  // state, and a pixel's colour depends only on the scene and the settings, never on the tile
  // order, the thread or the window's extent.
  virtual void renderTile(const Tile& tile, const SampleTracer& trace, ImageWindow image) const = 0;
  // The same pixels, the method handing batches of samples to `traceBatch` where it can; by
  // default it traces one sample at a time.
  virtual void renderTileInBatches(const Tile& tile, const SampleTracer& trace,
                                   const SampleBatchTracer& traceBatch, ImageWindow image) const {
    (void)traceBatch;
    renderTile(tile, trace, image);
  }
};

}  // namespace hillray
