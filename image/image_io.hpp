#pragma once
// Reading and writing image files; the format comes from the file name's extension.
//
// PNG is written and read with libpng, and binary PPM (PGM) by hand, in the process; every
// other format (OpenEXR, TIFF, JPEG, ...) goes through OpenImageIO, which is loaded only when
// such a file is first met (image_files_oiio_loader.hpp): OpenImageIO costs 0.3 s of start-up
// per process (docs/performance.md). Files are read as what their content says they are.
//
// Colour values are linear, as POV-Ray writes them with File_Gamma=1.0: integer formats store
// floor(clamp(v, 0, 1) * max + 0.5) with max 255 or 65535 (quantise8, quantise16), PNGs say
// gAMA 1.0; OpenEXR stores 32-bit floats, unclamped. Alpha is straight (not premultiplied)
// in every format: colour channels hold the pixel's colour whatever its alpha; note that
// OpenEXR's own convention is premultiplied colour.

#include "image/image.hpp"
#include "image/quantised_frame.hpp"

#include <filesystem>

namespace hillray {

struct ImageWriteOptions {
  // 8 or 16, for formats of integer samples: PNG, PPM and TIFF hold 16; for formats that hold
  // only 8 (JPEG, BMP, ...) 16 is refused. Formats of floating-point samples (.exr, .hdr)
  // always hold 32-bit floats, whatever this says.
  int bitsPerChannel = 8;
  // Write Image::alpha (1 everywhere if the image has none) as a fourth channel. Only for
  // formats that hold alpha (PNG, TIFF, OpenEXR, ...): for others writing fails.
  bool alpha = false;
};

// Writes `image` in the format its extension names. The file is written under a temporary name
// beside `path` and renamed (platform/atomic_file.hpp), so an interrupted or failed write never
// leaves a broken or half-written image at `path`, nor the temporary file. Throws std::runtime_error on failure.
void writeImage(const std::filesystem::path& path, const Image& image,
                const ImageWriteOptions& options = {});
// Writes the frame's samples as they are, for a format of integer samples: the file writeImage
// makes of an Image holding the colours and alpha the frame was quantised from.
// options.bitsPerChannel and options.alpha must be the frame's (std::invalid_argument if not);
// a format of floating-point samples is refused (it needs the linear colours).
void writeImage(const std::filesystem::path& path, const QuantisedFrame& frame,
                const ImageWriteOptions& options);
// Writes 8-bit samples as they are: 1 to 4 channels (grey, grey + alpha, RGB, RGB + alpha).
// Formats of floating-point samples get value / 255.
void writeImage8(const std::filesystem::path& path, const Image8& image);

// Throws the error writeImage would give for a format it does not know, for options the
// format cannot honour, or for a directory that does not exist, before any time is spent
// making the image.
void checkImageOutputPath(const std::filesystem::path& path,
                          const ImageWriteOptions& options = {});

// Whether files of this name are written with floating-point samples (.exr, .hdr), for which
// ImageWriteOptions::bitsPerChannel does not apply. Throws as checkImageOutputPath does for a
// name it cannot write.
bool writesFloatSamples(const std::filesystem::path& path);

// Reads any format as 8-bit RGB: alpha dropped, grey repeated in R, G and B, 16-bit samples
// rounded to the nearest 8-bit value, floating-point ones clamped and quantised.
Image8 readImage8(const std::filesystem::path& path);

// Reads any format as linear colour: integer samples divided by 255 or 65535, floating-point
// ones as stored; grey is repeated in R, G and B, and alpha, if the file has it, goes to
// Image::alpha (straight).
Image readImage(const std::filesystem::path& path);

}  // namespace hillray
