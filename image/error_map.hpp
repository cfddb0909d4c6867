#pragma once
// A false-colour picture of where an image's error lies: per pixel, the largest channel error
// against a reference (on colours clamped to [0, 1], in 8-bit steps, as image_error.hpp
// measures), coloured on one fixed logarithmic scale, so that the maps of different settings
// can be compared side by side: black up to half a step (what rounding to 8 bits hides), then
// dark blue at 1 step, through purple, red and orange, to pale yellow at kErrorMapFullScale
// steps and above. `hillray accuracy` embeds one per setting in accuracy.md.

#include "image/image.hpp"

#include <array>
#include <cstdint>

namespace hillray {

// Errors of half a step or less are black (invisible once quantised).
inline constexpr double kErrorMapFloor = 0.5;
// Errors of this many steps and more get the scale's last colour: a quarter of full scale is
// already a glaring error, and the log scale keeps 1..64 in view.
inline constexpr double kErrorMapFullScale = 64.0;

// The colour for an error of `steps` 8-bit steps: black at or below kErrorMapFloor, else the
// scale's colour at log(steps / floor) / log(fullScale / floor), never black.
std::array<std::uint8_t, 3> errorMapColour(double steps);

// The map of `image` against `reference` (same size; throws std::invalid_argument otherwise).
Image8 errorMap(const Image& image, const Image& reference);

// The scale itself, `width` x `height`: kErrorMapFloor on the left to kErrorMapFullScale on the
// right, logarithmically.
Image8 errorMapLegend(int width, int height);

}  // namespace hillray
