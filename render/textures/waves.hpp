#pragma once
// How POV-Ray 3.7 turns a pattern's raw value into the index of its colour map
// (source/backend/pattern/pattern.cpp, Evaluate_TPat; source/backend/texture/texture.cpp,
// cycloidal and Triangle_Wave), for the settings hillray's patterns use.
//
// * colourMapIndex(value): POV-Ray first folds the value by the pattern's frequency and phase,
//   fmod(value * frequency + phase, 1.00001), a negative result raised by whole units into
//   [0, 1) (POV-Ray's modulus is its own constant, a little above 1); then applies the
//   pattern's wave. hillray's patterns keep frequency 1 and phase 0, and wood and marble take
//   POV-Ray's default wave for them, the triangle wave, which rises from 0 to 1 over the first
//   half of each unit and falls back over the second. So the index runs 0 to 1 and back over
//   each unit of the raw value, continuously but for steps of 2e-5 where the fold wraps (at
//   the multiples of 1.00001).
// * cycloidal(v): sin(2 pi v) as POV-Ray forms it, from v's fractional part; wood's turbulence
//   is made with it.

#include <span>

namespace hillray {

double triangleWave(double value);
double cycloidal(double value);
double colourMapIndex(double patternValue);
// The fold's first step: fmod(patternValue, 1.00001), bit for bit.
double foldedPatternValue(double patternValue);

// indices[i] = colourMapIndex(values[i]) for each i (the spans of one length), bit for bit:
// four values to an AVX register where the processor has AVX (floor is exact in SIMD lanes;
// the fold's and the waves' choices are masks), a four with a value the fold must take fmod
// of (or NaN) value by value; eight to an AVX-512 register where the processor has that, the
// fold's fmod made exactly in the lanes (waves.cpp) for values below 2^52 in size.
void colourMapIndices(std::span<const double> values, std::span<double> indices);
namespace waves {
void colourMapIndicesOneAtATime(std::span<const double> values, std::span<double> indices);
void colourMapIndicesFourAtATime(std::span<const double> values, std::span<double> indices);
void colourMapIndicesEightAtATime(std::span<const double> values, std::span<double> indices);  // AVX-512
}  // namespace waves

}  // namespace hillray
