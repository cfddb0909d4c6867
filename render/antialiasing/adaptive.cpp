#include "render/antialiasing/adaptive.hpp"

#include "render/sample_hash.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>

namespace hillray {
namespace {

// A cell inside an edge pixel is split while the error it could add to its pixel (its
// corners' spread times its share of the pixel's area) is at least this share of the
// threshold. Measured with bench/antialiasing_bench on examples/showcase.sdl: 0.25 and 1 give
// points on the same error-against-time curve as 0.5 (they trade error for time as a different
// threshold would), so the threshold alone is the one knob.
constexpr double cellErrorShareOfThreshold = 0.5;

// The range of colours seen, as the output shows them: clamped to [0, 1] (a highlight brighter
// than white differs from white by nothing visible). Single precision: it only decides where to
// sample, and keeps the cells small.
struct ColourRange {
  glm::vec3 lo = glm::vec3(std::numeric_limits<float>::infinity());
  glm::vec3 hi = glm::vec3(-std::numeric_limits<float>::infinity());

  void add(const Color& c) {
    const glm::vec3 shown = glm::clamp(glm::vec3(c), 0.0f, 1.0f);
    lo = glm::min(lo, shown);
    hi = glm::max(hi, shown);
  }
  // The largest channel difference (0 while empty).
  double spread() const {
    const glm::vec3 range = glm::max(hi - lo, glm::vec3(0.0f));
    return std::max(range.r, std::max(range.g, range.b));
  }
};

// The tile's sample points on a lattice of `scale` cells per pixel side (a power of two),
// each traced at most once: neighbouring pixels and cells share the points on their common
// borders. Pixel corners, which every pixel needs, are held in a dense array. The other points
// are held in an open-addressing hash table, so memory follows the points traced: a dense
// lattice of the whole tile would be 8 MB at 16 cells per pixel, where a tile of the showcase
// traces a few thousand points. Each pixel's points start their probes in one window of 256
// consecutive slots (a hash of the pixel plus the point's place in it), so they stay within a
// few kilobytes of each other. The storage is reused from tile to tile (TileStorage); a stamp
// per slot says whether it belongs to the current tile, so the table is never cleared.
class SampleLattice {
  using Key = std::uint32_t;  // the point's lattice coordinates from the tile's corner, 16 bits each
  struct Slot {
    Key key = 0;
    std::uint32_t stamp = 0;
    Color colour;
  };
  struct Table {
    std::vector<Slot> slots = std::vector<Slot>(initialSlots);
    std::uint32_t stamp = 0;
    size_t used = 0;
  };
  static constexpr size_t initialSlots = 4096;  // a power of two

 public:
  struct Storage {
    std::vector<Color> corners;
    std::vector<char> cornerTraced;
    Table table;
    size_t byteSize() const {
      return corners.capacity() * sizeof(Color) + cornerTraced.capacity() + table.slots.capacity() * sizeof(Slot);
    }
  };

  SampleLattice(const Tile& tile, int scale, Storage& storage)
      : scale_(scale), x0_(tile.x0), y0_(tile.y0), cornersPerRow_(tile.x1 - tile.x0 + 1),
        storage_(storage) {
    if ((tile.x1 - tile.x0 + 1) * scale > 0xffff || (tile.y1 - tile.y0 + 1) * scale > 0xffff) {
      throw std::invalid_argument("adaptive antialiasing: tile too large for its lattice keys");
    }
    storage_.corners.resize(size_t(cornersPerRow_) * (tile.y1 - tile.y0 + 1));
    storage_.cornerTraced.assign(storage_.corners.size(), 0);
    Table& table = storage_.table;
    if (++table.stamp == 0) {  // the counter wrapped: forget every old stamp
      for (Slot& slot : table.slots) slot.stamp = 0;
      table.stamp = 1;
    }
    table.used = 0;
  }

