#pragma once
// The two tables behind POV-Ray 3.7's lattice noise (render/textures/noise.hpp), which must be
// POV-Ray's own, entry for entry, for hillray's wood and marble to equal POV-Ray's:
//
// * noiseHash: a permutation of 0..4095, stored twice (8192 entries) so that an index plus
//   up to 4096 needs no wrap. POV-Ray builds it at start-up by shuffling 0..4095 from the top
//   down with the linear congruential generator  s <- 1812433253 s + 12345 (mod 2^32), s0 = 0,
//   the swap partner of entry i being ((s >> 16) & 0x7FFF) mod 4096. The generator's state
//   is a 32-bit int there whose product wraps; unsigned arithmetic gives the same low 32 bits,
//   and only bits 16..30 are used. Built here at compile time.
// * noiseLatticeValues: the 267 numbers POV-Ray keeps for its lattice points (each point's
//   offset and gradient are four consecutive entries, picked by the hash). They are data with
//   no formula (printed to six digits long ago and compiled in since), so they are listed.
//
// With them, what every form of the noise (render/textures/noise.cpp, noise_lanes.cpp) does
// alike: the lattice's constants, the hash of a lattice point, and the raw blend's mapping onto
// [0, 1].

#include <algorithm>
#include <array>
#include <cstdint>

namespace hillray {

inline constexpr int noiseHashPeriod = 4096;  // lattice coordinates are taken modulo this

extern const std::array<std::uint16_t, 2 * noiseHashPeriod> noiseHash;
extern const std::array<double, 267> noiseLatticeValues;

// POV-Ray offsets lattice coordinates by 10000 before wrapping them into the hash's period,
// so that small negative coordinates need no special case.
inline constexpr unsigned latticeCoordinateOffset = 10000;
// POV-Ray's floor for negative coordinates, (int)(x - (1 - 1e-10)): a coordinate less than
// 1e-10 below an integer counts to the cell above it, its offset in the cell then a hair
// below 0. Kept, as it decides which cell's corners are blended there (the blend is continuous
// across cells, so this moves values by rounding errors only, but it moves them).
inline constexpr double negativeCellTolerance = 1e-10;
// The vector noise's y and z components read the table four and eight entries on.
inline constexpr unsigned vectorComponentStride = 4;

// The hash of a lattice column (x, y), then the table slot of the point (x, y, z) on it
// (x, y, z: lattice coordinates wrapped into the period, plus 0 or 1). Indices reach up to
// 2 * noiseHashPeriod - 1, which the table's second copy holds.
inline unsigned noiseColumnHash(unsigned x, unsigned y) { return noiseHash[noiseHash[x] ^ y]; }
inline unsigned noiseLatticeSlot(unsigned columnHash, unsigned z) {
  return noiseHash[columnHash ^ z] & 0xFF;
}

// The sum of the eight corners' terms mapped from the raw blend's range, as POV-Ray's authors
// measured it ([-1.05242, 0.988997]), onto [0, 1] with their scale (0.48985582 is about
// 1 / (1.05242 + 0.988997)), and clamped: noise_generator 2, "range-corrected".
inline constexpr double rawNoiseLowest = 1.05242;
inline constexpr double rawNoiseToUnit = 0.48985582;
inline double rangeCorrectedNoise(double rawSum) {
  rawSum += rawNoiseLowest;
  rawSum *= rawNoiseToUnit;
  return std::clamp(rawSum, 0.0, 1.0);
}

}  // namespace hillray
