#pragma once
// Stochastic supersampling. Every random number is sampleUniform(seed, pixel x, pixel y,
// sample index, dimension) (render/sample_hash.hpp), so images are the same for any thread
// count and tile order, and each seed gives one fixed image.
#include "render/antialiasing/antialiasing.hpp"

#include <cstdint>

namespace hillray {

// n x n strata per pixel, one uniformly placed sample in each, averaged with equal weights.
class JitteredSupersampling final : public Antialiaser {
 public:
  JitteredSupersampling(int samplesPerAxis, std::uint64_t seed);
  void renderTile(const Tile& tile, const SampleTracer& trace, Image& image) const override;

 private:
  int samplesPerAxis_;
  std::uint64_t seed_;
};

// n samples placed uniformly at random in each pixel, averaged with equal weights.
class RandomSupersampling final : public Antialiaser {
 public:
  RandomSupersampling(int samples, std::uint64_t seed);
  void renderTile(const Tile& tile, const SampleTracer& trace, Image& image) const override;

 private:
  int samples_;
  std::uint64_t seed_;
};

}  // namespace hillray
