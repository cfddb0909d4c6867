#pragma once
// PNG without OpenImageIO: every render writes a PNG and every golden test reads two, and
// OpenImageIO costs 0.3 s of start-up per process (docs/performance.md). Files are read
// through libpng and written by hand, their image data compressed by libdeflate.

#include "image/image_files.hpp"

#include <filesystem>

namespace hillray::image_files::png {

// Writes 8- or 16-bit samples, 1 to 4 channels (grey, grey + alpha, RGB, RGB + alpha; alpha
// straight, as PNG defines it), with gAMA 1.0 (linear, as POV-Ray writes with
// File_Gamma=1.0) and no sRGB chunk; the rows with the Sub filter, in one IDAT chunk (more past 2 GiB). Throws
// std::runtime_error with the system's message, not prefixed with the file name; `path` may
// then be partly written.
void write(const std::filesystem::path& path, const Raster& raster);

// Whether the file starts with the PNG signature (false if it cannot be read).
bool hasPngSignature(const std::filesystem::path& path);

// Reads the samples as stored, 8 or 16 bits: palettes become RGB, grey below 8 bits becomes
// 8-bit grey, a tRNS chunk becomes an alpha channel. gAMA, sRGB and iCCP are ignored: the
// values are not converted. Throws std::runtime_error like write.
Raster read(const std::filesystem::path& path);

}  // namespace hillray::image_files::png
