#pragma once
// Reconstruction filters for grid, jitter and random supersampling (--filter). A pixel is the
// normalised weighted sum sum(w(s - c) * L(s)) / sum(w(s - c)) over every sample s within the
// filter's radius of its centre c, including samples of neighbouring pixels; a tile traces the
// samples of a margin of pixels around it (within the image), so tiles stay independent.
// Sample positions are those of the unfiltered methods, so box:0.5 reproduces them.
#include "render/antialiasing/antialiasing.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace hillray {

enum class FilterKind { box, tent, gaussian, mitchell };

struct ReconstructionFilter {
  FilterKind kind = FilterKind::box;
  double radius = 0.5;  // in pixels; the support is [-radius, radius]^2
  // The separable weight w(dx) * w(dy) of a sample at offset (dx, dy) from the pixel centre.
  double weight(double dx, double dy) const;
  // True for the default box of radius 1/2 (each pixel averages its own samples).
  bool isPixelBox() const { return kind == FilterKind::box && radius == 0.5; }
};

// "box", "tent", "gaussian" or "mitchell", optionally ":RADIUS" (defaults 0.5, 1, 1.5, 2).
// Throws std::invalid_argument otherwise.
ReconstructionFilter parseReconstructionFilter(const std::string& text);

// Where grid, jitter and random put the samples of pixel (x, y).
void pixelSamplePositions(const AntialiasingSettings& settings, int x, int y,
                          std::vector<std::pair<double, double>>& positions);

class FilteredSupersampling final : public Antialiaser {
 public:
  FilteredSupersampling(const AntialiasingSettings& settings, ReconstructionFilter filter);
  void renderTile(const Tile& tile, const SampleTracer& trace, Image& image) const override;

 private:
  AntialiasingSettings settings_;
  ReconstructionFilter filter_;
};

}  // namespace hillray
