#pragma once
// Binary PPM and PGM (P6, P5) by hand: the format is a header and the raw samples, so this is
// exact and needs no OpenImageIO. It is also more exact than OpenImageIO 2.4's reader, which
// reads 16-bit samples above 32768 one too low.

#include "image/image_files.hpp"

#include <filesystem>

namespace hillray::image_files::pnm {

// 8- or 16-bit samples (maxval 255 or 65535; 16-bit big-endian), 1 or 3 channels: PPM has no
// alpha. Throws std::runtime_error with the system's message, not prefixed with the file name;
// `path` may then be partly written.
void write(const std::filesystem::path& path, const Raster& raster);

// Whether the file starts like a binary PGM or PPM ("P5" or "P6"); false if it cannot be read.
bool hasBinaryPnmSignature(const std::filesystem::path& path);

// Reads a binary PGM or PPM: maxval 255 gives 8-bit samples, 65535 16-bit ones, any other
// maxval floats (sample / maxval). Throws std::runtime_error like write.
Raster read(const std::filesystem::path& path);

}  // namespace hillray::image_files::pnm
