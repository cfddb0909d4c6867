#pragma once
// hillray's own adaptive antialiasing (`--aa adaptive --threshold T`): one sample per pixel
// where the image is flat, and, where it is not, a quadtree of cells refined only as deep as
// the error each cell could add to its pixel asks for, following thin features from pixel to
// pixel. Designed to beat POV-Ray's methods 1 and 2 on error per unit of time (measured in
// docs/antialiasing.md).
//
// 1. Samples lie on a lattice of `finestCellsPerPixelSide` cells per pixel side and are each
//    traced once per tile: pixels and cells share the points on their common borders (POV-Ray's
//    method 2 traces a pixel's border points again for each pixel that needs them).
// 2. Every pixel corner is traced (about one ray per pixel). A pixel is flat when everything
//    traced on its four edges (at first, its corners) spreads by less than T in every channel
//    (linear colour clamped to [0, 1], the units the output shows; method 2 compares
//    gamma-2.5-encoded colours, which spends samples on dark steps no one sees); a flat pixel
//    is its corners' mean, exact for a colour that varies linearly across it.
// 3. Another pixel is split into quadrants, and each quadrant again while its corners' spread
//    times its share of the pixel's area is at least T / 2: the error a cell can add to its
//    pixel bounds how deep it goes, so a faint shading step stops at the first split and a
//    black-on-white silhouette goes down to 1/8 or 1/16 of a pixel. A leaf is its corners' mean.
// 4. Thin features: a feature thinner than a pixel can pass between all four corners (a gap
//    between floor tiles, a far pole). Every cell, a whole pixel included, keeps the range of
//    all the points traced on its boundary, not only its corners: when a neighbour's
//    refinement traces a point of the feature on their common edge, the cell splits after
//    all, and the refinement follows the feature across it and on to the next. A work list
//    runs until no cell is left to split.
// No random numbers: the image is a pure function of the scene and T. Features are followed
// within a tile, which are POV-Ray's fixed 32 x 32 blocks, so thread count and tile order do
// not change the image.

#include "render/antialiasing/antialiaser.hpp"

namespace hillray {

class AdaptiveSampling final : public Antialiaser {
 public:
  // Cells go down to 1/16 of a pixel side (at most 17 x 17 samples per pixel); with T / 2 as
  // the cell tolerance only thresholds at or below 1/32 reach that depth (a cell of 1/8 pixel
  // side splits when its spread / 64 is at least T / 2, and a spread is at most 1).
  static constexpr int finestCellsPerPixelSide = 16;

  // 0 < threshold <= 1: the colour difference (linear, 1 = full scale) that makes a pixel an
  // edge; std::invalid_argument otherwise.
  explicit AdaptiveSampling(double threshold);
  void renderTile(const Tile& tile, const SampleTracer& trace, ImageWindow image) const override;

 private:
  double threshold_;
};

}  // namespace hillray
