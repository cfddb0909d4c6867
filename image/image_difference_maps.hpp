#pragma once
// What `hillray compare` shows of where two 8-bit RGB images differ: the pixels that differ
// most, a false-colour heat map of the differences, and images side by side.

#include "image/image.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace hillray {

struct PixelDifference {
  int x = 0;  // from the left
  int y = 0;  // from the top
  std::array<std::uint8_t, 3> a{};
  std::array<std::uint8_t, 3> b{};
  int difference = 0;  // the largest |a - b| of the three channels
};

// The `count` pixels with the largest channel difference, largest first (then top to bottom,
// left to right); only pixels that differ. The images must have the same size and 3 channels
// (throws std::invalid_argument otherwise).
std::vector<PixelDifference> worstPixels(const Image8& a, const Image8& b, std::size_t count);

// Per pixel, its largest channel difference d as a colour: black where the images agree, else
// the colour heatMapColour(d / dMax) for dMax the largest difference in the image, so that
// even a difference of one step shows at full strength when it is the largest.
Image8 heatMap(const Image8& a, const Image8& b);

// The false colour for t in (0, 1]: from blue (small) through magenta and orange to pale
// yellow (the largest); never black, so the smallest difference is visible.
std::array<std::uint8_t, 3> heatMapColour(double t);

// The images left to right, `gap` columns of mid grey between them; all must be RGB of one
// height (throws std::invalid_argument otherwise).
Image8 sideBySide(std::span<const Image8> images, int gap = 4);

}  // namespace hillray
