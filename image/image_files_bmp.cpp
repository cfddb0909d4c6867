#include "image/image_files_bmp.hpp"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace hillray::image_files::bmp {
namespace {

constexpr std::size_t kFileHeaderSize = 14;
constexpr std::uint32_t kCoreHeaderSize = 12;
constexpr std::uint32_t kInfoHeaderSize = 40;
constexpr std::uint32_t kBiRgb = 0;
constexpr std::uint32_t kBiRle8 = 1;
constexpr std::uint32_t kBiRle4 = 2;
constexpr std::uint32_t kBiBitfields = 3;
// At most 2^28 pixels: a guard against absurd headers.
constexpr unsigned long long kMaxPixels = 1ull << 28;

std::uint32_t u16At(const std::vector<unsigned char>& b, std::size_t at) {
  return std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8;
}
std::uint32_t u32At(const std::vector<unsigned char>& b, std::size_t at) {
  return u16At(b, at) | u16At(b, at + 2) << 16;
}
std::int32_t i32At(const std::vector<unsigned char>& b, std::size_t at) {
  return static_cast<std::int32_t>(u32At(b, at));
}

void putU16(std::vector<unsigned char>& b, std::uint32_t v) {
  b.push_back(static_cast<unsigned char>(v & 0xff));
  b.push_back(static_cast<unsigned char>((v >> 8) & 0xff));
}
void putU32(std::vector<unsigned char>& b, std::uint32_t v) {
  putU16(b, v & 0xffff);
  putU16(b, v >> 16);
}

// Bytes of one row of `width` samples of `bits` bits, padded to a multiple of 4.
std::size_t rowBytes(std::uint64_t width, unsigned bits) {
  return static_cast<std::size_t>(((width * bits + 31) / 32) * 4);
}

std::vector<unsigned char> readAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(std::strerror(errno));
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error(std::strerror(errno));
  return bytes;
}

}  // namespace

bool hasBmpSignature(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[2];
  return in && in.read(magic, 2) && magic[0] == 'B' && magic[1] == 'M';
}

Raster read(const std::filesystem::path& path) {
  const std::vector<unsigned char> b = readAll(path);
  if (b.size() < kFileHeaderSize + kCoreHeaderSize || b[0] != 'B' || b[1] != 'M') {
    throw std::runtime_error("not a BMP file");
  }
  const std::uint32_t dataOffset = u32At(b, 10);
  const std::uint32_t headerSize = u32At(b, kFileHeaderSize);
  const std::size_t h = kFileHeaderSize;
  std::int64_t width = 0;
  std::int64_t height = 0;
  unsigned bits = 0;
  std::uint32_t compression = kBiRgb;
  std::uint32_t paletteCount = 0;
  std::size_t paletteEntryBytes = 4;
  if (headerSize == kCoreHeaderSize) {
    width = u16At(b, h + 4);
    height = u16At(b, h + 6);
    bits = u16At(b, h + 10);
    paletteEntryBytes = 3;
  } else if (headerSize >= kInfoHeaderSize && b.size() >= h + headerSize) {
    width = i32At(b, h + 4);
    height = i32At(b, h + 8);
    bits = u16At(b, h + 14);
    compression = u32At(b, h + 16);
    paletteCount = u32At(b, h + 32);
  } else {
    throw std::runtime_error("BMP header of " + std::to_string(headerSize) +
                             " bytes is not one hillray reads (12, 40, 108 or 124)");
  }
  if (compression == kBiRle8 || compression == kBiRle4) {
    throw std::runtime_error("run-length-compressed BMP files are not read; save it uncompressed");
  }
  const bool topDown = height < 0;
  if (topDown) height = -height;
  if (width <= 0 || height <= 0) throw std::runtime_error("empty BMP image");
  if (static_cast<unsigned long long>(width) * static_cast<unsigned long long>(height) >
      kMaxPixels) {
    throw std::runtime_error("BMP image too large (" + std::to_string(width) + "x" +
                             std::to_string(height) + ")");
  }
  const bool paletted = bits == 1 || bits == 4 || bits == 8;
  if (!paletted && bits != 24 && bits != 32) {
    throw std::runtime_error("BMP files of " + std::to_string(bits) +
                             " bits per pixel are not read (1, 4, 8, 24 and 32 are)");
  }
  if (compression == kBiBitfields) {
    // Only the masks that make BI_BITFIELDS the same as BI_RGB: 32 bits, B G R x bytes.
    const std::size_t masks = headerSize == kInfoHeaderSize ? h + headerSize : h + 40;
    if (bits != 32 || b.size() < masks + 12 || u32At(b, masks) != 0x00ff0000u ||
        u32At(b, masks + 4) != 0x0000ff00u || u32At(b, masks + 8) != 0x000000ffu) {
      throw std::runtime_error("BMP bit-field layouts other than 32-bit 8-8-8 are not read");
    }
  } else if (compression != kBiRgb) {
    throw std::runtime_error("BMP compression " + std::to_string(compression) + " is not read");
  }

  std::vector<std::uint8_t> palette;  // R G B per entry
  if (paletted) {
    const std::uint32_t entries = paletteCount == 0 ? (1u << bits) : paletteCount;
    if (entries > 256) throw std::runtime_error("BMP palette of more than 256 entries");
    const std::size_t at = h + headerSize;
    if (b.size() < at + entries * paletteEntryBytes) {
      throw std::runtime_error("BMP file ends inside its palette");
    }
    for (std::uint32_t i = 0; i < entries; ++i) {
      const std::size_t e = at + i * paletteEntryBytes;
      palette.insert(palette.end(), {b[e + 2], b[e + 1], b[e]});
    }
  }

  const std::size_t stride = rowBytes(static_cast<std::uint64_t>(width), bits);
  if (dataOffset > b.size() || b.size() - dataOffset < stride * static_cast<std::size_t>(height)) {
    throw std::runtime_error("BMP file ends inside its pixels");
  }
  Raster raster;
  raster.width = static_cast<int>(width);
  raster.height = static_cast<int>(height);
  raster.channels = 3;
  raster.type = SampleType::uint8;
  raster.allocate();
  for (int y = 0; y < raster.height; ++y) {
    const int fileRow = topDown ? y : raster.height - 1 - y;
    const unsigned char* row = b.data() + dataOffset + stride * static_cast<std::size_t>(fileRow);
    std::uint8_t* out = raster.u8.data() + static_cast<std::size_t>(y) * raster.width * 3;
    for (int x = 0; x < raster.width; ++x, out += 3) {
      if (!paletted) {
        const unsigned char* px = row + static_cast<std::size_t>(x) * (bits / 8);
        out[0] = px[2];
        out[1] = px[1];
        out[2] = px[0];
        continue;
      }
      const std::size_t bit = static_cast<std::size_t>(x) * bits;
      const unsigned shift = 8 - bits - static_cast<unsigned>(bit % 8);  // leftmost pixel first
      const unsigned index = (row[bit / 8] >> shift) & ((1u << bits) - 1);
      if (index * 3 + 2 >= palette.size()) {
        throw std::runtime_error("BMP pixel index " + std::to_string(index) +
                                 " lies beyond its palette");
      }
      std::memcpy(out, palette.data() + index * 3, 3);
    }
  }
  return raster;
}