  // The colour at lattice point (gx, gy) (lattice units from the image's origin; on the tile or
  // inside it), or null if it has not been traced. The pointer lasts until the next insert.
  const Color* find(int gx, int gy) const {
    if (isCorner(gx, gy)) {
      const size_t i = cornerIndex(gx, gy);
      return storage_.cornerTraced[i] ? &storage_.corners[i] : nullptr;
    }
    const Slot& slot = *slotFor(key(gx, gy));
    return slot.stamp == storage_.table.stamp ? &slot.colour : nullptr;
  }

  // Stores the colour traced at a point not yet in the lattice.
  void insert(int gx, int gy, const Color& colour) {
    if (isCorner(gx, gy)) {
      const size_t i = cornerIndex(gx, gy);
      storage_.corners[i] = colour;
      storage_.cornerTraced[i] = 1;
      return;
    }
    Table& table = storage_.table;
    if (2 * (table.used + 1) > table.slots.size()) grow();
    *slotFor(key(gx, gy)) = Slot{key(gx, gy), table.stamp, colour};
    ++table.used;
  }

 private:
  bool isCorner(int gx, int gy) const { return ((gx | gy) & (scale_ - 1)) == 0; }
  size_t cornerIndex(int gx, int gy) const {
    return size_t(gy / scale_ - y0_) * cornersPerRow_ + size_t(gx / scale_ - x0_);
  }
  Key key(int gx, int gy) const {
    return (Key(gy - y0_ * scale_) << 16) | Key(gx - x0_ * scale_);
  }

  // The slot holding `key` for this tile, or the free (stale) slot where it would go. The
  // probe starts in its pixel's window: a hash of the pixel plus the point's place in it.
  Slot* slotFor(Key key) const {
    Table& table = storage_.table;
    const size_t mask = table.slots.size() - 1;
    const int lx = int(key & 0xffff), ly = int(key >> 16);
    const std::uint64_t pixel = (std::uint64_t(ly / scale_) << 32) | std::uint64_t(lx / scale_);
    const size_t place = size_t(ly % scale_) * scale_ + size_t(lx % scale_);
    for (size_t i = (splitMix64(pixel) + place) & mask;; i = (i + 1) & mask) {
      Slot& slot = table.slots[i];
      if (slot.stamp != table.stamp || slot.key == key) return &slot;
    }
  }

  void grow() {
    Table& table = storage_.table;
    std::vector<Slot> old(table.slots.size() * 2);
    old.swap(table.slots);
    for (const Slot& slot : old) {
      if (slot.stamp == table.stamp) *slotFor(slot.key) = slot;
    }
  }

  int scale_, x0_, y0_, cornersPerRow_;
  Storage& storage_;
};

// One square of a pixel's quadtree (the pixel itself at the root).
struct Cell {
  static constexpr std::uint32_t noChildren = 0;  // cell 0 is a pixel, never anyone's child
  // Points traced on its edges between its corners are remembered, so that its children can be
  // told of them when it splits: the first few by position; of more, only that there were.
  static constexpr int rememberedEdgePoints = 2;

  Cell(int gx, int gy, int side) : gx(gx), gy(gy), side(side) {}
  bool hasCorner(int x, int y) const { return (x == gx || x == gx + side) && (y == gy || y == gy + side); }
  bool hasOnBoundary(int x, int y) const {
    return x >= gx && x <= gx + side && y >= gy && y <= gy + side &&
           (x == gx || x == gx + side || y == gy || y == gy + side);
  }

