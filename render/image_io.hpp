#pragma once
// Reading and writing image files through OpenImageIO; the format comes from the file name.

#include "render/image.hpp"

#include <filesystem>

namespace hillray {

// Quantises `image` to 8 bits per channel (quantise8) and writes it. The file is written
// under a temporary name beside `path` and renamed, so an interrupted or failed write never
// leaves a broken or half-written image at `path`. Throws std::runtime_error on failure.
void writeImage(const std::filesystem::path& path, const Image& image);
void writeImage8(const std::filesystem::path& path, const Image8& image);

// Throws the error writeImage would give for a format it does not know or a directory that
// does not exist, before any time is spent making the image.
void checkImageOutputPath(const std::filesystem::path& path);

// Reads any format OpenImageIO knows as 8-bit channels (RGB; alpha dropped, grey expanded).
Image8 readImage8(const std::filesystem::path& path);

}  // namespace hillray
