#include "image/image_files_png.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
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


struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

std::string systemError(const std::string& what, const fs::path& path, int error) {
  return what + " '" + path.string() + "': " + std::strerror(error);
}

// C frame.
bool writeRows(std::FILE* file, int width, int height, int bitDepth, int colorType,
               png_bytepp rows, ErrorState* state) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, state, onError, onWarning);
  if (!png) {
    std::snprintf(state->message, sizeof state->message, "libpng cannot start a write");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(state->message, sizeof state->message, "libpng cannot start a write");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height),
               bitDepth, colorType, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_gAMA_fixed(png, info, PNG_GAMMA_LINEAR);  // 100000: gamma 1.0, as POV-Ray writes
  // libpng's default (zlib level 6, every filter tried on every row) spent about a quarter of
  // a 640x480 textured render's CPU time (examples/wood_and_marble.sdl, perf); the Sub filter
  // with level 3 took the whole process's CPU time down by 18 % there, its files 7 % smaller
  // on noise textures and 19 % larger on flat shading (examples/showcase.sdl), where they are
  // small anyway. Level 1 (zlib's fastest matching) then takes 13 ms instead of 23 ms on
  // that render's image for files 4 % larger (9 % on examples/showcase.sdl, 14 % on the
  // held-out Whitted scene at 1280x960). The pixels are the same either way.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, 1);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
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
  const size_t rowSamples = static_cast<size_t>(raster.width) * raster.channels;
  const size_t rowBytes = rowSamples * (sixteen ? 2 : 1);

  // 16-bit samples are big-endian in the file.
  std::vector<png_byte> bytes;
  if (sixteen) {
    bytes.resize(raster.sampleCount() * 2);
    for (size_t i = 0; i < raster.u16.size(); ++i) {
      bytes[2 * i] = static_cast<png_byte>(raster.u16[i] >> 8);
      bytes[2 * i + 1] = static_cast<png_byte>(raster.u16[i] & 0xff);
    }
  }
  // png_write_image only reads the rows.
  png_bytep first = sixteen ? bytes.data() : const_cast<png_bytep>(raster.u8.data());
  std::vector<png_bytep> rows(static_cast<size_t>(raster.height));
  for (size_t y = 0; y < rows.size(); ++y) rows[y] = first + y * rowBytes;

  File file(std::fopen(path.c_str(), "wb"));
  if (!file) throw std::runtime_error(systemError("cannot create", path, errno));
  ErrorState state;
  if (!writeRows(file.get(), raster.width, raster.height, sixteen ? 16 : 8, colorType,
                 rows.data(), &state)) {
    throw std::runtime_error(state.message);
  }
  if (std::fflush(file.get()) != 0 || std::ferror(file.get())) {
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
