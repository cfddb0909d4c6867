#pragma once
// Runs the installed POV-Ray 3.7 hermetically with the reference recipe of
// povray-reference.md section 0 (no display, no antialiasing, 8-bit PNG, linear file gamma).

#include "render/image.hpp"

#include <filesystem>

namespace hillray {

// True when a `povray` executable is on PATH.
bool povrayAvailable();

// Renders `povFile` at width x height into `outputPng` and returns the image read back.
// Throws std::runtime_error with POV-Ray's own message when it fails.
Image8 renderWithPovray(const std::filesystem::path& povFile, int width, int height,
                        const std::filesystem::path& outputPng);

}  // namespace hillray
