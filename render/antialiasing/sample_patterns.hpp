#pragma once
// Where supersampling methods put their samples: each pattern is a pure function of (samples,
// seed, pixel), so a pixel's samples are the same whichever tile, thread or neighbour asks for
// them. Every random number is sampleUniform(seed, pixel x, pixel y, sample index, dimension)
// (render/sample_hash.hpp): each seed gives one fixed image. How the samples become pixel
// colours is supersampling.hpp's.

#include <cstdint>
#include <vector>

namespace hillray {

// A continuous image position (pixel (i, j) covers [i, i+1] x [j, j+1]).
struct SamplePoint {
  double x = 0.0, y = 0.0;
};

// Replaces `points` with the samples of pixel (x, y), in a fixed order. `samples` is the
// --samples value (per axis or in all: each pattern says), at least 1.
using SamplePlacement = void (*)(int samples, std::uint64_t seed, int x, int y,
                                 std::vector<SamplePoint>& points);

// n x n on a regular grid: offsets (k + 1/2) / n from the pixel's corner (POV-Ray's method 1
// grid). The seed is not used.
void gridSamples(int n, std::uint64_t seed, int x, int y, std::vector<SamplePoint>& points);

// n x n strata, one uniformly placed sample in each (stratified sampling), row by row.
void jitterSamples(int n, std::uint64_t seed, int x, int y, std::vector<SamplePoint>& points);

// n samples placed uniformly at random in the pixel.
void randomSamples(int n, std::uint64_t seed, int x, int y, std::vector<SamplePoint>& points);

// A pattern with its parameters: what a supersampling method is given.
struct SamplePattern {
  SamplePlacement place = gridSamples;
  int samples = 1;
  std::uint64_t seed = 0;
  void pixel(int x, int y, std::vector<SamplePoint>& points) const { place(samples, seed, x, y, points); }
};

}  // namespace hillray
