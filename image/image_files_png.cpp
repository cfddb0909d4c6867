#include "image/image_files_png.hpp"

#include <libdeflate.h>
#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace hillray::image_files::png {
namespace {

namespace fs = std::filesystem;

// libpng reports errors by longjmp. The functions that call libpng after a setjmp (marked
// "C frame" below) hold only trivially destructible locals, so the jump skips no destructor;
// their callers own every C++ object.
struct ErrorState {
  char message[512] = "";
};

[[noreturn]] void onError(png_structp png, png_const_charp message) {
  auto* state = static_cast<ErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message ? message : "libpng error");
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}  // e.g. an unusual iCCP profile: not our concern

// At most 2^28 pixels (2 GiB of 16-bit RGBA): a guard against absurd headers.
constexpr unsigned long long kMaxPixels = 1ull << 28;
// Deflate's largest compression ratio: a 258-byte match coded in one bit for its length and
// one for its distance. A PNG's image data (at least a filter byte and one bit a pixel a row)
// is at most this many times the file's size.
constexpr unsigned long long kDeflateMaxRatio = 1032;

// The PNG signature, the first eight bytes of every PNG file.
constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
// A chunk's data is at most 2^31 - 1 bytes.
constexpr std::size_t kMaxChunkBytes = 0x7fffffff;
constexpr std::uint8_t kFilterSub = 1;
// libdeflate's level 2 (its fastest hash-chain matching): on the examples' images at 640x480
// 0.35-1.1 ms faster than zlib's level 1 was (as fast on an empty frame), its files 4-26 %
// smaller (docs/performance.md, "What every render pays besides its trace, a second round").
constexpr int kCompressionLevel = 2;

void putBigEndian32(std::uint8_t* to, std::uint32_t value) {
  to[0] = static_cast<std::uint8_t>(value >> 24);
  to[1] = static_cast<std::uint8_t>(value >> 16);
  to[2] = static_cast<std::uint8_t>(value >> 8);
  to[3] = static_cast<std::uint8_t>(value);
}

// length, type, data, then the CRC-32 of type and data. A short write shows in ferror.
void writeChunk(std::FILE* out, const char (&type)[5], const std::uint8_t* data,
                std::size_t bytes) {
  std::uint8_t head[8];
  putBigEndian32(head, static_cast<std::uint32_t>(bytes));
  std::memcpy(head + 4, type, 4);
  std::uint32_t crc = libdeflate_crc32(0, head + 4, 4);
  if (bytes > 0) crc = libdeflate_crc32(crc, data, bytes);
  std::uint8_t tail[4];
  putBigEndian32(tail, crc);
  std::fwrite(head, 1, sizeof head, out);
  if (bytes > 0) std::fwrite(data, 1, bytes, out);
  std::fwrite(tail, 1, sizeof tail, out);
}

// The image data before compression and the compressed stream after it, in one buffer filled
// once and dropped whole: in huge pages where it is large enough (platform/large_buffer.hpp),
// so a 640x480 frame's data and stream take one page fault, not the 225 small pages of its
// data and one for every 4 KiB its stream reaches. Not zeroed first: every byte of the data
// is written, and the stream's part is only written.
struct ImageData {
  struct Release {
    std::size_t bytes;
    void operator()(std::uint8_t* p) const noexcept { platform::releaseLargeBuffer(p, bytes); }
  };
  ImageData(std::size_t dataBytes, std::size_t streamBytes)
      : size(dataBytes),
        streamCapacity(streamBytes),
        bytes(static_cast<std::uint8_t*>(platform::allocateLargeBuffer(dataBytes + streamBytes)),
              Release{dataBytes + streamBytes}) {}
  std::uint8_t* stream() const { return bytes.get() + size; }
  std::size_t size;
  std::size_t streamCapacity;
  std::unique_ptr<std::uint8_t[], Release> bytes;
};

