#include "render/antialiasing/pov_method1.hpp"

#include "render/antialiasing/pov_metric.hpp"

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

void PovMethod1::renderTile(const Tile& tile, const SampleTracer& trace, Image& image) const {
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

  // SupersampleOnePixel, offsets accumulated as POV-Ray does.
  const double step = 1.0 / depth_;
  const double range = 0.5 - step * 0.5;
  auto supersample = [&](int x, int y, PovColour& colour) {
    for (double yy = -range; yy <= range + povEpsilon; yy += step) {
      for (double xx = -range; xx <= range + povEpsilon; xx += step) {
        colour += tracePov(trace, x + xx, y + yy);
      }
    }
    colour /= float(depth_ * depth_ + 1);
  };

  for (int x = tile.x0; x < tile.x1; ++x) {
    pixels[index(x, tile.y0 - 1)] = tracePov(trace, x, tile.y0 - 1.0);
    done[index(x, tile.y0 - 1)] = 1;
  }
  for (int y = tile.y0; y < tile.y1; ++y) {
    pixels[index(tile.x0 - 1, y)] = tracePov(trace, tile.x0 - 1.0, y);
    done[index(tile.x0 - 1, y)] = 1;
    for (int x = tile.x0; x < tile.x1; ++x) {
      const size_t current = index(x, y), left = index(x - 1, y), top = index(x, y - 1);
      centres[current] = trace(x + 0.5, y + 0.5);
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
