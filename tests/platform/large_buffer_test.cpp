// platform/large_buffer.hpp: buffers of half a MiB and more are mappings of their own on a 2 MiB
// boundary, advised for huge pages; smaller ones come from operator new; a vector over the
// allocator behaves as any vector (an Image's pixels are one, a file's samples another: the
// 8-bit samples of a 640x480 frame, 0.9 MB, lie in a huge page too).
#include "platform/large_buffer.hpp"

#include "image/image.hpp"
#include "image/quantised_frame.hpp"
#include "tests/support/mapping_flags.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace hillray::platform {
namespace {

using testing_support::mappingFlags;

TEST(LargeBufferTest, LargeBuffersAreAlignedMappingsAdvisedForHugePages) {
  const std::size_t bytes = 7'372'800;  // a 640x480 frame of double colours
  void* buffer = allocateLargeBuffer(bytes);
  ASSERT_NE(buffer, nullptr);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(buffer) % hugePageBytes, 0u);
  auto* bytesOf = static_cast<unsigned char*>(buffer);
  EXPECT_EQ(bytesOf[0], 0);  // a fresh mapping
  bytesOf[0] = 1;
  bytesOf[bytes - 1] = 2;  // the whole length is writable
  EXPECT_EQ(bytesOf[bytes - 1], 2);
  if (std::filesystem::exists("/sys/kernel/mm/transparent_hugepage/enabled")) {
    EXPECT_NE(mappingFlags(buffer).find(" hg"), std::string::npos) << mappingFlags(buffer);
  }
  releaseLargeBuffer(buffer, bytes);
  EXPECT_EQ(mappingFlags(buffer), "") << "the mapping is given back whole";
}

TEST(LargeBufferTest, SmallBuffersComeFromTheHeap) {
  void* buffer = allocateLargeBuffer(1000);
  ASSERT_NE(buffer, nullptr);
  EXPECT_EQ(mappingFlags(buffer).find(" hg"), std::string::npos);
  releaseLargeBuffer(buffer, 1000);
}

TEST(LargeBufferTest, VectorsOverTheAllocatorKeepTheirValuesAcrossGrowth) {
  std::vector<double, LargeBufferAllocator<double>> values;
  for (int i = 0; i < 1'000'000; ++i) values.push_back(0.5 * i);  // through the threshold
  ASSERT_EQ(values.size(), 1'000'000u);
  for (int i = 0; i < 1'000'000; i += 997) ASSERT_EQ(values[i], 0.5 * i);
  const auto copy = values;
  EXPECT_EQ(copy, values);
  values.clear();
  values.shrink_to_fit();
  EXPECT_TRUE(values.empty());
}

TEST(LargeBufferTest, AFrameIsBlackInALargeBuffer) {
  const Image image(640, 480);
  ASSERT_EQ(image.pixels.size(), 640u * 480u);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(image.pixels.data()) % hugePageBytes, 0u);
  for (const Color& pixel : image.pixels) ASSERT_EQ(pixel, Color(0.0));
}

// A render's file of 8-bit samples at 640x480 (image/quantised_frame.hpp) is 225 small pages,
// 2-3 ms to touch on the project's machine against 0.2-0.3 ms for one huge page.
TEST(LargeBufferTest, AFramesFileSamplesAreInALargeBuffer) {
  for (const int bits : {8, 16}) {
    const QuantisedFrame frame(640, 480, 0, 0, bits, false);
    const void* samples = frame.raster().data();
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(samples) % hugePageBytes, 0u) << bits << " bits";
    if (std::filesystem::exists("/sys/kernel/mm/transparent_hugepage/enabled")) {
      EXPECT_NE(mappingFlags(samples).find(" hg"), std::string::npos) << mappingFlags(samples);
    }
  }
}

}  // namespace
}  // namespace hillray::platform
