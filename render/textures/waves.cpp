#include "render/textures/waves.hpp"

#include <immintrin.h>

#include <cmath>

#include "render/cpu_features.hpp"

namespace hillray {
namespace {

// POV-Ray's 2 pi (base/configbase.h), and the resolution it rounds cycloidal's argument
// through (it multiplies and divides by it, which can change the last bit).
constexpr double povTwoPi = 6.283185307179586476925286766560;
constexpr double cycloidalResolution = 50000.0;
// POV-Ray's frequency-and-phase fold modulus (hillray's patterns keep frequency 1, phase 0).
constexpr double foldModulus = 1.00001;

}  // namespace

double triangleWave(double value) {
  const double offset =
      value >= 0.0 ? value - std::floor(value) : value + 1.0 + std::floor(std::fabs(value));
  return offset >= 0.5 ? 2.0 * (1.0 - offset) : 2.0 * offset;
}

double cycloidal(double value) {
  if (value >= 0.0) {
    const double fraction = value - std::floor(value);
    return std::sin(fraction * cycloidalResolution / cycloidalResolution * povTwoPi);
  }
  const double fraction = 0.0 - (value + std::floor(0.0 - value));
  return 0.0 - std::sin(fraction * cycloidalResolution / cycloidalResolution * povTwoPi);
}

double foldedPatternValue(double patternValue) {
  // fmod is exact, and x itself when |x| is below the modulus (most pattern values: marble's
  // and wood's before their rings repeat): that case without the library call.
  return std::fabs(patternValue) < foldModulus ? patternValue : std::fmod(patternValue, foldModulus);
}

double colourMapIndex(double patternValue) {
  double value = foldedPatternValue(patternValue);
  if (value < 0.0) value -= std::floor(value);
  return triangleWave(value);
}

namespace {

// colourMapIndex of four values whose fold is the value itself (|v| below the modulus, no
// NaN): the same subtractions, floors and products, each choice a blend by its comparison.
__attribute__((target("avx"))) __m256d colourMapIndexFour(__m256d value) {
  const __m256d zero = _mm256_setzero_pd();
  // if (value < 0) value -= floor(value)
  const __m256d negative = _mm256_cmp_pd(value, zero, _CMP_LT_OQ);
  value = _mm256_blendv_pd(value, _mm256_sub_pd(value, _mm256_round_pd(value, _MM_FROUND_TO_NEG_INF)), negative);
  // triangleWave: offset = value >= 0 ? value - floor(value) : value + 1 + floor(|value|)
  const __m256d nonNegative = _mm256_cmp_pd(value, zero, _CMP_GE_OQ);
  const __m256d above = _mm256_sub_pd(value, _mm256_round_pd(value, _MM_FROUND_TO_NEG_INF));
  const __m256d magnitude = _mm256_andnot_pd(_mm256_set1_pd(-0.0), value);
  const __m256d below = _mm256_add_pd(_mm256_add_pd(value, _mm256_set1_pd(1.0)),
                                      _mm256_round_pd(magnitude, _MM_FROUND_TO_NEG_INF));
  const __m256d offset = _mm256_blendv_pd(below, above, nonNegative);
  // offset >= 0.5 ? 2 (1 - offset) : 2 offset
  const __m256d falling = _mm256_cmp_pd(offset, _mm256_set1_pd(0.5), _CMP_GE_OQ);
  const __m256d two = _mm256_set1_pd(2.0);
  return _mm256_blendv_pd(_mm256_mul_pd(two, offset),
                          _mm256_mul_pd(two, _mm256_sub_pd(_mm256_set1_pd(1.0), offset)), falling);
}

__attribute__((target("avx"))) void colourMapIndicesFour(const double* values, std::size_t n, double* indices) {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const __m256d v = _mm256_loadu_pd(values + i);
    // |v| < modulus is false for NaN too: those fours value by value.
    const __m256d folded = _mm256_cmp_pd(_mm256_andnot_pd(_mm256_set1_pd(-0.0), v), _mm256_set1_pd(foldModulus),
                                         _CMP_LT_OQ);
    if (_mm256_movemask_pd(folded) == 15) {
      _mm256_storeu_pd(indices + i, colourMapIndexFour(v));
    } else {
      for (std::size_t k = i; k < i + 4; ++k) indices[k] = colourMapIndex(values[k]);
    }
  }
  for (; i < n; ++i) indices[i] = colourMapIndex(values[i]);
}

}  // namespace

namespace waves {

void colourMapIndicesOneAtATime(std::span<const double> values, std::span<double> indices) {
  for (std::size_t i = 0; i < values.size(); ++i) indices[i] = colourMapIndex(values[i]);
}

void colourMapIndicesFourAtATime(std::span<const double> values, std::span<double> indices) {
  colourMapIndicesFour(values.data(), values.size(), indices.data());
}

}  // namespace waves

void colourMapIndices(std::span<const double> values, std::span<double> indices) {
  if (processorHasAvx()) {
    waves::colourMapIndicesFourAtATime(values, indices);
  } else {
    waves::colourMapIndicesOneAtATime(values, indices);
  }
}

}  // namespace hillray
