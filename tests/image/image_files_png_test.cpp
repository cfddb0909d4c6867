// image/image_files_png.cpp's writer: the image data filtered with Sub and compressed by
// libdeflate into one zlib stream, the chunks written by hand. Every channel count and bit
// depth reads back sample for sample through libpng (which checks each chunk's CRC and the
// stream's Adler-32) and through OpenImageIO; sizes whose data is past the large-buffer
// threshold and images one pixel wide (no left neighbour) included. libdeflate's memory comes
// in huge pages (platform/large_buffer.hpp).
#include "image/image_files.hpp"
#include "image/image_files_oiio_loader.hpp"
#include "image/image_files_png.hpp"
#include "platform/large_buffer.hpp"
#include "tests/support/mapping_flags.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>
#include <libdeflate.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>

namespace hillray::image_files {
namespace {

namespace fs = std::filesystem;
using testing_support::ScratchDirectory;

// Samples that exercise the filter: runs (long matches), noise (no matches), and values whose
// byte differences from the left neighbour wrap around, in both bytes of a 16-bit sample.
Raster testRaster(int width, int height, int channels, SampleType type, unsigned seed) {
  Raster raster;
  raster.width = width;
  raster.height = height;
  raster.channels = channels;
  raster.type = type;
  raster.allocate();
  std::mt19937 random(seed);
  const std::size_t count = raster.sampleCount();
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t y = i / (static_cast<std::size_t>(width) * channels);
    const std::uint32_t value = y % 3 == 0 ? 0xffffu * ((i / 7) % 2) : random();
    if (type == SampleType::uint16) {
      raster.u16[i] = static_cast<std::uint16_t>(value);
    } else {
      raster.u8[i] = static_cast<std::uint8_t>(value);
    }
  }
  return raster;
}

void expectSameSamples(const Raster& expected, const Raster& read, const std::string& what) {
  ASSERT_EQ(read.width, expected.width) << what;
  ASSERT_EQ(read.height, expected.height) << what;
  ASSERT_EQ(read.channels, expected.channels) << what;
  ASSERT_EQ(read.type, expected.type) << what;
  if (expected.type == SampleType::uint16) {
    EXPECT_TRUE(read.u16 == expected.u16) << what;
  } else {
    EXPECT_TRUE(read.u8 == expected.u8) << what;
  }
}

TEST(PngWriter, EveryChannelCountAndDepthReadsBackThroughLibpngAndOpenImageIo) {
  ScratchDirectory dir;
  const struct {
    int width, height;
  } sizes[] = {{1, 5}, {2, 1}, {37, 11}, {640, 480}};
  unsigned seed = 1;
  for (const auto size : sizes) {
    for (int channels = 1; channels <= 4; ++channels) {
      for (const SampleType type : {SampleType::uint8, SampleType::uint16}) {
        const Raster raster = testRaster(size.width, size.height, channels, type, seed++);
        const std::string what = std::to_string(size.width) + "x" + std::to_string(size.height) +
                                 ", " + std::to_string(channels) + " channels, " +
                                 (type == SampleType::uint16 ? "16" : "8") + " bits";
        const fs::path file = dir.path() / "out.png";
        png::write(file, raster);
        expectSameSamples(raster, png::read(file), what + " (libpng)");
        expectSameSamples(raster, oiio::read(file, std::nullopt), what + " (OpenImageIO)");
      }
    }
  }
}

using testing_support::mappingFlags;

// libdeflate's compressor (0.65 MiB at the writer's level, hash tables reached all over) from
// malloc took a page fault for nearly every 4 KiB of it; the writer gives libdeflate memory in
// huge pages. The setting is the library's, made by the first write: a compressor made after
// it lies at the start of such a mapping (past the block's size in front of it and libdeflate's
// own alignment of the compressor).
TEST(PngWriter, LibdeflatesMemoryIsInHugePages) {
  ScratchDirectory dir;
  png::write(dir.path() / "one.png", testRaster(4, 4, 3, SampleType::uint8, 7));
  libdeflate_compressor* compressor = libdeflate_alloc_compressor(2);
  ASSERT_NE(compressor, nullptr);
  const auto at = reinterpret_cast<std::uintptr_t>(compressor);
  EXPECT_LT(at % platform::hugePageBytes, 256u);
  if (std::filesystem::exists("/sys/kernel/mm/transparent_hugepage/enabled")) {
    EXPECT_NE(mappingFlags(compressor).find(" hg"), std::string::npos) << mappingFlags(compressor);
  }
  libdeflate_free_compressor(compressor);
}

}  // namespace
}  // namespace hillray::image_files
