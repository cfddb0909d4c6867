#pragma once
// How far a rendered linear image is from a reference of the same scene: the error measures
// `hillray accuracy` reports for each antialiasing method and setting.
//
// Every measure is taken on colours clamped to [0, 1] (what an image file can hold) and given
// in 8-bit steps (1 = 1/255), per channel value (R, G and B each count once):
//   rmse            root mean square of (image - reference)
//   psnr            20 log10(255 / rmse) dB; +infinity when rmse is 0
//   maxError        the largest |image - reference|
//   shareOff        the share (0..1) of pixels with a channel whose 8-bit values (quantise8)
//                   differ by more than one step, i.e. by 2 or more: a 1-step difference can
//                   come from rounding alone and is not counted.
//
// Edge pixels are defined from the reference alone, so every method is measured on the same
// pixels: a pixel is an edge pixel when one of its channels' 8-bit value differs from the same
// channel of one of its 4-neighbours (left, right, up, down; fewer at the border) by more than
// kEdgeThreshold8. These are the silhouettes, shadow borders and texture steps where
// antialiasing matters; the measures restricted to them are in `edges`.

#include "image/image.hpp"

#include <vector>

namespace hillray {

// An edge pixel's 8-bit step to a 4-neighbour is larger than this (of 255): well above
// shading gradients across one pixel, well below a silhouette against the background.
inline constexpr int kEdgeThreshold8 = 16;

struct ErrorMeasures {
  long long pixels = 0;   // pixels measured
  double rmse = 0;        // 8-bit steps
  double psnr = 0;        // dB; +infinity when rmse is 0
  double maxError = 0;    // 8-bit steps
  double shareOff = 0;    // 0..1: pixels off by more than one 8-bit step
};

struct ImageError {
  ErrorMeasures all;    // every pixel
  ErrorMeasures edges;  // edge pixels of the reference only (pixels == 0: none, all zero)
};

// True per pixel (row-major) where `reference` has an edge, as defined above.
std::vector<bool> edgeMask(const Image& reference, int threshold8 = kEdgeThreshold8);

// Throws std::invalid_argument when the sizes differ.
ImageError measureError(const Image& image, const Image& reference,
                        int edgeThreshold8 = kEdgeThreshold8);

}  // namespace hillray
