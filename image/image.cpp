#include "image/image.hpp"

#include <emmintrin.h>  // SSE2: part of every x86-64

namespace hillray {
namespace {

// 255 * clampedUnit(v) + 0.5 (or 65535 *) for two samples, truncated to int32 in the low
// half: std::max(0.0, v) is (0 < v ? v : 0), maxpd(v, 0)'s rule; std::min(1.0, m) is
// (m < 1 ? m : 1), minpd(m, 1)'s.
inline __m128i scaledTwo(const double* values, __m128d scale) {
  const __m128d clamped = _mm_min_pd(_mm_max_pd(_mm_loadu_pd(values), _mm_setzero_pd()), _mm_set1_pd(1.0));
  return _mm_cvttpd_epi32(_mm_add_pd(_mm_mul_pd(scale, clamped), _mm_set1_pd(0.5)));
}

// Four samples' integers as four int32.
inline __m128i scaledFour(const double* values, __m128d scale) {
  return _mm_unpacklo_epi64(scaledTwo(values, scale), scaledTwo(values + 2, scale));
}

}  // namespace

void quantise8(const double* values, std::size_t count, std::uint8_t* out) {
  const __m128d scale = _mm_set1_pd(255.0);
  std::size_t i = 0;
  for (; i + 16 <= count; i += 16) {
    // Each integer lies in [0, 255]: the signed and unsigned saturating packs keep it.
    const __m128i low = _mm_packs_epi32(scaledFour(values + i, scale), scaledFour(values + i + 4, scale));
    const __m128i high = _mm_packs_epi32(scaledFour(values + i + 8, scale), scaledFour(values + i + 12, scale));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), _mm_packus_epi16(low, high));
  }
  for (; i < count; ++i) out[i] = quantise8(values[i]);
}

void quantise16(const double* values, std::size_t count, std::uint16_t* out) {
  const __m128d scale = _mm_set1_pd(65535.0);
  // Each integer lies in [0, 65535]: less 32768 it fits the signed pack, and the sign bit's
  // flip adds the 32768 back to the 16-bit pattern (SSE2 has no unsigned 32-bit pack).
  const __m128i half = _mm_set1_epi32(32768);
  const __m128i flip = _mm_set1_epi16(std::int16_t(-32768));
  std::size_t i = 0;
  for (; i + 16 <= count; i += 16) {
    for (std::size_t j = i; j < i + 16; j += 8) {
      const __m128i low = _mm_sub_epi32(scaledFour(values + j, scale), half);
      const __m128i high = _mm_sub_epi32(scaledFour(values + j + 4, scale), half);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + j), _mm_xor_si128(_mm_packs_epi32(low, high), flip));
    }
  }
  for (; i < count; ++i) out[i] = quantise16(values[i]);
}

Image8 quantise(const Image& image) {
  Image8 result;
  result.width = image.width;
  result.height = image.height;
  result.channels = 3;
  result.values.resize(image.pixels.size() * 3);
  quantise8(channelsOf(image.pixels.data()), result.values.size(), result.values.data());
  return result;
}

Image linearImage(const Image8& image8) {
  Image image(image8.width, image8.height);
  const bool grey = image8.channels < 3;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      for (int c = 0; c < 3; ++c) image.at(x, y)[c] = image8.value(x, y, grey ? 0 : c) / 255.0;
    }
  }
  return image;
}

}  // namespace hillray
