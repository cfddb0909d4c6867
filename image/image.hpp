#pragma once
// A linear-colour image, row 0 at the top (PNG order), and its 8- and 16-bit quantisation.

#include "image/color.hpp"
#include "platform/large_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace hillray {

struct Image {
  // A frame's buffers are megabytes, filled once: in huge pages where the kernel gives them
  // (platform/large_buffer.hpp).
  template <typename T>
  using Buffer = std::vector<T, platform::LargeBufferAllocator<T>>;

  int width = 0;
  int height = 0;
  Buffer<Color> pixels;  // row-major, width * height
  // Coverage per pixel (1: a primary ray met an object, 0: background), for `--alpha`;
  // empty when the image is opaque.
  Buffer<double> alpha;

  Image() = default;
  Image(int w, int h) : width(w), height(h), pixels(static_cast<size_t>(w) * h, Color(0.0)) {}

  Color& at(int x, int y) { return pixels[static_cast<size_t>(y) * width + x]; }
  const Color& at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
};

// The value clamped to [0, 1], NaN to 0: std::max(0, NaN) is its first argument, and both
// compile to a branch-free maxsd/minsd.
inline double clampedUnit(double v) { return std::min(1.0, std::max(0.0, v)); }

// floor(255 * clamp(v, 0, 1) + 0.5) in double: POV-Ray's rounding with File_Gamma=1.0
// (povray-reference.md section 2), round half up. The sum lies in [0.5, 255.5], where
// truncation towards zero is floor: one conversion instead of an inlined floor's tests.
inline std::uint8_t quantise8(double v) {
  return static_cast<std::uint8_t>(static_cast<int>(255.0 * clampedUnit(v) + 0.5));
}

// floor(65535 * clamp(v, 0, 1) + 0.5) in double: POV-Ray's +FN16 rounding, round half up
// (truncation again, the sum in [0.5, 65535.5]).
inline std::uint16_t quantise16(double v) {
  return static_cast<std::uint16_t>(static_cast<int>(65535.0 * clampedUnit(v) + 0.5));
}

// quantise8 and quantise16 of values[0..count) into out[0..count), the same values: sixteen
// samples at a time in SSE2 lanes (part of every x86-64): the clamps as maxpd/minpd (the
// comparisons std::max and std::min make, so NaN and -0 give +0 as they do), the product
// then the sum (none fused), the conversion by truncation, and packs of exact small
// integers.
void quantise8(const double* values, std::size_t count, std::uint8_t* out);
void quantise16(const double* values, std::size_t count, std::uint16_t* out);

// The same of the pixels' channels, r, g, b of each pixel in order, into out[0..3 * size).
void quantise8(std::span<const Color> pixels, std::uint8_t* out);
void quantise16(std::span<const Color> pixels, std::uint16_t* out);

// An image of 8-bit channels, as read from or written to a file.
struct Image8 {
  int width = 0;
  int height = 0;
  int channels = 3;
  std::vector<std::uint8_t> values;  // row-major, interleaved channels

  std::uint8_t value(int x, int y, int c) const {
    return values[(static_cast<size_t>(y) * width + x) * channels + c];
  }
};

Image8 quantise(const Image& image);

// The 8-bit image as linear colour, value / 255 per channel: R, G and B of RGB (+ alpha),
// grey repeated in R, G and B; alpha is dropped. quantise(linearImage(q)) == q for RGB.
Image linearImage(const Image8& image);

}  // namespace hillray