// The image data's size before compression: each row its filter byte and its samples.
std::size_t imageDataBytes(const Raster& raster) {
  const std::size_t sampleBytes = raster.type == SampleType::uint16 ? 2 : 1;
  return static_cast<std::size_t>(raster.height) *
         (1 + static_cast<std::size_t>(raster.width) * raster.channels * sampleBytes);
}

// The image data before compression: each row its filter byte, then its bytes with the Sub
// filter (each byte less the same byte of the pixel to its left, modulo 256; the first
// pixel's as they are), 16-bit samples big-endian. Sub suits rendered images, whose
// neighbours along a row are alike, and costs one pass (libpng's default, every filter tried
// on every row, cost more than the compression saved: docs/performance.md, issue 4).
void filterRows(const Raster& raster, std::uint8_t* to) {
  const std::size_t channels = static_cast<std::size_t>(raster.channels);
  const std::size_t rowSamples = static_cast<std::size_t>(raster.width) * channels;
  for (std::size_t y = 0; y < static_cast<std::size_t>(raster.height); ++y) {
    *to++ = kFilterSub;
    if (raster.type == SampleType::uint16) {
      const std::uint16_t* from = raster.u16.data() + y * rowSamples;
      for (std::size_t i = 0; i < rowSamples; ++i) {
        const unsigned left = i < channels ? 0u : from[i - channels];
        // The high bytes' difference, then the low bytes': modulo 256 that is the samples'
        // difference, whatever the borrow.
        *to++ = static_cast<std::uint8_t>((from[i] >> 8) - (left >> 8));
        *to++ = static_cast<std::uint8_t>(from[i] - left);
      }
    } else {
      const std::uint8_t* from = raster.u8.data() + y * rowSamples;
      for (std::size_t i = 0; i < channels; ++i) to[i] = from[i];
      for (std::size_t i = channels; i < rowSamples; ++i) {
        to[i] = static_cast<std::uint8_t>(from[i] - from[i - channels]);
      }
      to += rowSamples;
    }
  }
}