  int gx, gy;  // upper-left lattice point
  int side;    // in lattice units; a pixel's is finestCellsPerPixelSide
  // The four children are consecutive: upper left, upper right, lower left, lower right.
  std::uint32_t firstChild = noChildren;
  ColourRange boundary;  // the colours traced on its boundary
  std::int32_t edgePoints[rememberedEdgePoints][2] = {};
  std::uint8_t edgePointCount = 0;  // above rememberedEdgePoints: search the edges
  bool pending = false;
};

// What one tile's sampling needs in memory: the lattice's points and the cells.
struct TileStorage {
  SampleLattice::Storage lattice;
  std::vector<Cell> cells;
  std::vector<std::uint32_t> pending;  // the work list
};

// A tile takes its storage from a process-wide pool and gives it back when done, so memory that
// one busy tile had to fault in serves the next tiles, threads and renders. (Worker threads
// live for one render, so storage kept per thread would be faulted in again by every render; on
// this project's machine that cost a tenth of a small render's time.) The pool holds one
// storage per tile ever rendered at the same time (per worker thread, in practice), for the
// rest of the process; a storage that grew past `keptBytes` (a tile refined to the finest
// cells almost everywhere can take tens of megabytes) is freed instead of kept.
class PooledTileStorage {
 public:
  PooledTileStorage() {
    Pool& pool = thePool();
    const std::lock_guard lock(pool.mutex);
    if (pool.free.empty()) {
      storage_ = std::make_unique<TileStorage>();
      // Room for every storage there is, so giving one back never allocates (nor throws).
      pool.free.reserve(++pool.storages);
    } else {
      storage_ = std::move(pool.free.back());
      pool.free.pop_back();
    }
  }
  ~PooledTileStorage() {
    Pool& pool = thePool();
    const std::lock_guard lock(pool.mutex);
    if (bytes(*storage_) <= keptBytes) {
      pool.free.push_back(std::move(storage_));
    } else {
      --pool.storages;  // freed with storage_
    }
  }
  PooledTileStorage(const PooledTileStorage&) = delete;
  PooledTileStorage& operator=(const PooledTileStorage&) = delete;

  TileStorage& operator*() const { return *storage_; }

 private:
  static constexpr size_t keptBytes = 4u << 20;
  struct Pool {
    std::mutex mutex;
    std::vector<std::unique_ptr<TileStorage>> free;
    size_t storages = 0;  // in use and free
  };
  static Pool& thePool() {
    static Pool pool;
    return pool;
  }
  static size_t bytes(const TileStorage& storage) {
    return storage.lattice.byteSize() + storage.cells.capacity() * sizeof(Cell) +
           storage.pending.capacity() * sizeof(std::uint32_t);
  }
  std::unique_ptr<TileStorage> storage_;
};

// The cells of one tile: a quadtree per pixel, each leaf knowing the range of the colours at its
// corners and at every other point traced on its boundary (by a neighbouring cell, in this pixel
// or the next, splitting along their common edge; those traced before the leaf was made are
// passed on from its parent). A leaf splits when that range
// times its share of the pixel reaches the tolerance (a pixel: when the range reaches the
// threshold); splitting traces new points, which widen the ranges of the leaves they touch,
// which may split in turn. The work list is taken in a fixed order (last in, first out, from
// the corners' raster order), so the result is a pure function of the tile.
class TileCells {
 public:
  TileCells(const Tile& tile, const SampleTracer& trace, double threshold, double cellTolerance,
            TileStorage& storage)
      : tile_(tile), width_(tile.x1 - tile.x0), trace_(trace), lattice_(tile, scale, storage.lattice),
        threshold_(threshold), cellTolerance_(cellTolerance), cells_(storage.cells),
        pending_(storage.pending) {
    cells_.clear();
    pending_.clear();
    const size_t pixels = size_t(width_) * (tile.y1 - tile.y0);
    cells_.reserve(4 * pixels);
    for (int y = tile.y0; y < tile.y1; ++y) {
      for (int x = tile.x0; x < tile.x1; ++x) cells_.emplace_back(x * scale, y * scale, scale);
    }
    // Every corner first, then each pixel hears of its four (all pixels are leaves yet).
    for (int gy = tile.y0 * scale; gy <= tile.y1 * scale; gy += scale) {
      for (int gx = tile.x0 * scale; gx <= tile.x1 * scale; gx += scale) {
        lattice_.insert(gx, gy, trace_(double(gx) / scale, double(gy) / scale));
      }
    }
    for (std::uint32_t index = 0; index < pixels; ++index) {
      const Cell& pixel = cells_[index];
      for (int corner = 0; corner < 4; ++corner) {
        const int gx = pixel.gx + (corner & 1) * scale, gy = pixel.gy + (corner >> 1) * scale;
        tell(index, gx, gy, *lattice_.find(gx, gy));
      }
    }
  }

