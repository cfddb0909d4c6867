#include "render/textures/waves.hpp"

#include <immintrin.h>

#include <cmath>
#include <cstdint>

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

// ---- eight values at a time (AVX-512), the fold included ----
//
// fmod(x, m) is x - n m for n = trunc(x / m), a value that is exactly a double; AVX-512's
// fused multiply-add makes x - n m with one rounding, so it gives that value exactly. The
// rounded quotient truncates to n or n + 1 (rounding is monotonic and n is a double: no lower;
// it rounds up to an integer at most), and with n + 1 the fused result is negative (the exact
// value lies in (-m, 0), a nonzero multiple of the smallest subnormal, which rounds to no zero);
// then n is one less. For |x| below 2^52 every n is an exact integer. The sign is x's, as
// fmod's (-0 for a negative x whose remainder is 0); below the modulus the result is x itself.

// GCC 12's AVX-512 intrinsics pass an undefined register as the unused pass-through operand
// of their masked built-ins and then warn that it may be used uninitialized, a false report:
// silenced for this section.
#if defined(__GNUC__) && !defined(__clang__)  // a GCC warning; clang has no such group
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

constexpr double exactFoldBound = 0x1p52;  // |value| below it: the fold in the lanes

__attribute__((target("avx512f"))) inline __m512d floorEight(__m512d x) {
  return _mm512_roundscale_pd(x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
}

// colourMapIndex of eight values of magnitude below exactFoldBound (no NaN): the fold as
// above, then colourMapIndexFour's subtractions, floors and products, each choice under a mask.
__attribute__((target("avx512f"))) __m512d colourMapIndexEight(__m512d value) {
  const __m512d zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0), modulus = _mm512_set1_pd(foldModulus);
  const __m512i signBit = _mm512_set1_epi64(std::int64_t(0x8000000000000000ull));
  const __m512d magnitude = _mm512_castsi512_pd(_mm512_andnot_si512(signBit, _mm512_castpd_si512(value)));
  __m512d quotient = _mm512_roundscale_pd(_mm512_div_pd(magnitude, modulus), _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
  __m512d remainder = _mm512_fnmadd_pd(quotient, modulus, magnitude);  // |value| - quotient * modulus
  const __mmask8 oneTooMany = _mm512_cmp_pd_mask(remainder, zero, _CMP_LT_OQ);
  quotient = _mm512_mask_sub_pd(quotient, oneTooMany, quotient, one);
  remainder = _mm512_fnmadd_pd(quotient, modulus, magnitude);
  value = _mm512_castsi512_pd(_mm512_or_si512(_mm512_castpd_si512(remainder),
                                              _mm512_and_si512(signBit, _mm512_castpd_si512(value))));
  // if (value < 0) value -= floor(value)
  const __mmask8 negative = _mm512_cmp_pd_mask(value, zero, _CMP_LT_OQ);
  value = _mm512_mask_sub_pd(value, negative, value, floorEight(value));
  // triangleWave: offset = value >= 0 ? value - floor(value) : value + 1 + floor(|value|)
  const __mmask8 nonNegative = _mm512_cmp_pd_mask(value, zero, _CMP_GE_OQ);
  const __m512d above = _mm512_sub_pd(value, floorEight(value));
  const __m512d size = _mm512_castsi512_pd(_mm512_andnot_si512(signBit, _mm512_castpd_si512(value)));
  const __m512d below = _mm512_add_pd(_mm512_add_pd(value, one), floorEight(size));
  const __m512d offset = _mm512_mask_blend_pd(nonNegative, below, above);
  // offset >= 0.5 ? 2 (1 - offset) : 2 offset
  const __mmask8 falling = _mm512_cmp_pd_mask(offset, _mm512_set1_pd(0.5), _CMP_GE_OQ);
  const __m512d two = _mm512_set1_pd(2.0);
  return _mm512_mask_blend_pd(falling, _mm512_mul_pd(two, offset), _mm512_mul_pd(two, _mm512_sub_pd(one, offset)));
}

// Eights (the last one short, its lanes past n zero and not written); an eight with a value of
// magnitude past exactFoldBound, or NaN, value by value.
__attribute__((target("avx512f"))) void colourMapIndicesEight(const double* values, std::size_t n, double* indices) {
  const __m512i signBit = _mm512_set1_epi64(std::int64_t(0x8000000000000000ull));
  for (std::size_t i = 0; i < n; i += 8) {
    const __mmask8 lanes = n - i >= 8 ? __mmask8(0xFF) : __mmask8((1u << (n - i)) - 1);
    const __m512d v = _mm512_maskz_loadu_pd(lanes, values + i);
    const __m512d size = _mm512_castsi512_pd(_mm512_andnot_si512(signBit, _mm512_castpd_si512(v)));
    if (_mm512_cmp_pd_mask(size, _mm512_set1_pd(exactFoldBound), _CMP_LT_OQ) == 0xFF) {
      _mm512_mask_storeu_pd(indices + i, lanes, colourMapIndexEight(v));
    } else {
      for (std::size_t k = i; k < n && k < i + 8; ++k) indices[k] = colourMapIndex(values[k]);
    }
  }
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

}  // namespace

namespace waves {

void colourMapIndicesOneAtATime(std::span<const double> values, std::span<double> indices) {
  for (std::size_t i = 0; i < values.size(); ++i) indices[i] = colourMapIndex(values[i]);
}

void colourMapIndicesFourAtATime(std::span<const double> values, std::span<double> indices) {
  colourMapIndicesFour(values.data(), values.size(), indices.data());
}

void colourMapIndicesEightAtATime(std::span<const double> values, std::span<double> indices) {
  colourMapIndicesEight(values.data(), values.size(), indices.data());
}

}  // namespace waves

void colourMapIndices(std::span<const double> values, std::span<double> indices) {
  if (processorHasAvx512()) {
    waves::colourMapIndicesEightAtATime(values, indices);
  } else if (processorHasAvx()) {
    waves::colourMapIndicesFourAtATime(values, indices);
  } else {
    waves::colourMapIndicesOneAtATime(values, indices);
  }
}

}  // namespace hillray
