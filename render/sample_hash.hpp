#pragma once
// Counter-based random numbers for stochastic antialiasing: every value is a pure function of
// (seed, pixel x, pixel y, sample index, dimension), so an image never depends on the thread
// count, the tile order or which thread traced which tile (no generator state is shared or
// carried from one sample to the next).

#include <cstdint>

namespace hillray {

// SplitMix64's finaliser (Steele, Lea and Flood 2014): a bijective 64-bit mixer.
constexpr std::uint64_t splitMix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// 64 well-mixed bits for one coordinate of one sample.
constexpr std::uint64_t sampleHash(std::uint64_t seed, int x, int y, std::uint32_t sample,
                                   std::uint32_t dimension) {
  std::uint64_t h = splitMix64(seed);
  h = splitMix64(h ^ ((std::uint64_t(std::uint32_t(x)) << 32) | std::uint32_t(y)));
  h = splitMix64(h ^ ((std::uint64_t(sample) << 32) | dimension));
  return h;
}

// A uniform number in [0, 1) (53 bits) for one coordinate of one sample.
constexpr double sampleUniform(std::uint64_t seed, int x, int y, std::uint32_t sample,
                               std::uint32_t dimension) {
  return double(sampleHash(seed, x, y, sample, dimension) >> 11) * 0x1p-53;
}

}  // namespace hillray
