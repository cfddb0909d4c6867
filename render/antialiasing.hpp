#pragma once
// The antialiasing family: each method decides where in a tile's pixels to trace camera rays
// and how to combine them into pixel colours. Methods work a tile at a time (not a pixel at a
// time) because POV-Ray's adaptive methods look at neighbouring pixels within a block.

#include "image/color.hpp"
#include "image/image.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace hillray {

// A rectangle of pixels [x0, x1) x [y0, y1).
struct Tile {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// Traces the camera ray through continuous image position (x, y); pixel (i, j) covers
// [i, i+1] x [j, j+1], so its centre is (i + 0.5, j + 0.5).
using SampleTracer = std::function<Color(double x, double y)>;

class Antialiaser {
 public:
  virtual ~Antialiaser() = default;
  // Writes the colour of every pixel of `tile` into `image`. Called concurrently for
  // different tiles: implementations keep no mutable state.
  virtual void renderTile(const Tile& tile, const SampleTracer& trace, Image& image) const = 0;
};

// none: one ray per pixel centre. grid / jitter: n x n samples per pixel on a regular or a
// stratified grid; random: n uniform samples. pov1 / pov2: POV-Ray 3.7's adaptive methods
// (+AM1, +AM2, with -J), sample for sample (povray-reference.md section 4). adaptive:
// hillray's own: pixel corners everywhere, and on edges a quadtree of cells split as deep as
// the error each could add asks, following thin features from pixel to pixel
// (render/antialiasing/adaptive.hpp; --threshold T).
enum class AntialiasingMethod { none, grid, jitter, random, pov1, pov2, adaptive };

struct AntialiasingSettings {
  AntialiasingMethod method = AntialiasingMethod::none;
  int samplesPerAxis = 3;   // grid, jitter: n x n samples per pixel; random: n samples in all
  // pov1, pov2: POV-Ray's +A<threshold>; adaptive: the largest channel difference (linear
  // colour, 1 = full scale) a pixel may show and stay flat. Unset: defaultThreshold(method).
  std::optional<double> threshold;
  int depth = 3;            // pov1, pov2: POV-Ray's +R<depth>, 1..9
  std::uint64_t seed = 0;   // jitter, random
  // grid, jitter, random: reconstruction filter, "box", "tent", "gaussian" or "mitchell",
  // optionally ":RADIUS" (render/antialiasing/filtered.hpp); "box" averages each pixel's own.
  std::string filter = "box";
};

// The names the command line accepts, in the order help text lists them.
inline constexpr const char* antialiasingMethodNames[] = {"none", "grid", "jitter",  "random",
                                                          "pov1", "pov2", "adaptive"};

// Samples per pixel a method traces where it supersamples (for statistics): n*n for grid and
// jitter, n for random, the full supersampling grid for pov1 ((R*R + 1)) and pov2, and for
// adaptive the most one pixel can take (17 x 17).
int nominalSamplesPerPixel(const AntialiasingSettings& settings);

// The threshold a method uses when none is given: POV-Ray's +A default, 0.3, for pov1 and
// pov2; 0.05 for adaptive (its threshold is in linear colour, where 0.05 is about 13 of 255
// steps: on examples/showcase.sdl it gives an RMSE near 0.3 steps at 640 x 480 for 1.7 rays per
// pixel, docs/antialiasing.md).
double defaultThreshold(AntialiasingMethod method);

// Parses a method name as the command line writes it (antialiasingMethodNames); throws
// std::invalid_argument naming the known methods otherwise.
AntialiasingMethod parseAntialiasingMethod(const std::string& name);

std::unique_ptr<Antialiaser> makeAntialiaser(const AntialiasingSettings& settings);

// One ray through each pixel centre.
class CentreSampling final : public Antialiaser {
 public:
  void renderTile(const Tile& tile, const SampleTracer& trace, Image& image) const override;
};

// n x n samples on a regular grid inside each pixel (offsets -1/2 + (k + 1/2)/n, the same
// grid as POV-Ray's method 1 supersampling), averaged with equal weights (a box filter).
class GridSupersampling final : public Antialiaser {
 public:
  explicit GridSupersampling(int samplesPerAxis);
  void renderTile(const Tile& tile, const SampleTracer& trace, Image& image) const override;

 private:
  int samplesPerAxis_;
};

}  // namespace hillray
