#include "render/antialiasing/supersampling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace hillray {
namespace {

void requireSamples(const SamplePattern& pattern) {
  if (pattern.samples < 1) throw std::invalid_argument("supersampling needs at least 1 sample");
}

}  // namespace

// Whether the sample at (sx, sy) has a nonzero weight in some pixel of the tile: the loops of
// FilteredReconstruction::render, which trace it then.
bool FilteredReconstruction::weighed(const Tile& tile, double sx, double sy) const {
  const int qx0 = std::max(tile.x0, static_cast<int>(std::floor(sx - filter_.radius - 0.5)));
  const int qx1 = std::min(tile.x1 - 1, static_cast<int>(std::ceil(sx + filter_.radius - 0.5)));
  const int qy0 = std::max(tile.y0, static_cast<int>(std::floor(sy - filter_.radius - 0.5)));
  const int qy1 = std::min(tile.y1 - 1, static_cast<int>(std::ceil(sy + filter_.radius - 0.5)));
  for (int qy = qy0; qy <= qy1; ++qy) {
    for (int qx = qx0; qx <= qx1; ++qx) {
      if (filter_.weight(sx - (qx + 0.5), sy - (qy + 0.5)) != 0.0) return true;
    }
  }
  return false;
}

BoxAveraging::BoxAveraging(SamplePattern pattern) : pattern_(pattern) { requireSamples(pattern_); }

void BoxAveraging::renderTile(const Tile& tile, const SampleTracer& trace, ImageWindow image) const {
  std::vector<SamplePoint> points;
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      pattern_.pixel(x, y, points);
      Color sum(0.0);
      for (const SamplePoint& point : points) sum += trace(point.x, point.y);
      image.at(x, y) = sum * (1.0 / static_cast<double>(points.size()));
    }
  }
}

void BoxAveraging::renderTileInBatches(const Tile& tile, const SampleTracer&,
                                       const SampleBatchTracer& traceBatch, ImageWindow image) const {
  std::vector<SamplePoint> points;
  std::vector<SamplePosition> positions;
  std::vector<Color> colours;
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      pattern_.pixel(x, y, points);
      positions.clear();
      for (const SamplePoint& point : points) positions.push_back(SamplePosition{point.x, point.y});
      colours.resize(positions.size());
      traceBatch(positions, colours);
      Color sum(0.0);
      for (const Color& colour : colours) sum += colour;
      image.at(x, y) = sum * (1.0 / static_cast<double>(points.size()));
    }
  }
}

FilteredReconstruction::FilteredReconstruction(SamplePattern pattern, ReconstructionFilter filter)
    : pattern_(pattern), filter_(filter) {
  requireSamples(pattern_);
}

void FilteredReconstruction::renderTile(const Tile& tile, const SampleTracer& trace,
                                        ImageWindow image) const {
  render(tile, &trace, nullptr, image);
}

void FilteredReconstruction::renderTileInBatches(const Tile& tile, const SampleTracer&,
                                                 const SampleBatchTracer& traceBatch,
                                                 ImageWindow image) const {
  render(tile, nullptr, &traceBatch, image);
}

// One sample at a time through `trace`, or (when it is null) a pixel's samples a batch
// through `traceBatch`: the samples a pixel of the tile weighs are traced first, then weighed
// in the same order, so both give the same sums.
void FilteredReconstruction::render(const Tile& tile, const SampleTracer* trace,
                                    const SampleBatchTracer* traceBatch, ImageWindow image) const {
  // A sample of pixel p lies in [p, p + 1): it can reach pixels up to this many away.
  const int margin = std::max(0, static_cast<int>(std::ceil(filter_.radius - 0.5)));
  const int x0 = std::max(0, tile.x0 - margin), x1 = std::min(image.frameWidth(), tile.x1 + margin);
  const int y0 = std::max(0, tile.y0 - margin), y1 = std::min(image.frameHeight(), tile.y1 + margin);
  const int tileWidth = tile.x1 - tile.x0;
  std::vector<Color> sums(static_cast<size_t>(tileWidth) * (tile.y1 - tile.y0), Color(0.0));
  std::vector<double> weights(sums.size(), 0.0);
  std::vector<SamplePoint> points;
  std::vector<SamplePosition> positions;
  std::vector<Color> colours;
  for (int py = y0; py < y1; ++py) {
    for (int px = x0; px < x1; ++px) {
      pattern_.pixel(px, py, points);
      if (traceBatch != nullptr) {
        positions.clear();
        for (const auto& [sx, sy] : points) {
          if (weighed(tile, sx, sy)) positions.push_back(SamplePosition{sx, sy});
        }
        colours.resize(positions.size());
        (*traceBatch)(positions, colours);
      }
      std::size_t next = 0;  // the next of `colours`
      for (const auto& [sx, sy] : points) {
        const int qx0 = std::max(tile.x0, static_cast<int>(std::floor(sx - filter_.radius - 0.5)));
        const int qx1 = std::min(tile.x1 - 1, static_cast<int>(std::ceil(sx + filter_.radius - 0.5)));
        const int qy0 = std::max(tile.y0, static_cast<int>(std::floor(sy - filter_.radius - 0.5)));
        const int qy1 = std::min(tile.y1 - 1, static_cast<int>(std::ceil(sy + filter_.radius - 0.5)));
        if (qx0 > qx1 || qy0 > qy1) continue;
        Color colour(0.0);
        bool traced = false;
        for (int qy = qy0; qy <= qy1; ++qy) {
          for (int qx = qx0; qx <= qx1; ++qx) {
            const double w = filter_.weight(sx - (qx + 0.5), sy - (qy + 0.5));
            if (w == 0.0) continue;
            if (!traced) {
              colour = trace != nullptr ? (*trace)(sx, sy) : colours[next++];
              traced = true;
            }
            const size_t i = static_cast<size_t>(qy - tile.y0) * tileWidth + (qx - tile.x0);
            sums[i] += w * colour;
            weights[i] += w;
          }
        }
      }
    }
  }
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      const size_t i = static_cast<size_t>(y - tile.y0) * tileWidth + (x - tile.x0);
      // Mitchell's negative lobes could cancel in principle; a pixel always has its own
      // samples near its centre, so the sum is positive in practice.
      image.at(x, y) = weights[i] != 0.0 ? sums[i] / weights[i] : Color(0.0);
    }
  }
}

std::unique_ptr<Antialiaser> makeSupersampling(const SamplePattern& pattern,
                                               const ReconstructionFilter& filter) {
  if (filter.isPixelBox()) return std::make_unique<BoxAveraging>(pattern);
  return std::make_unique<FilteredReconstruction>(pattern, filter);
}

}  // namespace hillray
