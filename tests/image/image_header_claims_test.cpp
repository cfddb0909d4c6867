// A picture's header may claim up to 2^28 pixels whatever the file holds: a PNG or PNM file of
// a hundred bytes that claims 16384 x 16384 is refused before the memory for those pixels is
// taken and zeroed (the image_read fuzzer's input took 10 s and 1.6 GB under ASan), with a
// message that says so; a file that holds what it claims still reads.
#include "image/image.hpp"
#include "image/image_io.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace hillray {
namespace {

namespace fs = std::filesystem;
using testing_support::readFile;
using testing_support::ScratchDirectory;
using testing_support::writeFile;

std::string messageOfReading(const fs::path& file) {
  try {
    readImage(file);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

// PNG's chunk checksum (ISO 3309 CRC-32, as the PNG specification defines it).
std::uint32_t pngCrc(const std::string& bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (const char c : bytes) {
    crc ^= std::uint8_t(c);
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xffffffffu;
}

void putU32(std::string& bytes, std::size_t at, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[at + i] = char(value >> (24 - 8 * i));
}

TEST(ImageHeaderClaims, APngClaimingMorePixelsThanItsDataCanHoldIsRefusedUpFront) {
  ScratchDirectory dir;
  const fs::path file = dir.path() / "claim.png";
  Image small(2, 2);
  small.at(1, 1) = Color(1.0, 0.5, 0.25);
  writeImage(file, small);
  std::string bytes = readFile(file);
  ASSERT_EQ(bytes.substr(12, 4), "IHDR");
  // IHDR's width and height (its data starts at byte 16), then its checksum over type and data.
  putU32(bytes, 16, 16384);
  putU32(bytes, 20, 16384);
  putU32(bytes, 29, pngCrc(bytes.substr(12, 17)));
  writeFile(file, bytes);
  const std::string message = messageOfReading(file);
  EXPECT_NE(message.find("too short for a 16384x16384 image"), std::string::npos) << message;
  // The checksum is right: the same file with its own size back reads as before.
  putU32(bytes, 16, 2);
  putU32(bytes, 20, 2);
  putU32(bytes, 29, pngCrc(bytes.substr(12, 17)));
  writeFile(file, bytes);
  EXPECT_EQ(readImage(file).at(1, 1).g, 0.5019607843137255);  // 128 / 255
}

TEST(ImageHeaderClaims, APnmClaimingMoreSamplesThanItsFileHoldsIsRefusedUpFront) {
  ScratchDirectory dir;
  const fs::path file = dir.path() / "claim.ppm";
  writeFile(file, "P6\n16384 16384\n65535\n" + std::string(64, '\x7f'));
  const std::string message = messageOfReading(file);
  EXPECT_NE(message.find("holds 64 bytes of samples, a 16384x16384 image needs 1610612736"), std::string::npos)
      << message;
  writeFile(file, "P6\n2 1\n255\n" + std::string("\x01\x02\x03\x04\x05\x06", 6));
  EXPECT_EQ(readImage(file).width, 2);
}

}  // namespace
}  // namespace hillray