  // Splits cells until none is left to split.
  void refine() {
    while (!pending_.empty()) {
      const std::uint32_t index = pending_.back();
      pending_.pop_back();
      split(index);
    }
  }

  // The mean colour of pixel (x, y): its leaves' corner means, weighted by area.
  Color pixel(int x, int y) const { return mean(std::uint32_t(y - tile_.y0) * width_ + (x - tile_.x0)); }

 private:
  static constexpr int scale = AdaptiveSampling::finestCellsPerPixelSide;
  static constexpr std::uint32_t noChildren = Cell::noChildren;

  bool wantsSplit(const Cell& cell) const {
    if (cell.side == 1 || cell.firstChild != noChildren) return false;
    const double contrast = cell.boundary.spread();
    if (cell.side == scale) return contrast >= threshold_;
    const double shareOfPixel = double(cell.side * cell.side) / double(scale * scale);
    return contrast * shareOfPixel >= cellTolerance_;
  }

  // Tells leaf `index` of the colour traced at lattice point (gx, gy), on its boundary.
  void tell(std::uint32_t index, int gx, int gy, const Color& colour) {
    Cell& cell = cells_[index];
    cell.boundary.add(colour);
    if (!cell.hasCorner(gx, gy)) {
      if (cell.edgePointCount < Cell::rememberedEdgePoints) {
        cell.edgePoints[cell.edgePointCount][0] = gx;
        cell.edgePoints[cell.edgePointCount][1] = gy;
      }
      if (cell.edgePointCount <= Cell::rememberedEdgePoints) ++cell.edgePointCount;
    }
    if (!cell.pending && wantsSplit(cell)) {
      cell.pending = true;
      pending_.push_back(index);
    }
  }

  // The leaf holding the finest lattice cell whose upper-left point is (gx, gy), if that cell
  // lies in the tile.
  std::optional<std::uint32_t> leafAt(int gx, int gy) const {
    if (gx < tile_.x0 * scale || gy < tile_.y0 * scale || gx >= tile_.x1 * scale || gy >= tile_.y1 * scale) {
      return std::nullopt;
    }
    std::uint32_t index = std::uint32_t(gy / scale - tile_.y0) * width_ + std::uint32_t(gx / scale - tile_.x0);
    while (cells_[index].firstChild != noChildren) {
      const Cell& cell = cells_[index];
      const int half = cell.side / 2;
      index = cell.firstChild + (gx >= cell.gx + half ? 1 : 0) + (gy >= cell.gy + half ? 2 : 0);
    }
    return index;
  }

  // Traces lattice point (gx, gy), not traced before, and tells every leaf it lies on.
  void traceAndTell(int gx, int gy) {
    const Color colour = trace_(double(gx) / scale, double(gy) / scale);
    lattice_.insert(gx, gy, colour);
    const std::optional<std::uint32_t> touched[4] = {leafAt(gx, gy), leafAt(gx - 1, gy),
                                                     leafAt(gx, gy - 1), leafAt(gx - 1, gy - 1)};
    for (int i = 0; i < 4; ++i) {
      if (!touched[i] || std::find(touched, touched + i, touched[i]) != touched + i) continue;
      tell(*touched[i], gx, gy, colour);
    }
  }