void write(const std::filesystem::path& path, const Raster& raster) {
  if (raster.type != SampleType::uint8 || (raster.channels != 1 && raster.channels != 3)) {
    throw std::runtime_error("BMP holds 8-bit grey or RGB samples only (no alpha, no 16 bits)");
  }
  const std::size_t stride = rowBytes(static_cast<std::uint64_t>(raster.width), 24);
  const std::size_t dataBytes = stride * static_cast<std::size_t>(raster.height);
  std::vector<unsigned char> b;
  b.reserve(kFileHeaderSize + kInfoHeaderSize + dataBytes);
  b.push_back('B');
  b.push_back('M');
  putU32(b, static_cast<std::uint32_t>(kFileHeaderSize + kInfoHeaderSize + dataBytes));
  putU32(b, 0);
  putU32(b, static_cast<std::uint32_t>(kFileHeaderSize + kInfoHeaderSize));
  putU32(b, kInfoHeaderSize);
  putU32(b, static_cast<std::uint32_t>(raster.width));
  putU32(b, static_cast<std::uint32_t>(raster.height));  // positive: bottom-up
  putU16(b, 1);                                          // planes
  putU16(b, 24);
  putU32(b, kBiRgb);
  putU32(b, static_cast<std::uint32_t>(dataBytes));
  putU32(b, 2835);  // 72 dpi
  putU32(b, 2835);
  putU32(b, 0);
  putU32(b, 0);
  for (int y = raster.height - 1; y >= 0; --y) {
    const std::size_t start = b.size();
    for (int x = 0; x < raster.width; ++x) {
      const std::uint8_t* px =
          raster.u8.data() + (static_cast<std::size_t>(y) * raster.width + x) * raster.channels;
      const bool grey = raster.channels == 1;
      b.insert(b.end(), {px[grey ? 0 : 2], px[grey ? 0 : 1], px[0]});
    }
    b.resize(start + stride, 0);
  }
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) throw std::runtime_error(std::strerror(errno));
  const bool written = std::fwrite(b.data(), 1, b.size(), file) == b.size();
  const int savedErrno = errno;
  if (std::fclose(file) != 0 || !written) {
    throw std::runtime_error(std::strerror(written ? errno : savedErrno));
  }
}

}  // namespace hillray::image_files::bmp
