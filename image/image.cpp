#include "image/image.hpp"

#include <emmintrin.h>  // SSE2: part of every x86-64

namespace hillray {
namespace {

// Where the quantisers read their samples: a run of doubles, or a run of pixels' channels.
// SIMD loads take two samples at once from the run's bytes (a Color is three doubles: the
// frame's samples lie in its pixels' bytes in raster order, and the load reads addresses,
// never a double past a pixel's members); a single sample is read as what it is.
struct SampleRun {
  const double* values;
  __m128d two(std::size_t i) const { return _mm_loadu_pd(values + i); }
  double at(std::size_t i) const { return values[i]; }
};

struct ChannelRun {
  static_assert(sizeof(Color) == 3 * sizeof(double));
  const Color* pixels;
  __m128d two(std::size_t i) const {
    const auto* bytes = reinterpret_cast<const unsigned char*>(pixels) + i * sizeof(double);
    return _mm_loadu_pd(reinterpret_cast<const double*>(bytes));
  }
  double at(std::size_t i) const { return pixels[i / 3][static_cast<int>(i % 3)]; }
};

// 255 * clampedUnit(v) + 0.5 (or 65535 *) for two samples, truncated to int32 in the low
// half: std::max(0.0, v) is (0 < v ? v : 0), maxpd(v, 0)'s rule; std::min(1.0, m) is
// (m < 1 ? m : 1), minpd(m, 1)'s.
inline __m128i scaledTwo(__m128d values, __m128d scale) {
  const __m128d clamped = _mm_min_pd(_mm_max_pd(values, _mm_setzero_pd()), _mm_set1_pd(1.0));
  return _mm_cvttpd_epi32(_mm_add_pd(_mm_mul_pd(scale, clamped), _mm_set1_pd(0.5)));
}

// Samples i .. i + 3's integers as four int32.
template <typename Run>
inline __m128i scaledFour(const Run& run, std::size_t i, __m128d scale) {
  return _mm_unpacklo_epi64(scaledTwo(run.two(i), scale), scaledTwo(run.two(i + 2), scale));
}

template <typename Run>
void quantise8Run(const Run& run, std::size_t count, std::uint8_t* out) {
  const __m128d scale = _mm_set1_pd(255.0);
  std::size_t i = 0;
  for (; i + 16 <= count; i += 16) {
    // Each integer lies in [0, 255]: the signed and unsigned saturating packs keep it.
    const __m128i low = _mm_packs_epi32(scaledFour(run, i, scale), scaledFour(run, i + 4, scale));
    const __m128i high = _mm_packs_epi32(scaledFour(run, i + 8, scale), scaledFour(run, i + 12, scale));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), _mm_packus_epi16(low, high));
  }
  for (; i < count; ++i) out[i] = quantise8(run.at(i));
}

template <typename Run>
void quantise16Run(const Run& run, std::size_t count, std::uint16_t* out) {
  const __m128d scale = _mm_set1_pd(65535.0);
  // Each integer lies in [0, 65535]: less 32768 it fits the signed pack, and the sign bit's
  // flip adds the 32768 back to the 16-bit pattern (SSE2 has no unsigned 32-bit pack).
  const __m128i half = _mm_set1_epi32(32768);
  const __m128i flip = _mm_set1_epi16(std::int16_t(-32768));
  std::size_t i = 0;
  for (; i + 16 <= count; i += 16) {
    for (std::size_t j = i; j < i + 16; j += 8) {
      const __m128i low = _mm_sub_epi32(scaledFour(run, j, scale), half);
      const __m128i high = _mm_sub_epi32(scaledFour(run, j + 4, scale), half);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + j), _mm_xor_si128(_mm_packs_epi32(low, high), flip));
    }
  }
  for (; i < count; ++i) out[i] = quantise16(run.at(i));
}

}  // namespace

void quantise8(const double* values, std::size_t count, std::uint8_t* out) {
  quantise8Run(SampleRun{values}, count, out);
}

void quantise16(const double* values, std::size_t count, std::uint16_t* out) {
  quantise16Run(SampleRun{values}, count, out);
}

void quantise8(std::span<const Color> pixels, std::uint8_t* out) {
  quantise8Run(ChannelRun{pixels.data()}, pixels.size() * 3, out);
}

void quantise16(std::span<const Color> pixels, std::uint16_t* out) {
  quantise16Run(ChannelRun{pixels.data()}, pixels.size() * 3, out);
}

Image8 quantise(const Image& image) {
  Image8 result;
  result.width = image.width;
  result.height = image.height;
  result.channels = 3;
  result.values.resize(image.pixels.size() * 3);
  quantise8(image.pixels, result.values.data());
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
