#include "image/image_files_pnm.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace hillray::image_files::pnm {
namespace {

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// At most 2^28 pixels: a guard against absurd headers.
constexpr unsigned long long kMaxPixels = 1ull << 28;

// The next header number: whitespace and # comments (to the end of the line) skipped.
unsigned long headerNumber(std::FILE* file) {
  int c = std::fgetc(file);
  while (c == '#' || c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f') {
    if (c == '#') {
      while (c != '\n' && c != EOF) c = std::fgetc(file);
    }
    c = std::fgetc(file);
  }
  if (c < '0' || c > '9') throw std::runtime_error("malformed PNM header");
  unsigned long value = 0;
  while (c >= '0' && c <= '9') {
    value = value * 10 + static_cast<unsigned long>(c - '0');
    if (value > 1000000000ul) throw std::runtime_error("malformed PNM header: number too large");
    c = std::fgetc(file);
  }
  // Exactly one whitespace character ends the number (and, after maxval, the header).
  if (c != ' ' && c != '\t' && c != '\n' && c != '\r' && c != '\v' && c != '\f') {
    throw std::runtime_error("malformed PNM header");
  }
  return value;
}

}  // namespace

bool hasBinaryPnmSignature(const std::filesystem::path& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) return false;
  char magic[2];
  return std::fread(magic, 1, 2, file.get()) == 2 && magic[0] == 'P' &&
         (magic[1] == '5' || magic[1] == '6');
}

Raster read(const std::filesystem::path& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throw std::runtime_error(std::strerror(errno));
  char magic[2];
  if (std::fread(magic, 1, 2, file.get()) != 2 || magic[0] != 'P' ||
      (magic[1] != '5' && magic[1] != '6')) {
    throw std::runtime_error("not a binary PGM or PPM file");
  }
  const unsigned long width = headerNumber(file.get());
  const unsigned long height = headerNumber(file.get());
  const unsigned long maxval = headerNumber(file.get());
  if (width == 0 || height == 0) throw std::runtime_error("empty image");
  if (static_cast<unsigned long long>(width) * height > kMaxPixels) {
    throw std::runtime_error("image too large (" + std::to_string(width) + "x" +
                             std::to_string(height) + ")");
  }
  if (maxval == 0 || maxval > 65535) {
    throw std::runtime_error("PNM maxval " + std::to_string(maxval) + " is not 1 to 65535");
  }

  Raster raster;
  raster.width = static_cast<int>(width);
  raster.height = static_cast<int>(height);
  raster.channels = magic[1] == '6' ? 3 : 1;
  const bool wide = maxval > 255;  // two bytes per sample, most significant first
  const std::size_t needed = raster.sampleCount() * (wide ? 2 : 1);
  // A header may claim 2^28 pixels in a file of a few bytes: what is not in the file is not
  // allocated (and zeroed) first.
  std::error_code sizeError;
  const std::uintmax_t fileBytes = std::filesystem::file_size(path, sizeError);
  const long headerBytes = std::ftell(file.get());
  if (!sizeError && headerBytes >= 0 && fileBytes >= std::uintmax_t(headerBytes) &&
      fileBytes - std::uintmax_t(headerBytes) < needed) {
    throw std::runtime_error("the file holds " + std::to_string(fileBytes - std::uintmax_t(headerBytes)) +
                             " bytes of samples, a " + std::to_string(width) + "x" + std::to_string(height) +
                             " image needs " + std::to_string(needed));
  }
  std::vector<unsigned char> bytes(needed);
  if (std::fread(bytes.data(), 1, bytes.size(), file.get()) != bytes.size()) {
    throw std::runtime_error(std::ferror(file.get()) ? std::strerror(errno)
                                                     : "file ends before its last sample");
  }
  const auto sample = [&](size_t i) -> unsigned {
    return wide ? (unsigned(bytes[2 * i]) << 8) | bytes[2 * i + 1] : bytes[i];
  };
  if (maxval == 255) {
    raster.type = SampleType::uint8;
    raster.u8.assign(bytes.begin(), bytes.end());
  } else if (maxval == 65535) {
    raster.type = SampleType::uint16;
    raster.u16.resize(raster.sampleCount());
    for (size_t i = 0; i < raster.u16.size(); ++i) raster.u16[i] = static_cast<std::uint16_t>(sample(i));
  } else {
    raster.type = SampleType::float32;
    raster.f32.resize(raster.sampleCount());
    for (size_t i = 0; i < raster.f32.size(); ++i) {
      const unsigned value = sample(i);
      if (value > maxval) throw std::runtime_error("PNM sample above maxval");
      raster.f32[i] = static_cast<float>(double(value) / double(maxval));
    }
  }
  return raster;
}

void write(const std::filesystem::path& path, const Raster& raster) {
  if (raster.channels != 1 && raster.channels != 3) {
    throw std::runtime_error("PPM holds grey or RGB, not " + std::to_string(raster.channels) +
                             " channels");
  }
  if (raster.type == SampleType::float32) {
    throw std::runtime_error("PPM holds 8- or 16-bit integer samples, not floating point");
  }
  if (raster.width <= 0 || raster.height <= 0) throw std::runtime_error("empty image");
  const bool sixteen = raster.type == SampleType::uint16;

  std::vector<unsigned char> bytes;
  if (sixteen) {  // big-endian, most significant byte first
    bytes.resize(raster.sampleCount() * 2);
    for (size_t i = 0; i < raster.u16.size(); ++i) {
      bytes[2 * i] = static_cast<unsigned char>(raster.u16[i] >> 8);
      bytes[2 * i + 1] = static_cast<unsigned char>(raster.u16[i] & 0xff);
    }
  }
  const unsigned char* data = sixteen ? bytes.data() : raster.u8.data();
  const size_t size = raster.sampleCount() * (sixteen ? 2 : 1);
  const std::string header = std::string(raster.channels == 3 ? "P6" : "P5") + "\n" +
                             std::to_string(raster.width) + " " + std::to_string(raster.height) +
                             "\n" + (sixteen ? "65535" : "255") + "\n";

  File file(std::fopen(path.c_str(), "wb"));
  const auto failure = [&](const char* what) {
    return std::runtime_error(std::string(what) + " '" + path.string() +
                              "': " + std::strerror(errno));
  };
  if (!file) throw failure("cannot create");
  if (std::fwrite(header.data(), 1, header.size(), file.get()) != header.size() ||
      std::fwrite(data, 1, size, file.get()) != size || std::fflush(file.get()) != 0) {
    throw failure("cannot write");
  }
  if (std::fclose(file.release()) != 0) throw failure("cannot write");
}

}  // namespace hillray::image_files::pnm
