#include "image/image_io.hpp"

#include "image/image_file_formats.hpp"
#include "image/image_files.hpp"
#include "platform/atomic_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

namespace hillray {
namespace {

namespace fs = std::filesystem;
using image_files::Raster;
using image_files::SampleType;

std::runtime_error writeError(const fs::path& path, const std::string& what) {
  return std::runtime_error("cannot write image '" + path.string() + "': " + what);
}

std::runtime_error readError(const fs::path& path, const std::string& what) {
  return std::runtime_error("cannot read image '" + path.string() + "': " + what);
}

// The format chosen to write a file, and what it can write there.
struct OutputFormat {
  const image_files::FileFormatInfo* format = nullptr;
  image_files::OutputSupport support;
};

// The format `path`'s extension names; throws if there is none. Asks OpenImageIO (loading
// it) only for extensions no other format names.
OutputFormat outputFormatFor(const fs::path& path) {
  const std::string extension = image_files::lowercaseExtension(path);
  if (extension.empty()) {
    throw writeError(path, "no file extension to choose an image format from "
                           "(use .png, .ppm, .tif, .jpg, ...)");
  }
  const image_files::FileFormatInfo& format = image_files::formatForExtension(extension);
  image_files::OutputSupport support;
  try {
    support = format.outputSupport(path);
  } catch (const std::runtime_error& e) {
    throw writeError(path, e.what());
  }
  if (!support.writable) {
    throw writeError(path, "unknown image file extension '" + path.extension().string() + "'");
  }
  return {&format, support};
}

void checkAlpha(const fs::path& path, const OutputFormat& format, bool alpha) {
  if (alpha && !format.support.alpha) {
    throw writeError(path, "the '" + path.extension().string() +
                               "' format cannot hold an alpha channel (.png, .tif and .exr can)");
  }
}

OutputFormat checkedOutputFormat(const fs::path& path, const ImageWriteOptions& options) {
  if (options.bitsPerChannel != 8 && options.bitsPerChannel != 16) {
    throw writeError(path, "bits per channel must be 8 or 16, not " +
                               std::to_string(options.bitsPerChannel));
  }
  const OutputFormat format = outputFormatFor(path);
  checkAlpha(path, format, options.alpha);
  if (options.bitsPerChannel == 16 && !format.support.sixteenBits && !format.support.floatSamples) {
    throw writeError(path, "the '" + path.extension().string() +
                               "' format cannot hold 16 bits per channel (.png, .ppm and .tif can)");
  }
  return format;
}

// Writes `raster` to a temporary file beside `path` and renames it onto `path`; on any
// failure nothing is left behind and `path` is untouched.
void writeRaster(const fs::path& path, const OutputFormat& format, const Raster& raster) {
  try {
    platform::writeFileAtomically(
        path, [&](const fs::path& temporary) { format.format->write(temporary, raster); });
  } catch (const std::runtime_error& e) {
    throw writeError(path, e.what());
  }
}

std::string describeSize(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

// A sample for a file of 32-bit floats (OpenEXR, Radiance HDR): the value rounded to float,
// but finite: beyond the largest value the file holds (OutputSupport::largestFloat: 3.4e38 for
// OpenEXR, just below 2^127 for HDR) it would be infinity or wrap round, so it is written as
// that largest value (of its sign), and a NaN as 0. PNG and the other integer formats clamp to
// [0, 1] (quantise8); a float file keeps every value it can hold (docs/robustness.md,
// "Colours").
float finiteFloatSample(double value, double largest) {
  if (std::isnan(value)) return 0.0f;
  if (!(largest > 0.0)) largest = FLT_MAX;
  return static_cast<float>(std::clamp(value, -largest, largest));
}

// RGB (+ alpha) samples of `image`, as `format` stores them.
Raster rasterOf(const Image& image, const OutputFormat& format, const ImageWriteOptions& options) {
  Raster raster;
  raster.width = image.width;
  raster.height = image.height;
  raster.channels = options.alpha ? 4 : 3;
  raster.type = format.support.floatSamples    ? SampleType::float32
                : options.bitsPerChannel == 16 ? SampleType::uint16
                                               : SampleType::uint8;
  raster.allocate();
  if (raster.type == SampleType::uint8) {
    quantiseSamples(image.pixels, image.alpha, options.alpha, raster.u8.data());
  } else if (raster.type == SampleType::uint16) {
    quantiseSamples(image.pixels, image.alpha, options.alpha, raster.u16.data());
  } else {
    const int channels = raster.channels;
    const auto alphaOf = [&](size_t p) { return image.alpha.empty() ? 1.0 : image.alpha[p]; };
    for (size_t p = 0; p < image.pixels.size(); ++p) {
      const Color& colour = image.pixels[p];
      const double values[4] = {colour.r, colour.g, colour.b, options.alpha ? alphaOf(p) : 0.0};
      for (int c = 0; c < channels; ++c)
        raster.f32[p * channels + c] = finiteFloatSample(values[c], format.support.largestFloat);
    }
  }
  return raster;
}

// Grey (+ alpha) or RGB (+ alpha) as RGB (+ alpha): grey repeated in R, G and B.
int sourceChannel(int channels, int c) {
  const bool grey = channels < 3;
  if (c < 3) return grey ? 0 : c;
  return channels - 1;  // alpha
}

bool hasAlpha(int channels) { return channels == 2 || channels == 4; }

Raster readRaster(const fs::path& path, std::optional<SampleType> type) {
  try {
    // By content, whatever the name: the formats that recognise their own content (PNG,
    // binary PGM/PPM) first, then the catch-all, OpenImageIO, which knows formats by name or
    // content. A file that cannot be opened is reported without loading OpenImageIO.
    if (FILE* file = std::fopen(path.c_str(), "rb")) {
      std::fclose(file);
    } else {
      throw std::runtime_error(std::strerror(errno));
    }
    for (const image_files::FileFormatInfo& format : image_files::fileFormats()) {
      if (!format.recognises || format.recognises(path)) return format.read(path, type);
    }
    throw std::runtime_error("no image format recognises the file");  // unreachable: a catch-all
  } catch (const std::runtime_error& e) {
    throw readError(path, e.what());
  }
}

void checkRead(const fs::path& path, const Raster& raster) {
  if (raster.width <= 0 || raster.height <= 0 || raster.channels <= 0 ||
      raster.channels > 4) {
    throw readError(path, "empty image");
  }
}

}  // namespace

bool writesFloatSamples(const fs::path& path) { return outputFormatFor(path).support.floatSamples; }

void checkImageOutputPath(const fs::path& path, const ImageWriteOptions& options) {
  checkedOutputFormat(path, options);
  const fs::path directory = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code error;
  if (!fs::is_directory(directory, error)) {
    throw writeError(path, "directory '" + directory.string() + "' does not exist");
  }
}

void writeImage(const fs::path& path, const Image& image, const ImageWriteOptions& options) {
  if (image.width <= 0 || image.height <= 0) {
    throw writeError(path, "empty image (" + describeSize(image.width, image.height) + ")");
  }
  const size_t pixelCount = static_cast<size_t>(image.width) * image.height;
  if (image.pixels.size() != pixelCount) {
    throw writeError(path, "image holds " + std::to_string(image.pixels.size()) +
                               " pixels, expected " + std::to_string(pixelCount));
  }
  if (!image.alpha.empty() && image.alpha.size() != pixelCount) {
    throw writeError(path, "image holds " + std::to_string(image.alpha.size()) +
                               " alpha values, expected " + std::to_string(pixelCount));
  }
  const OutputFormat format = checkedOutputFormat(path, options);
  writeRaster(path, format, rasterOf(image, format, options));
}

void writeImage(const fs::path& path, const QuantisedFrame& frame, const ImageWriteOptions& options) {
  if (options.bitsPerChannel != frame.bits() || options.alpha != frame.hasAlpha()) {
    throw std::invalid_argument("writeImage: the options are not the quantised frame's bits and channels");
  }
  const OutputFormat format = checkedOutputFormat(path, options);
  if (format.support.floatSamples) {
    throw writeError(path, "the '" + path.extension().string() +
                               "' format holds floating-point samples, not a quantised frame's");
  }
  writeRaster(path, format, frame.raster());
}

void writeImage8(const fs::path& path, const Image8& image) {
  if (image.width <= 0 || image.height <= 0 || image.channels <= 0) {
    throw writeError(path, "empty image (" + describeSize(image.width, image.height) + ")");
  }
  if (image.channels > 4) {
    throw writeError(path, std::to_string(image.channels) + " channels: at most 4 are written");
  }
  const size_t expectedValues =
      static_cast<size_t>(image.width) * image.height * image.channels;
  if (image.values.size() != expectedValues) {
    throw writeError(path, "image holds " + std::to_string(image.values.size()) +
                               " values, expected " + std::to_string(expectedValues));
  }

  // The format is chosen from the target's extension before anything touches the disk.
  const OutputFormat format = outputFormatFor(path);
  checkAlpha(path, format, hasAlpha(image.channels));

  Raster raster;
  raster.width = image.width;
  raster.height = image.height;
  raster.channels = image.channels;
  if (format.support.floatSamples) {
    raster.type = SampleType::float32;
    raster.f32.reserve(image.values.size());
    for (std::uint8_t v : image.values) raster.f32.push_back(static_cast<float>(v / 255.0));
  } else {
    raster.type = SampleType::uint8;
    raster.u8.assign(image.values.begin(), image.values.end());
  }
  writeRaster(path, format, raster);
}

Image8 readImage8(const fs::path& path) {
  const Raster raster = readRaster(path, SampleType::uint8);
  checkRead(path, raster);

  constexpr int kRgbChannels = 3;
  Image8 image;
  image.width = raster.width;
  image.height = raster.height;
  image.channels = kRgbChannels;
  const size_t pixelCount = static_cast<size_t>(image.width) * image.height;
  image.values.resize(pixelCount * kRgbChannels);
  for (size_t p = 0; p < pixelCount; ++p) {
    for (int c = 0; c < kRgbChannels; ++c) {
      const size_t from = p * raster.channels + sourceChannel(raster.channels, c);
      std::uint8_t value = 0;
      switch (raster.type) {
        case SampleType::uint8: value = raster.u8[from]; break;
        // Nearest 8-bit value; 65535 is odd, so there are no ties.
        case SampleType::uint16:
          value = static_cast<std::uint8_t>((raster.u16[from] * 255u + 32767u) / 65535u);
          break;
        case SampleType::float32: value = quantise8(raster.f32[from]); break;
      }
      image.values[p * kRgbChannels + c] = value;
    }
  }
  return image;
}

Image readImage(const fs::path& path) {
  const Raster raster = readRaster(path, std::nullopt);
  checkRead(path, raster);

  Image image(raster.width, raster.height);
  const bool alpha = hasAlpha(raster.channels);
  if (alpha) image.alpha.resize(image.pixels.size());
  const auto valueAt = [&](size_t i) {
    switch (raster.type) {
      case SampleType::uint8: return raster.u8[i] / 255.0;
      case SampleType::uint16: return raster.u16[i] / 65535.0;
      case SampleType::float32: return static_cast<double>(raster.f32[i]);
    }
    return 0.0;
  };
  for (size_t p = 0; p < image.pixels.size(); ++p) {
    const size_t base = p * raster.channels;
    image.pixels[p] = Color(valueAt(base + sourceChannel(raster.channels, 0)),
                            valueAt(base + sourceChannel(raster.channels, 1)),
                            valueAt(base + sourceChannel(raster.channels, 2)));
    if (alpha) image.alpha[p] = valueAt(base + sourceChannel(raster.channels, 3));
  }
  return image;
}

}  // namespace hillray
