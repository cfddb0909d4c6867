// A picture's header may claim up to 2^28 pixels whatever the file holds: a PNG or PNM file of
// a hundred bytes that claims 16384 x 16384 is refused before the memory for those pixels is
// taken and zeroed (the image_read fuzzer's input took 10 s and 1.6 GB under ASan), with a
// message that says so; a file that holds what it claims still reads.
#include "image/image.hpp"
#include "image/image_io.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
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

// A PNG's IHDR width and height (its data starts at byte 16), then its checksum over its type
// and data.
void setPngSize(std::string& png, std::uint32_t width, std::uint32_t height) {
  putU32(png, 16, width);
  putU32(png, 20, height);
  putU32(png, 29, pngCrc(png.substr(12, 17)));
}

// How much more memory reading `file` took at its peak, in MB (a child process reads it; at
// most 255).
int extraMegabytesOfReading(const fs::path& file) {
  const pid_t child = fork();
  if (child == 0) {
    rusage before{}, after{};
    getrusage(RUSAGE_SELF, &before);
    try {
      readImage(file);
    } catch (const std::exception&) {
    }
    getrusage(RUSAGE_SELF, &after);
    _exit(static_cast<int>(std::min<long>((after.ru_maxrss - before.ru_maxrss) / 1024, 255)));
  }
  int status = 0;
  waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A black 2 x 2 PNG with one pixel of `colour`, written to `file`; its bytes.
std::string writeTwoByTwoPng(const fs::path& file, int x, int y, Color colour) {
  Image image(2, 2);
  image.at(x, y) = colour;
  writeImage(file, image);
  return readFile(file);
}

TEST(ImageHeaderClaims, APngClaimingMorePixelsThanItsDataCanHoldIsRefusedUpFront) {
  ScratchDirectory dir;
  const fs::path file = dir.path() / "claim.png";
  std::string bytes = writeTwoByTwoPng(file, 1, 1, Color(1.0, 0.5, 0.25));
  ASSERT_EQ(bytes.substr(12, 4), "IHDR");
  setPngSize(bytes, 16384, 16384);
  writeFile(file, bytes);
  const std::string message = messageOfReading(file);
  EXPECT_NE(message.find("too short for a 16384x16384 image"), std::string::npos) << message;
  EXPECT_LT(extraMegabytesOfReading(file), 64);
  // The checksum is right: the same file with its own size back reads as before.
  setPngSize(bytes, 2, 2);
  writeFile(file, bytes);
  EXPECT_EQ(readImage(file).at(1, 1).g, 0.5019607843137255);  // 128 / 255
}

// A text chunk that claims 1.4 GB in a file of 70 bytes: the file's error, without libpng
// taking (and touching) 1.4 GB for the chunk first; an image with a text chunk still reads.
TEST(ImageHeaderClaims, APngTextChunkIsSkippedUnreadWhateverItClaims) {
  ScratchDirectory dir;
  const fs::path file = dir.path() / "chunk.png";
  const std::string png = writeTwoByTwoPng(file, 1, 0, Color(0.0, 1.0, 0.0));
  const std::size_t afterHeader = 8 + 12 + 13;  // the signature, then IHDR with its 13 bytes
  std::string claim(8, '\0');
  putU32(claim, 0, 0x59000000u);
  claim.replace(4, 4, "tEXt");
  writeFile(file, png.substr(0, afterHeader) + claim + "Comment\0a few bytes");
  EXPECT_NE(messageOfReading(file), "");
  EXPECT_LT(extraMegabytesOfReading(file), 64);
  std::string text = "tEXtComment";
  text += '\0';
  text += "made by a test";
  std::string chunk(4, '\0');
  putU32(chunk, 0, std::uint32_t(text.size() - 4));
  chunk += text + std::string(4, '\0');
  putU32(chunk, chunk.size() - 4, pngCrc(text));
  writeFile(file, png.substr(0, afterHeader) + chunk + png.substr(afterHeader));
  EXPECT_EQ(readImage(file).at(1, 0).g, 1.0);
}

TEST(ImageHeaderClaims, APnmClaimingMoreSamplesThanItsFileHoldsIsRefusedUpFront) {
  ScratchDirectory dir;
  const fs::path file = dir.path() / "claim.ppm";
  writeFile(file, "P6\n16384 16384\n65535\n" + std::string(64, '\x7f'));
  const std::string message = messageOfReading(file);
  EXPECT_NE(message.find("holds 64 bytes of samples, a 16384x16384 image needs 1610612736"), std::string::npos)
      << message;
  EXPECT_LT(extraMegabytesOfReading(file), 64);
  writeFile(file, "P6\n2 1\n255\n" + std::string("\x01\x02\x03\x04\x05\x06", 6));
  EXPECT_EQ(readImage(file).width, 2);
}

}  // namespace
}  // namespace hillray
