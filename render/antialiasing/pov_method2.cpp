#include "render/antialiasing/pov_method2.hpp"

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

// POV-Ray's SubdivisionBuffer: (2^R + 1)^2 samples of one pixel, with "sampled" flags.
class SubdivisionBuffer {
 public:
  explicit SubdivisionBuffer(size_t size) : size_(size), colours_(size * size), sampled_(size * size) {}
  void clear() { std::fill(sampled_.begin(), sampled_.end(), 0); }
  void set(size_t x, size_t y, const PovColour& c) {
    colours_[y * size_ + x] = c;
    sampled_[y * size_ + x] = 1;
  }
  bool sampled(size_t x, size_t y) const { return sampled_[y * size_ + x] != 0; }
  const PovColour& operator()(size_t x, size_t y) const { return colours_[y * size_ + x]; }

 private:
  size_t size_;
  std::vector<PovColour> colours_;
  std::vector<char> sampled_;
};

struct Subdivider {
  const SampleTracer& trace;
  double threshold;
  SubdivisionBuffer& buffer;

  void sampleIfNew(size_t bx, size_t by, double x, double y) {
    if (!buffer.sampled(bx, by)) buffer.set(bx, by, tracePov(trace, x, y));
  }

  // SubdivideOnePixel: (x, y) the centre of the square in POV-Ray's coordinates, d half its
  // side, (bx, by) its upper-left corner in the buffer and bstep its side there.
  PovColour subdivide(double x, double y, double d, size_t bx, size_t by, size_t bstep, int level) {
    const PovColour c00 = buffer(bx, by);
    const PovColour c02 = buffer(bx, by + bstep);
    const PovColour c20 = buffer(bx + bstep, by);
    const PovColour c22 = buffer(bx + bstep, by + bstep);
    const size_t half = bstep / 2;
    const Color g00 = pov_aa::encodeForThreshold(Color(c00));
    const Color g02 = pov_aa::encodeForThreshold(Color(c02));
    const Color g20 = pov_aa::encodeForThreshold(Color(c20));
    const Color g22 = pov_aa::encodeForThreshold(Color(c22));
    auto differ = [&](const Color& a, const Color& b) {
      return pov_aa::encodedDistance(a, b) >= threshold;
    };
    if (level > 0 && (differ(g00, g02) || differ(g00, g20) || differ(g00, g22) ||
                      differ(g02, g20) || differ(g02, g22) || differ(g20, g22))) {
      const double d2 = d * 0.5;
      sampleIfNew(bx, by + half, x - d, y);
      sampleIfNew(bx + half, by, x, y - d);
      sampleIfNew(bx + bstep, by + half, x + d, y);
      sampleIfNew(bx + half, by + bstep, x, y + d);
      sampleIfNew(bx + half, by + half, x, y);
      const PovColour r00 = subdivide(x - d2, y - d2, d2, bx, by, half, level - 1);
      const PovColour r01 = subdivide(x - d2, y + d2, d2, bx, by + half, half, level - 1);
      const PovColour r10 = subdivide(x + d2, y - d2, d2, bx + half, by, half, level - 1);
      const PovColour r11 = subdivide(x + d2, y + d2, d2, bx + half, by + half, half, level - 1);
      return (r00 + r01 + r10 + r11) / 4.0f;
    }
    return (c00 + c02 + c20 + c22) / 4.0f;
  }
};

}  // namespace

PovMethod2::PovMethod2(double threshold, int depth) : threshold_(threshold), depth_(depth) {
  if (depth < 1 || depth > 9) throw std::invalid_argument("pov2 antialiasing depth must be 1..9");
}

void PovMethod2::renderTile(const Tile& tile, const SampleTracer& trace, ImageWindow image) const {
  const int width = tile.x1 - tile.x0 + 1;
  const int height = tile.y1 - tile.y0 + 1;
  std::vector<PovColour> corners(static_cast<size_t>(width) * height);
  auto corner = [&](int x, int y) -> PovColour& {
    return corners[static_cast<size_t>(y - tile.y0) * width + (x - tile.x0)];
  };
  // The upper-left corner of pixel (x, y) is POV-Ray's trace(x - 1/2, y - 1/2).
  for (int y = tile.y0; y <= tile.y1; ++y) {
    for (int x = tile.x0; x <= tile.x1; ++x) corner(x, y) = tracePov(trace, x - 0.5, y - 0.5);
  }
  const size_t subsize = size_t(1) << depth_;
  SubdivisionBuffer buffer(subsize + 1);
  Subdivider subdivider{trace, threshold_, buffer};
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      buffer.clear();
      buffer.set(0, 0, corner(x, y));
      buffer.set(0, subsize, corner(x, y + 1));
      buffer.set(subsize, 0, corner(x + 1, y));
      buffer.set(subsize, subsize, corner(x + 1, y + 1));
      image.at(x, y) = Color(subdivider.subdivide(x, y, 0.5, 0, 0, subsize, depth_ - 1));
    }
  }
}

}  // namespace hillray