// libdeflate's memory: its compressor at level 2 is 0.65 MiB, most of it hash tables reached
// all over as the data is matched, so from malloc it took a fault for nearly every 4 KiB page
// (about 110 on a noisy 640x480 image); a mapping in huge pages takes one. Each block carries
// its size in front of it, for the free.
constexpr std::size_t kBlockHeader = alignof(std::max_align_t);
void* deflateMemory(std::size_t bytes) {
  try {
    auto* block = static_cast<std::uint8_t*>(platform::allocateLargeBuffer(kBlockHeader + bytes));
    std::memcpy(block, &bytes, sizeof bytes);
    return block + kBlockHeader;
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void freeDeflateMemory(void* memory) {
  if (memory == nullptr) return;
  auto* block = static_cast<std::uint8_t*>(memory) - kBlockHeader;
  std::size_t bytes;
  std::memcpy(&bytes, block, sizeof bytes);
  platform::releaseLargeBuffer(block, kBlockHeader + bytes);
}

struct CompressorFree {
  void operator()(libdeflate_compressor* c) const noexcept { libdeflate_free_compressor(c); }
};
using Compressor = std::unique_ptr<libdeflate_compressor, CompressorFree>;

Compressor newCompressor() {
  // The allocator is libdeflate's own setting for the whole process; this binary's copy of
  // libdeflate is linked in (image/CMakeLists.txt), so no other library shares it.
  static const bool allocatorSet = [] {
    libdeflate_set_memory_allocator(deflateMemory, freeDeflateMemory);
    return true;
  }();
  (void)allocatorSet;
  Compressor compressor(libdeflate_alloc_compressor(kCompressionLevel));
  if (!compressor) throw std::bad_alloc();
  return compressor;
}

// Compresses the data into its stream, one zlib stream (PNG's compression method 0), and
// returns the stream's length.
std::size_t compress(libdeflate_compressor* compressor, const ImageData& data) {
  const std::size_t length = libdeflate_zlib_compress(compressor, data.bytes.get(), data.size,
                                                      data.stream(), data.streamCapacity);
  if (length == 0) throw std::runtime_error("the image data did not fit its compression bound");
  return length;
}

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

std::string systemError(const std::string& what, const fs::path& path, int error) {
  return what + " '" + path.string() + "': " + std::strerror(error);
}

int colorTypeFor(int channels) {
  switch (channels) {
    case 1: return PNG_COLOR_TYPE_GRAY;
    case 2: return PNG_COLOR_TYPE_GRAY_ALPHA;
    case 3: return PNG_COLOR_TYPE_RGB;
    case 4: return PNG_COLOR_TYPE_RGB_ALPHA;
  }
  throw std::runtime_error("PNG holds 1 to 4 channels, not " + std::to_string(channels));
}

// A started read: libpng's structures, released by the destructor.
struct Reader {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ErrorState state;
  ~Reader() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
  }
};

struct Header {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int channels = 0;
  int bitDepth = 0;
  size_t rowBytes = 0;
};

// C frame: reads the header and sets up the transformations to 8- or 16-bit samples.
bool readHeader(std::FILE* file, Reader* reader, Header* header) {
  reader->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &reader->state, onError, onWarning);
  if (!reader->png) {
    std::snprintf(reader->state.message, sizeof reader->state.message, "libpng cannot start a read");
    return false;
  }
  reader->info = png_create_info_struct(reader->png);
  if (!reader->info) {
    std::snprintf(reader->state.message, sizeof reader->state.message, "libpng cannot start a read");
    return false;
  }
  png_structp png = reader->png;
  png_infop info = reader->info;
  if (setjmp(png_jmpbuf(png))) return false;
  // Every chunk but IHDR, PLTE, tRNS, IDAT and IEND is skipped unread (libpng reads through it
  // with a small buffer): the samples and their transparency are all this reader uses, and
  // libpng 1.6 takes the memory for a text chunk whole, as large as the chunk claims (a file of
  // 70 bytes claiming a 1.5 GB tEXt chunk took 1.5 GB and 3 s before it turned out to end).
  png_set_keep_unknown_chunks(png, PNG_HANDLE_CHUNK_NEVER, nullptr, -1);
  png_init_io(png, file);
  png_read_info(png, info);
  const int colorType = png_get_color_type(png, info);
  const int bitDepth = png_get_bit_depth(png, info);
  if (colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colorType == PNG_COLOR_TYPE_GRAY && bitDepth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  header->width = png_get_image_width(png, info);
  header->height = png_get_image_height(png, info);
  header->channels = png_get_channels(png, info);
  header->bitDepth = png_get_bit_depth(png, info);
  header->rowBytes = png_get_rowbytes(png, info);
  return true;
}

// C frame.
bool readRows(Reader* reader, png_bytepp rows) {
  png_structp png = reader->png;
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

}  // namespace

void write(const fs::path& path, const Raster& raster) {
  const int colorType = colorTypeFor(raster.channels);
  if (raster.type == SampleType::float32) {
    throw std::runtime_error("PNG holds 8- or 16-bit integer samples, not floating point");
  }
  if (raster.width <= 0 || raster.height <= 0) throw std::runtime_error("empty image");
  const bool sixteen = raster.type == SampleType::uint16;
  const Compressor compressor = newCompressor();
  const std::size_t dataBytes = imageDataBytes(raster);
  const ImageData data(dataBytes, libdeflate_zlib_compress_bound(compressor.get(), dataBytes));
  filterRows(raster, data.bytes.get());
  const std::size_t streamBytes = compress(compressor.get(), data);

  File file(std::fopen(path.c_str(), "wb"));
  if (!file) throw std::runtime_error(systemError("cannot create", path, errno));
  std::FILE* out = file.get();
  std::fwrite(kSignature, 1, sizeof kSignature, out);
  std::uint8_t header[13];
  putBigEndian32(header, static_cast<std::uint32_t>(raster.width));
  putBigEndian32(header + 4, static_cast<std::uint32_t>(raster.height));
  header[8] = sixteen ? 16 : 8;
  header[9] = static_cast<std::uint8_t>(colorType);
  header[10] = 0;  // compression method: deflate
  header[11] = 0;  // filter method: the five adaptive filters
  header[12] = 0;  // no interlace
  writeChunk(out, "IHDR", header, sizeof header);
  // gAMA 1.0 (100000 in units of 1/100000): linear samples, as POV-Ray writes with
  // File_Gamma=1.0.
  std::uint8_t gamma[4];
  putBigEndian32(gamma, 100000);
  writeChunk(out, "gAMA", gamma, sizeof gamma);
  for (std::size_t at = 0; at < streamBytes; at += kMaxChunkBytes) {
    writeChunk(out, "IDAT", data.stream() + at, std::min(kMaxChunkBytes, streamBytes - at));
  }
  writeChunk(out, "IEND", nullptr, 0);
  if (std::fflush(out) != 0 || std::ferror(out)) {
    throw std::runtime_error(systemError("cannot write", path, errno));
  }
  if (std::fclose(file.release()) != 0) {
    throw std::runtime_error(systemError("cannot write", path, errno));
  }
}

bool hasPngSignature(const fs::path& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) return false;
  png_byte signature[8];
  return std::fread(signature, 1, sizeof signature, file.get()) == sizeof signature &&
         png_sig_cmp(signature, 0, sizeof signature) == 0;
}

