// BMP files (image/image_files_bmp.hpp), built here byte by byte: Hill's 24-bit files with
// rows bottom-up (a positive height, the usual order) and top-down (a negative height) read as
// the same picture, row 0 at the top; rows padded to 4 bytes; 32-bit and paletted samples; the
// writer's own files; and the files it refuses, with messages that say why.
#include "image/image.hpp"
#include "image/image_io.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hillray {
namespace {

namespace fs = std::filesystem;

using Rgb = std::array<std::uint8_t, 3>;

// A 3 x 2 picture with no symmetry: a flip, a mirror or a transpose changes it. Row 0 is the
// top. Three 24-bit samples make 9 bytes a row, padded to 12 in the file.
const std::vector<std::vector<Rgb>> kPicture = {
    {Rgb{10, 20, 30}, Rgb{40, 50, 60}, Rgb{70, 80, 90}},
    {Rgb{100, 110, 120}, Rgb{130, 140, 150}, Rgb{160, 170, 180}},
};

void putU16(std::vector<unsigned char>& b, std::uint32_t v) {
  b.push_back(static_cast<unsigned char>(v & 0xff));
  b.push_back(static_cast<unsigned char>((v >> 8) & 0xff));
}
void putU32(std::vector<unsigned char>& b, std::uint32_t v) {
  putU16(b, v & 0xffff);
  putU16(b, v >> 16);
}

// A BMP of BITMAPINFOHEADER with `bits` per pixel and `compression`, the palette (B G R 0 per
// entry) and the rows as given, in file order; `height` negative for top-down.
std::vector<unsigned char> bmpFile(std::int32_t width, std::int32_t height, unsigned bits,
                                   std::uint32_t compression,
                                   const std::vector<unsigned char>& palette,
                                   const std::vector<std::vector<unsigned char>>& fileRows) {
  std::vector<unsigned char> pixels;
  for (const auto& row : fileRows) {
    pixels.insert(pixels.end(), row.begin(), row.end());
    while (pixels.size() % 4 != 0) pixels.push_back(0xee);  // padding, never read as a sample
  }
  const std::uint32_t offset = 14 + 40 + static_cast<std::uint32_t>(palette.size());
  std::vector<unsigned char> b = {'B', 'M'};
  putU32(b, offset + static_cast<std::uint32_t>(pixels.size()));
  putU32(b, 0);
  putU32(b, offset);
  putU32(b, 40);
  putU32(b, static_cast<std::uint32_t>(width));
  putU32(b, static_cast<std::uint32_t>(height));
  putU16(b, 1);
  putU16(b, bits);
  putU32(b, compression);
  putU32(b, static_cast<std::uint32_t>(pixels.size()));
  putU32(b, 2835);
  putU32(b, 2835);
  putU32(b, static_cast<std::uint32_t>(palette.size() / 4));
  putU32(b, 0);
  b.insert(b.end(), palette.begin(), palette.end());
  b.insert(b.end(), pixels.begin(), pixels.end());
  return b;
}

// kPicture's row `y` as B G R samples (with a fourth byte for 32 bits).
std::vector<unsigned char> bgrRow(int y, unsigned bits) {
  std::vector<unsigned char> row;
  for (const Rgb& p : kPicture[y]) {
    row.insert(row.end(), {p[2], p[1], p[0]});
    if (bits == 32) row.push_back(0x77);  // ignored, as Windows does for BI_RGB
  }
  return row;
}

class BmpFiles : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::vector<unsigned char>& bytes) {
    const fs::path path = directory_.path() / name;
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return path;
  }
  testing_support::ScratchDirectory directory_{"hillray-bmp"};
};

void expectPicture(const Image8& image) {
  ASSERT_EQ(image.width, 3);
  ASSERT_EQ(image.height, 2);
  ASSERT_EQ(image.channels, 3);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 3; ++x) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(image.value(x, y, c), kPicture[y][x][c]) << "x " << x << " y " << y << " c " << c;
      }
    }
  }
}

TEST_F(BmpFiles, A24BitFileBottomUpHasItsLastFileRowAtTheTop) {
  // Positive height: the file holds the bottom row first.
  const fs::path path = write("bottom_up.bmp", bmpFile(3, 2, 24, 0, {}, {bgrRow(1, 24), bgrRow(0, 24)}));
  expectPicture(readImage8(path));
}

TEST_F(BmpFiles, A24BitFileTopDownHasItsFirstFileRowAtTheTop) {
  // Negative height: the file holds the top row first; the same picture as bottom-up.
  const fs::path path = write("top_down.bmp", bmpFile(3, -2, 24, 0, {}, {bgrRow(0, 24), bgrRow(1, 24)}));
  expectPicture(readImage8(path));
}

TEST_F(BmpFiles, A32BitFileIgnoresItsFourthByte) {
  expectPicture(readImage8(write("x32.bmp", bmpFile(3, 2, 32, 0, {}, {bgrRow(1, 32), bgrRow(0, 32)}))));
}

TEST_F(BmpFiles, An8BitPalettedFileLooksUpEachIndex) {
  std::vector<unsigned char> palette;
  for (int y = 0; y < 2; ++y) {
    for (const Rgb& p : kPicture[y]) palette.insert(palette.end(), {p[2], p[1], p[0], 0});
  }
  // Indices 0..2 are the top row, 3..5 the bottom one; bottom-up.
  const fs::path path = write("p8.bmp", bmpFile(3, 2, 8, 0, palette, {{3, 4, 5}, {0, 1, 2}}));
  expectPicture(readImage8(path));
}

TEST_F(BmpFiles, TheWritersFilesAreBottomUpAndReadBackAsWritten) {
  Image8 picture;
  picture.width = 3;
  picture.height = 2;
  for (const auto& row : kPicture) {
    for (const Rgb& p : row) picture.values.insert(picture.values.end(), p.begin(), p.end());
  }
  const fs::path path = directory_.path() / "written.bmp";
  writeImage8(path, picture);
  expectPicture(readImage8(path));
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GE(bytes.size(), 54u + 2 * 12);
  EXPECT_EQ(bytes[22] | bytes[23] << 8 | bytes[24] << 16 | bytes[25] << 24, 2);  // height +2
  EXPECT_EQ(bytes[28], 24);                                                      // 24 bits
  // The first row in the file is the picture's bottom row, blue first.
  EXPECT_EQ(bytes[54], 120);
  EXPECT_EQ(bytes[55], 110);
  EXPECT_EQ(bytes[56], 100);
}

std::string readError(const fs::path& path) {
  try {
    readImage8(path);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

TEST_F(BmpFiles, RefusesWhatItDoesNotReadSayingWhy) {
  EXPECT_NE(readError(write("rle.bmp", bmpFile(3, 2, 8, 1, {0, 0, 0, 0}, {{0, 0, 0}, {0, 0, 0}})))
                .find("run-length-compressed"),
            std::string::npos);
  EXPECT_NE(readError(write("x16.bmp", bmpFile(3, 2, 16, 0, {}, {{0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0}})))
                .find("16 bits per pixel are not read"),
            std::string::npos);
  std::vector<unsigned char> cut = bmpFile(3, 2, 24, 0, {}, {bgrRow(1, 24), bgrRow(0, 24)});
  cut.resize(cut.size() - 5);
  EXPECT_NE(readError(write("cut.bmp", cut)).find("ends inside its pixels"), std::string::npos);
}

}  // namespace
}  // namespace hillray
