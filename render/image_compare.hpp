#pragma once
// Channel-by-channel comparison of two 8-bit images, as `hillray compare` reports it.

#include "render/image.hpp"

namespace hillray {

struct ImageDifference {
  long long values = 0;           // channel values compared (width * height * 3)
  long long equalValues = 0;
  double exactMatchPercent = 0;   // 100 * equalValues / values
  int maxDifference = 0;          // largest |a - b| over all channel values, 0..255
  double rmse = 0;                // root mean square of (a - b), in 8-bit units
  double psnr = 0;                // 20 log10(255 / rmse) dB; +infinity when identical
  Image8 differenceImage;         // |a - b| per channel, amplified so small errors show
};

// Both images must have the same size; throws std::invalid_argument otherwise.
ImageDifference compareImages(const Image8& a, const Image8& b);

}  // namespace hillray