Raster read(const fs::path& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throw std::runtime_error(std::strerror(errno));
  Reader reader;
  Header header;
  if (!readHeader(file.get(), &reader, &header)) throw std::runtime_error(reader.state.message);
  if (header.width == 0 || header.height == 0) throw std::runtime_error("empty image");
  if (static_cast<unsigned long long>(header.width) * header.height > kMaxPixels) {
    throw std::runtime_error("image too large (" + std::to_string(header.width) + "x" +
                             std::to_string(header.height) + ")");
  }
  // A header may claim 2^28 pixels in a file of a hundred bytes: such a file ends before its
  // data, so it is not given the memory first.
  std::error_code sizeError;
  const std::uintmax_t fileBytes = fs::file_size(path, sizeError);
  const unsigned long long leastData = static_cast<unsigned long long>(header.height) * (1 + (header.width + 7ull) / 8);
  if (!sizeError && leastData > kDeflateMaxRatio * fileBytes) {
    throw std::runtime_error("the file is too short for a " + std::to_string(header.width) + "x" +
                             std::to_string(header.height) + " image");
  }
  const bool sixteen = header.bitDepth == 16;
  if (header.bitDepth != 8 && !sixteen) {
    throw std::runtime_error("unexpected PNG bit depth " + std::to_string(header.bitDepth));
  }
  const size_t expectedRowBytes =
      static_cast<size_t>(header.width) * header.channels * (sixteen ? 2 : 1);
  if (header.rowBytes != expectedRowBytes) {
    throw std::runtime_error("unexpected PNG row size");
  }

  Raster::Samples<png_byte> bytes(expectedRowBytes * header.height);
  std::vector<png_bytep> rows(header.height);
  for (size_t y = 0; y < rows.size(); ++y) rows[y] = bytes.data() + y * expectedRowBytes;
  if (!readRows(&reader, rows.data())) throw std::runtime_error(reader.state.message);

  Raster raster;
  raster.width = static_cast<int>(header.width);
  raster.height = static_cast<int>(header.height);
  raster.channels = header.channels;
  if (sixteen) {
    raster.type = SampleType::uint16;
    raster.u16.resize(raster.sampleCount());
    for (size_t i = 0; i < raster.u16.size(); ++i) {
      raster.u16[i] = static_cast<std::uint16_t>((bytes[2 * i] << 8) | bytes[2 * i + 1]);
    }
  } else {
    raster.type = SampleType::uint8;
    raster.u8 = std::move(bytes);
  }
  return raster;
}

}  // namespace hillray::image_files::png