  void split(std::uint32_t index) {
    const Cell parent = cells_[index];
    const int half = parent.side / 2;
    const std::uint32_t first = std::uint32_t(cells_.size());
    for (int child = 0; child < 4; ++child) {
      cells_.emplace_back(parent.gx + (child & 1) * half, parent.gy + (child >> 1) * half, half);
    }
    cells_[index].firstChild = first;
    // The children's corners on a 3 x 3 grid. A point traced now tells every leaf it touches
    // (the children and their neighbours); one traced before (the parent's corners, and points
    // a neighbour traced) tells the children only (the neighbours have heard of it).
    for (int j = 0; j <= 2; ++j) {
      for (int i = 0; i <= 2; ++i) {
        const int gx = parent.gx + i * half, gy = parent.gy + j * half;
        const Color* known = lattice_.find(gx, gy);
        if (!known) {
          traceAndTell(gx, gy);
          continue;
        }
        const Color colour = *known;
        for (int child = 0; child < 4; ++child) {
          const int ci = i - (child & 1), cj = j - (child >> 1);  // the point's corner of the child
          if (ci >= 0 && ci <= 1 && cj >= 0 && cj <= 1) tell(first + child, gx, gy, colour);
        }
      }
    }
    // Points a neighbour traced on the parent's edges, between the 3 x 3: the children on whose
    // edges they lie must hear of them too.
    if (parent.edgePointCount > Cell::rememberedEdgePoints) {
      for (int k = 1; k < parent.side; ++k) {
        if (k == half) continue;  // a child's corner, told above
        tellChildrenOfEdgePoint(first, parent.gx + k, parent.gy);
        tellChildrenOfEdgePoint(first, parent.gx + k, parent.gy + parent.side);
        tellChildrenOfEdgePoint(first, parent.gx, parent.gy + k);
        tellChildrenOfEdgePoint(first, parent.gx + parent.side, parent.gy + k);
      }
    } else {
      for (int k = 0; k < parent.edgePointCount; ++k) {
        tellChildrenOfEdgePoint(first, parent.edgePoints[k][0], parent.edgePoints[k][1]);
      }
    }
  }

  // If lattice point (gx, gy), on the edge of the cell whose children begin at `first`, has been
  // traced, tells the children on whose boundary it lies (it is none's corner).
  void tellChildrenOfEdgePoint(std::uint32_t first, int gx, int gy) {
    const Color* known = lattice_.find(gx, gy);
    if (!known) return;
    const Color colour = *known;
    for (std::uint32_t child = first; child < first + 4; ++child) {
      const Cell& c = cells_[child];
      if (c.hasOnBoundary(gx, gy) && !c.hasCorner(gx, gy)) tell(child, gx, gy, colour);
    }
  }

  Color mean(std::uint32_t index) const {
    const Cell& cell = cells_[index];
    if (cell.firstChild != noChildren) {
      return 0.25 * (mean(cell.firstChild) + mean(cell.firstChild + 1) + mean(cell.firstChild + 2) +
                     mean(cell.firstChild + 3));
    }
    return 0.25 * (*lattice_.find(cell.gx, cell.gy) + *lattice_.find(cell.gx + cell.side, cell.gy) +
                   *lattice_.find(cell.gx, cell.gy + cell.side) +
                   *lattice_.find(cell.gx + cell.side, cell.gy + cell.side));
  }

  Tile tile_;
  std::uint32_t width_;
  const SampleTracer& trace_;
  SampleLattice lattice_;
  double threshold_, cellTolerance_;
  std::vector<Cell>& cells_;
  std::vector<std::uint32_t>& pending_;
};

}  // namespace

AdaptiveSampling::AdaptiveSampling(double threshold) : threshold_(threshold) {
  // Above 1 no two colours clamped to [0, 1] could differ by the threshold: nothing would be
  // refined, which is `--aa none` with corners, not what anyone asking for adaptive means.
  if (!(threshold > 0.0 && threshold <= 1.0)) {
    throw std::invalid_argument("adaptive antialiasing needs a threshold above 0 and at most 1");
  }
}

void AdaptiveSampling::renderTile(const Tile& tile, const SampleTracer& trace, ImageWindow image) const {
  const PooledTileStorage storage;
  TileCells cells(tile, trace, threshold_, cellErrorShareOfThreshold * threshold_, *storage);
  cells.refine();
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) image.at(x, y) = cells.pixel(x, y);
  }
}

}  // namespace hillray
