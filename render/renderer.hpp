#pragma once
// Renders a scene to a linear image, a set of tiles at a time: the frame is cut into numbered
// tiles, any set of them is handed out to worker threads, each traced with the chosen
// antialiasing method, and each finished tile is reported to the caller.
//
// A tile's pixels depend only on the scene, the settings and the tile, never on which other
// tiles are rendered, in which order, on how many threads or in which process: so a render may
// stop after some tiles and be finished later (`render --continue`), cover only the tiles of a
// region (`--region`), or be shared out tile by tile, and the image is the same.

#include "render/antialiasing/antialiasing.hpp"
#include "image/image.hpp"
#include "image/image_window.hpp"
#include "render/render_statistics.hpp"
#include "render/scene.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace hillray {

struct RenderSettings {
  int width = 640;
  int height = 480;
  AntialiasingSettings antialiasing;
  int threads = 0;  // 0: one per hardware thread
  bool shadows = true;                   // false (--no-shadows): lights are never occluded
  std::optional<int> maxRecursionDepth;  // --max-depth: overrides the scene's
  // Fill Image::alpha: per pixel the fraction of primary samples that met an object (with the
  // same antialiasing method and sample positions as the colours; a second pass that only
  // intersects, and is not counted in the statistics).
  bool alpha = false;
  // Trace through the instantiation with every effect compiled in, whatever the scene calls
  // for: for tests, which check that the choice of effects never changes the image.
  bool allEffectsPath = false;
  // renderScene only: if set, receives the render's statistics.
  RenderStatistics* statistics = nullptr;
  // renderScene only: called on the calling thread as tiles complete (tilesDone of
  // tilesTotal), at most ten times a second and once at the end.
  std::function<void(int tilesDone, int tilesTotal)> onProgress;
};

// POV-Ray's render block size (+BS default): method 1 antialiasing depends on block borders.
inline constexpr int tileSize = 32;

// The frame's tiles: tileSize squares from the top-left corner, row by row, the last column
// and row cut at the frame's edge. Tile i is the same rectangle in every render of a frame of
// this size, so its index names it across runs and processes.
std::vector<Tile> frameTiles(int width, int height);

// The indices (ascending) of the tiles that share at least one pixel with `region`.
std::vector<int> tilesMeeting(const std::vector<Tile>& tiles, const Tile& region);

// What the caller of TileRenderer::renderTiles hears and says while the tiles are rendered.
struct TileSetControl {
  // Called on the calling thread once for each finished tile, in the order they finish; the
  // tile's pixels are in the image by then (the other tiles may be half-written).
  std::function<void(int tileIndex)> onTileDone;
  // Polled on the calling thread before the first tile, after finished tiles and at least ten
  // times a second; once it returns true no further tile is started (those under way are
  // finished and reported).
  std::function<bool()> shouldStop;
};

// What TileRenderer::renderTiles throws when rendering a tile fails: the error's own message,
// and which tile it was (a distributed render names it: cli/distributed_render.hpp).
class TileFailure : public std::runtime_error {
 public:
  TileFailure(int tile, const std::string& what) : std::runtime_error(what), tile_(tile) {}
  int tile() const { return tile_; }

 private:
  int tile_;
};

// Where TileRenderer::renderTiles puts each finished tile when no frame of linear colour is
// kept (an 8- or 16-bit file's samples: image/quantised_frame.hpp). take is called on the
// worker thread that rendered the tile, concurrently for different tiles, and returns before
// the worker starts its next one: the pixels are the worker's own and are overwritten then.
class TileSink {
 public:
  virtual ~TileSink() = default;
  // Tile `index`'s colours (a window holding exactly the tile) and, when settings.alpha, its
  // alpha row by row (the tile's pixel count of values; empty otherwise). An exception thrown
  // here fails the tile as a rendering error does (TileFailure).
  virtual void take(int index, const ImageWindow& colours, std::span<const double> alpha) = 0;
};

class TileRenderer {
 public:
  // Prepares the camera, the intersector and the tracer once for every tile. Throws
  // std::invalid_argument for a non-positive size or a degenerate camera. `scene` must
  // outlive the renderer; settings.statistics and settings.onProgress are not used.
  TileRenderer(const Scene& scene, const RenderSettings& settings);
  ~TileRenderer();
  TileRenderer(const TileRenderer&) = delete;
  TileRenderer& operator=(const TileRenderer&) = delete;

  int width() const;
  int height() const;
  const std::vector<Tile>& tiles() const;  // frameTiles(width(), height())

  // A frame-sized image to render into: black, and with alpha 0 when settings.alpha.
  Image blankImage() const;

  // Renders tile `index` into `image` (frame-sized, as blankImage) on the calling thread.
  void renderTile(int index, Image& image);

  // Renders the tiles `indices` (each once) into `image` on settings.threads worker threads.
  // Returns the indices finished, in the order they finished: all of them unless
  // control.shouldStop said stop. Exceptions from the callbacks propagate after the workers
  // have stopped; a tile that fails to render is thrown as a TileFailure naming it.
  std::vector<int> renderTiles(std::span<const int> indices, Image& image,
                               const TileSetControl& control = {});

  // The same tiles, each rendered into a tile-sized buffer of its worker's (reused from tile to
  // tile) and handed to `sink` there: no frame-sized buffer is made. The pixels are, bit for bit,
  // those renderTiles writes into an Image.
  std::vector<int> renderTiles(std::span<const int> indices, TileSink& sink, const TileSetControl& control = {});

  // Rays traced so far (every kind), counted as tiles finish; safe to read during
  // renderTiles, from its callbacks.
  std::uint64_t raysTraced() const;

  // The statistics of every tile rendered so far; `seconds` is the time spent in renderTile
  // and renderTiles.
  RenderStatistics statistics() const;

 private:
  struct Context;
  std::unique_ptr<Context> context_;
};

// Renders every tile of the frame. Throws std::invalid_argument for a non-positive size or a
// degenerate camera.
Image renderScene(const Scene& scene, const RenderSettings& settings);

}  // namespace hillray
