#pragma once
// Channel-by-channel comparison of two 8-bit images, as `hillray compare` reports it.

#include "image/image.hpp"

namespace hillray {

struct ImageDifference {
  long long values = 0;           // channel values compared (width * height * 3)
  long long equalValues = 0;
  double exactMatchPercent = 0;   // 100 * equalValues / values
  int maxDifference = 0;          // largest |a - b| over all channel values, 0..255
  double rmse = 0;                // root mean square of (a - b), in 8-bit units
  double psnr = 0;                // 20 log10(255 / rmse) dB; +infinity when identical
  // |a - b| per channel times kDifferenceAmplification, clamped to 255, so that a 1-LSB
  // error shows as 16 and anything of 16 LSB or more as full intensity; black where equal.
  Image8 differenceImage;
};

inline constexpr int kDifferenceAmplification = 16;

// Both images must have the same size and channel count; throws std::invalid_argument
// otherwise. `values` counts width * height * channels (3 for the RGB images readImage8 gives).
ImageDifference compareImages(const Image8& a, const Image8& b);

}  // namespace hillray
