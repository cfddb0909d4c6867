#include "image/image_file_formats.hpp"

#include "image/image_files_bmp.hpp"
#include "image/image_files_oiio_loader.hpp"
#include "image/image_files_png.hpp"
#include "image/image_files_pnm.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cfloat>
#include <cstddef>
#include <string>

namespace hillray::image_files {
namespace {

namespace fs = std::filesystem;

// The extensions OpenImageIO writes with 16-bit integer samples (TIFF, and the netpbm names
// other than .ppm, which the pnm row writes); the others it writes in 8 bits (JPEG, BMP, ...)
// or in floats.
constexpr std::array<std::string_view, 4> kSixteenBitExtensions{".tif", ".tiff", ".pgm", ".pnm"};

// The largest finite values of the float files: OpenEXR's 32-bit float channels hold up to
// FLT_MAX (3.4e38); Radiance HDR shares one 8-bit exponent per pixel (RGBE), which holds values
// below 2^127 (1.7e38), and an encoder given more wraps the exponent round to a black pixel:
// the largest float below 2^127.
constexpr double largestExrSample = FLT_MAX;
constexpr double largestRgbeSample = 0x1.fffffep126;

// OpenImageIO's answer for the extension; formats of floating-point samples are written as
// 32-bit floats.
OutputSupport openImageIOSupport(const fs::path& path) {
  const oiio::FormatSupport support = oiio::formatSupport(path);
  const std::string extension = lowercaseExtension(path);
  const bool sixteenBits = std::find(kSixteenBitExtensions.begin(), kSixteenBitExtensions.end(),
                                     extension) != kSixteenBitExtensions.end();
  const bool exr = extension == ".exr", hdr = extension == ".hdr";
  return {support.writable, support.alpha, exr || hdr, sixteenBits,
          hdr ? largestRgbeSample : exr ? largestExrSample : 0.0};
}

constexpr std::array<FileFormatInfo, 4> kFileFormats{{
    {FileFormat::png, ".png", png::hasPngSignature,
     [](const fs::path&) { return OutputSupport{true, true, false, true}; }, png::write,
     [](const fs::path& path, std::optional<SampleType>) { return png::read(path); }},
    {FileFormat::pnm, ".ppm", pnm::hasBinaryPnmSignature,
     [](const fs::path&) { return OutputSupport{true, false, false, true}; }, pnm::write,
     [](const fs::path& path, std::optional<SampleType>) { return pnm::read(path); }},
    {FileFormat::bmp, ".bmp", bmp::hasBmpSignature,
     [](const fs::path&) { return OutputSupport{true, false, false}; }, bmp::write,
     [](const fs::path& path, std::optional<SampleType>) { return bmp::read(path); }},
    {FileFormat::openImageIO, "", nullptr, openImageIOSupport, oiio::write, oiio::read},
}};

// Every member has its row, at its enumerator's index; the catch-all (no extension, no
// content test) is the last row and the only one.
constexpr bool tableIsComplete() {
  for (std::size_t i = 0; i < kFileFormats.size(); ++i) {
    if (static_cast<std::size_t>(kFileFormats[i].format) != i) return false;
    const FileFormatInfo& row = kFileFormats[i];
    const bool last = i + 1 == kFileFormats.size();
    // The catch-all has neither an extension nor a content test; every other row has both.
    if (row.extension.empty() != last || (row.recognises == nullptr) != last) return false;
  }
  return static_cast<std::size_t>(FileFormat::openImageIO) + 1 == kFileFormats.size();
}
static_assert(tableIsComplete(),
              "the image file format table must list every FileFormat, in order, catch-all last");

}  // namespace

std::string lowercaseExtension(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

std::span<const FileFormatInfo> fileFormats() { return kFileFormats; }

const FileFormatInfo& fileFormat(FileFormat format) {
  return kFileFormats[static_cast<std::size_t>(format)];
}

const FileFormatInfo& formatForExtension(std::string_view extension) {
  for (const FileFormatInfo& info : kFileFormats) {
    if (!info.extension.empty() && info.extension == extension) return info;
  }
  return kFileFormats.back();
}

}  // namespace hillray::image_files
