#pragma once
// Windows BMP by hand, as Hill's course code read it (RGBpixmap::readBMPFile: 24-bit,
// uncompressed), and a little more: the file is a small header and raw rows, so reading it
// exactly needs no OpenImageIO.
//
// Read: BITMAPCOREHEADER (12 bytes) and BITMAPINFOHEADER or its V4/V5 extensions (40, 108,
// 124 bytes); 24- and 32-bit BGR(x) samples, and 1-, 4- and 8-bit paletted ones, all
// uncompressed (BI_RGB; BI_BITFIELDS with the standard 8-8-8 masks for 32 bits); rows
// bottom-up (positive height, the usual order) or top-down (negative height). The fourth byte
// of a 32-bit sample is ignored, as Windows does for BI_RGB. Run-length-compressed files are
// refused with a message saying so.
// Written: 24-bit bottom-up BI_RGB, from 8-bit grey or RGB samples (no alpha).

#include "image/image_files.hpp"

#include <filesystem>

namespace hillray::image_files::bmp {

// 8-bit samples, 1 or 3 channels (grey is written as equal B, G, R). Throws
// std::runtime_error with the system's message, not prefixed with the file name.
void write(const std::filesystem::path& path, const Raster& raster);

// Whether the file starts like a BMP ("BM"); false if it cannot be read.
bool hasBmpSignature(const std::filesystem::path& path);

// 8-bit RGB samples, row 0 at the top whatever the file's row order. Throws
// std::runtime_error like write.
Raster read(const std::filesystem::path& path);

}  // namespace hillray::image_files::bmp
