#pragma once
// Runs the installed POV-Ray 3.7 hermetically with the reference recipe of
// povray-reference.md section 0 (no display, no antialiasing, 8-bit PNG, linear file gamma).

#include "image/image.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hillray {

// True when a `povray` executable is on PATH.
bool povrayAvailable();

// Renders `povFile` at width x height into `outputPng` and returns the image read back.
// Throws std::runtime_error with the end of POV-Ray's output when it fails; `outputPng` is
// then not touched. POV-Ray runs in a private directory created beside `outputPng` (removed
// afterwards) on a copy of the scene with plain relative names, so spaces in paths and
// povray.conf's I/O restrictions (which permit the current directory) do not matter;
// POVINI points at a generated ini so no povray.ini is read. Includes are searched beside
// `povFile`. The child gets stdin from /dev/null; its output never reaches the terminal.
// `extraOptions` are appended to the command line after the recipe's, so they override it:
// e.g. {"+A0.3", "+AM2", "+R3", "-J"} for antialiasing (povray-reference.md section 4).
Image8 renderWithPovray(const std::filesystem::path& povFile, int width, int height,
                        const std::filesystem::path& outputPng,
                        const std::vector<std::string>& extraOptions = {});

}  // namespace hillray
