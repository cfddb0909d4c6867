#pragma once
// Supersampling: a sample pattern (sample_patterns.hpp) traced and reconstructed into pixels,
// in one of two ways. Box averaging gives each pixel the mean of its own samples. Filtered
// reconstruction gives it the normalised weighted sum sum(w(s - c) * L(s)) / sum(w(s - c)) over
// every sample s within the filter's radius of its centre c (reconstruction_filter.hpp),
// neighbouring pixels' samples included; a tile traces the samples of a margin of pixels around
// it (within the image), so tiles stay independent. The samples are the same either way, so a
// box of radius 1/2 filters to the box average.

#include "render/antialiasing/antialiaser.hpp"
#include "render/antialiasing/reconstruction_filter.hpp"
#include "render/antialiasing/sample_patterns.hpp"

#include <memory>

namespace hillray {

// Each pixel's own samples, averaged with equal weights.
class BoxAveraging final : public Antialiaser {
 public:
  explicit BoxAveraging(SamplePattern pattern);
  void renderTile(const Tile& tile, const SampleTracer& trace, ImageWindow image) const override;
  // A pixel's samples a batch (camera rays in a packet), summed in the same order.
  void renderTileInBatches(const Tile& tile, const SampleTracer& trace,
                           const SampleBatchTracer& traceBatch, ImageWindow image) const override;

 private:
  SamplePattern pattern_;
};

// Every sample within the filter's radius of a pixel's centre, weighted by the filter.
class FilteredReconstruction final : public Antialiaser {
 public:
  FilteredReconstruction(SamplePattern pattern, ReconstructionFilter filter);
  void renderTile(const Tile& tile, const SampleTracer& trace, ImageWindow image) const override;
  // A pixel's samples that reach the tile a batch, weighted and summed in the same order.
  void renderTileInBatches(const Tile& tile, const SampleTracer& trace,
                           const SampleBatchTracer& traceBatch, ImageWindow image) const override;

 private:
  void render(const Tile& tile, const SampleTracer* trace, const SampleBatchTracer* traceBatch,
              ImageWindow image) const;
  bool weighed(const Tile& tile, double sx, double sy) const;

  SamplePattern pattern_;
  ReconstructionFilter filter_;
};

// Box averaging for the pixel box (box:0.5, the default), filtered reconstruction for any
// other filter. Throws std::invalid_argument for fewer than 1 sample.
std::unique_ptr<Antialiaser> makeSupersampling(const SamplePattern& pattern,
                                               const ReconstructionFilter& filter);

}  // namespace hillray
