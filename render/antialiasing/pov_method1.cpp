#include "render/antialiasing/pov_method1.hpp"

#include "render/antialiasing/pov_metric.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace hillray {
namespace {

using PovColour = glm::vec3;

// POV-Ray's trace(X, Y) looks through continuous position (X + 1/2, Y + 1/2). Its colours
// are 32-bit float (RGBTColour), and so are the sums and means here: this scene's background
// 0.1 lies on a half-step of the 8-bit encoding (25.5), where ten samples of 0.1 summed and
// divided in double (0.0999...) round down and in float (0.1000000015) round up as POV-Ray's do.
PovColour tracePov(const SampleTracer& trace, double x, double y) {
  return PovColour(trace(x + 0.5, y + 0.5));
}

// POV-Ray's EPSILON (source/core/configcore.h), which ends its offset loops.
constexpr double povEpsilon = 1e-10;

}  // namespace

PovMethod1::PovMethod1(double threshold, int depth) : threshold_(threshold), depth_(depth) {
  if (depth < 1 || depth > 9) throw std::invalid_argument("pov1 antialiasing depth must be 1..9");
}

void PovMethod1::renderTile(const Tile& tile, const SampleTracer& trace, ImageWindow image) const {
  render(tile, trace, nullptr, image);
}

void PovMethod1::renderTileInBatches(const Tile& tile, const SampleTracer& trace,
                                     const SampleBatchTracer& traceBatch, ImageWindow image) const {
  render(tile, trace, &traceBatch, image);
}

// With traceBatch, every sample one at a time would trace is traced in batches instead, the
// colours used in the same order: the centres first (those of the reference row and column
// too, not the corner between them, which is never traced), then each supersampled pixel's
// grid at once.
void PovMethod1::render(const Tile& tile, const SampleTracer& trace,
                        const SampleBatchTracer* traceBatch, ImageWindow image) const {
  const int width = tile.x1 - tile.x0 + 1;  // plus the reference column on the left
  const int height = tile.y1 - tile.y0 + 1;  // plus the reference row above
  std::vector<PovColour> pixels(static_cast<size_t>(width) * height);
  std::vector<char> done(pixels.size(), 0);  // POV-Ray's "supersampled" flag
  // A pixel left alone is its centre sample, written unrounded: hillray's double colour is
  // what matches POV-Ray's float one without antialiasing (100 %), where rounding the double
  // to float first can flip a value that lies on a half-step (pixel (31, 58) of
  // cubes_and_spheres at 100x75: 139.5000 in 8-bit units).
  std::vector<Color> centres(pixels.size());
  auto index = [&](int x, int y) {
    return static_cast<size_t>(y - tile.y0 + 1) * width + (x - tile.x0 + 1);
  };

  // Batches: each cell's first colour (its centre), traced up front.
  std::vector<Color> first;
  std::vector<SamplePosition> positions;
  std::vector<Color> colours;
  if (traceBatch != nullptr) {
    first.resize(pixels.size());
    std::vector<size_t> cells;
    constexpr int side = 4;
    for (int by = tile.y0 - 1; by < tile.y1; by += side) {
      for (int bx = tile.x0 - 1; bx < tile.x1; bx += side) {
        positions.clear();
        cells.clear();
        for (int y = by; y < std::min(by + side, tile.y1); ++y) {
          for (int x = bx; x < std::min(bx + side, tile.x1); ++x) {
            if (x < tile.x0 && y < tile.y0) continue;  // the corner: never traced
            // As tracePov(trace, X, Y) looks, with X = x or x - 1.0 exactly.
            positions.push_back(SamplePosition{double(x) + 0.5, double(y) + 0.5});
            cells.push_back(index(x, y));
          }
        }
        colours.resize(positions.size());
        (*traceBatch)(positions, colours);
        for (size_t i = 0; i < cells.size(); ++i) first[cells[i]] = colours[i];
      }
    }
  }
  auto centre = [&](int x, int y) {
    return traceBatch != nullptr ? first[index(x, y)] : trace(x + 0.5, y + 0.5);
  };

  // SupersampleOnePixel, offsets accumulated as POV-Ray does.
  const double step = 1.0 / depth_;
  const double range = 0.5 - step * 0.5;
  auto supersample = [&](int x, int y, PovColour& colour) {
    if (traceBatch != nullptr) {
      positions.clear();
      for (double yy = -range; yy <= range + povEpsilon; yy += step) {
        for (double xx = -range; xx <= range + povEpsilon; xx += step) {
          positions.push_back(SamplePosition{(x + xx) + 0.5, (y + yy) + 0.5});
        }
      }
      colours.resize(positions.size());
      (*traceBatch)(positions, colours);
      for (const Color& c : colours) colour += PovColour(c);
    } else {
      for (double yy = -range; yy <= range + povEpsilon; yy += step) {
        for (double xx = -range; xx <= range + povEpsilon; xx += step) {
          colour += tracePov(trace, x + xx, y + yy);
        }
      }
    }
    colour /= float(depth_ * depth_ + 1);
  };

  for (int x = tile.x0; x < tile.x1; ++x) {
    pixels[index(x, tile.y0 - 1)] = PovColour(centre(x, tile.y0 - 1));
    done[index(x, tile.y0 - 1)] = 1;
  }
  for (int y = tile.y0; y < tile.y1; ++y) {
    pixels[index(tile.x0 - 1, y)] = PovColour(centre(tile.x0 - 1, y));
    done[index(tile.x0 - 1, y)] = 1;
    for (int x = tile.x0; x < tile.x1; ++x) {
      const size_t current = index(x, y), left = index(x - 1, y), top = index(x, y - 1);
      centres[current] = centre(x, y);
      pixels[current] = PovColour(centres[current]);
      const Color encodedLeft = pov_aa::encodeForThreshold(Color(pixels[left]));
      const Color encodedTop = pov_aa::encodeForThreshold(Color(pixels[top]));
      const Color encodedCurrent = pov_aa::encodeForThreshold(Color(pixels[current]));
      const bool leftDiffers = pov_aa::encodedDistance(encodedLeft, encodedCurrent) >= threshold_;
      const bool topDiffers = pov_aa::encodedDistance(encodedTop, encodedCurrent) >= threshold_;
      if (leftDiffers && !done[left]) {
        supersample(x - 1, y, pixels[left]);
        done[left] = 1;
      }
      if (topDiffers && !done[top]) {
        supersample(x, y - 1, pixels[top]);
        done[top] = 1;
      }
      if (leftDiffers || topDiffers) {
        supersample(x, y, pixels[current]);
        done[current] = 1;
      }
    }
  }
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      const size_t i = index(x, y);
      image.at(x, y) = done[i] ? Color(pixels[i]) : centres[i];
    }
  }
}

}  // namespace hillray
