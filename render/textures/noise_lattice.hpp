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

#include <array>
#include <cstdint>

namespace hillray {

inline constexpr int noiseHashPeriod = 4096;  // lattice coordinates are taken modulo this

extern const std::array<std::uint16_t, 2 * noiseHashPeriod> noiseHash;
extern const std::array<double, 267> noiseLatticeValues;

}  // namespace hillray
