#include "image/image.hpp"
#include "image/image_files_oiio_loader.hpp"
#include "image/image_io.hpp"
#include "tests/support/command_runner.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cfloat>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <span>
#include <vector>

namespace hillray {
namespace {

namespace fs = std::filesystem;
using testing_support::CommandResult;
using testing_support::readFile;

// Every directory the tests write to is new and is removed afterwards.
class ScratchDirectory : public testing_support::ScratchDirectory {
 public:
  ScratchDirectory() : testing_support::ScratchDirectory("hillray-image-io") {}
};

Image8 imageOf(int width, int height, int channels, std::vector<std::uint8_t> values) {
  Image8 image;
  image.width = width;
  image.height = height;
  image.channels = channels;
  image.values = std::move(values);
  return image;
}

Image8 smallTestImage() {
  std::vector<std::uint8_t> values;
  for (int i = 0; i < 3 * 2 * 3; ++i) {  // width * height * channels
    values.push_back(static_cast<std::uint8_t>(i * 13 + 1));
  }
  return imageOf(3, 2, 3, std::move(values));
}

TEST(ImageIoQuantise, RoundsHalfStepsUpAndClamps) {
  EXPECT_EQ(quantise8(127.5 / 255.0), 128);
  EXPECT_EQ(quantise8(0.5 / 255.0), 1);
  EXPECT_EQ(quantise8(0.998), 254);
  EXPECT_EQ(quantise8(-0.2), 0);
  EXPECT_EQ(quantise8(1.2), 255);
  EXPECT_EQ(quantise8(3.0), 255);
  EXPECT_EQ(quantise8(1.0), 255);
  EXPECT_EQ(quantise8(0.0), 0);
  EXPECT_EQ(quantise8(std::numeric_limits<double>::quiet_NaN()), 0);
}

// The quantisers' definition, floor of the scaled, clamped value plus a half, against what
// they compute (a truncation, branch-free clamps), on the values where they could part: every
// half step and its neighbours, zeros, NaN, infinities, subnormals, and random values.
TEST(ImageIoQuantise, AgreesWithFloorOfTheClampedValueEverywhere) {
  const auto reference = [](double v, double scale) {
    const double clamped = v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0;
    return static_cast<int>(std::floor(scale * clamped + 0.5));
  };
  std::vector<double> values = {0.0, -0.0, 1.0, -1.0, 2.0, 1e300, -1e300, DBL_MIN, DBL_TRUE_MIN,
                                -DBL_TRUE_MIN, std::nextafter(1.0, 0.0), std::nextafter(1.0, 2.0),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN(),
                                -std::numeric_limits<double>::quiet_NaN()};
  for (const double scale : {255.0, 65535.0}) {
    for (int k = 0; k <= int(scale); ++k) {
      const double half = (k + 0.5) / scale;
      for (double v : {half, std::nextafter(half, 0.0), std::nextafter(half, 1.0), k / scale}) values.push_back(v);
    }
  }
  std::uint64_t state = 12345;
  for (int i = 0; i < 200000; ++i) {
    state = state * 6364136223846793005u + 1442695040888963407u;
    values.push_back(double(state >> 11) * 0x1.0p-53 * 1.2 - 0.1);
  }
  int mismatches = 0;
  for (const double v : values) {
    mismatches += int(quantise8(v)) != reference(v, 255.0);
    mismatches += int(quantise16(v)) != reference(v, 65535.0);
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(values.size(), 400000u);
}

// The quantisers of many samples at once (SSE2 lanes, sixteen at a time, the rest one by one)
// against the one-sample quantisers, sample for sample, on the values where they could part
// (every half step and its neighbours, the clamps' edges, signed zeros, NaN of both signs,
// infinities, subnormals) and random ones, from every start and for every length up to 40
// (the lanes' tail).
TEST(ImageIoQuantise, ManySamplesAtOnceAreEachSamplesOwn) {
  std::vector<double> values = {0.0, -0.0, 1.0, -1.0, 2.0, 1e300, -1e300, DBL_MIN, DBL_TRUE_MIN,
                                -DBL_TRUE_MIN, std::nextafter(1.0, 0.0), std::nextafter(1.0, 2.0),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN(),
                                -std::numeric_limits<double>::quiet_NaN(), 3e9, -3e9};
  for (const double scale : {255.0, 65535.0}) {
    for (int k = 0; k <= int(scale); ++k) {
      const double half = (k + 0.5) / scale;
      for (double v : {half, std::nextafter(half, 0.0), std::nextafter(half, 1.0), k / scale}) values.push_back(v);
    }
  }
  std::uint64_t state = 987;
  for (int i = 0; i < 100000; ++i) {
    state = state * 6364136223846793005u + 1442695040888963407u;
    values.push_back(double(state >> 11) * 0x1.0p-53 * 1.4 - 0.2);
  }
  std::vector<std::uint8_t> out8(values.size());
  std::vector<std::uint16_t> out16(values.size());
  quantise8(values.data(), values.size(), out8.data());
  quantise16(values.data(), values.size(), out16.data());
  int mismatches = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    mismatches += out8[i] != quantise8(values[i]);
    mismatches += out16[i] != quantise16(values[i]);
  }
  EXPECT_EQ(mismatches, 0);
  // Every start and length up to 40: the samples past the count are left alone.
  for (std::size_t start = 0; start < 20; ++start) {
    for (std::size_t count = 0; count <= 40; ++count) {
      std::vector<std::uint8_t> some8(count + 1, 77);
      std::vector<std::uint16_t> some16(count + 1, 7777);
      quantise8(values.data() + start, count, some8.data());
      quantise16(values.data() + start, count, some16.data());
      for (std::size_t i = 0; i < count; ++i) {
        mismatches += some8[i] != quantise8(values[start + i]);
        mismatches += some16[i] != quantise16(values[start + i]);
      }
      mismatches += some8[count] != 77;
      mismatches += some16[count] != 7777;
    }
  }
  EXPECT_EQ(mismatches, 0);
}

// The pixels' form reads their channels in order: each sample is its one-sample
// quantisation, for every run of 0 to 24 pixels from every start up to 8 (the SSE2 loop and
// the tail meet at every place within a pixel), and past the run nothing is written.
TEST(ImageIoQuantise, APixelRunsChannelsAreEachSamplesOwn) {
  std::vector<Color> pixels;
  std::uint64_t state = 4242;
  for (int i = 0; i < 40; ++i) {
    Color c;
    for (int k = 0; k < 3; ++k) {
      state = state * 6364136223846793005u + 1442695040888963407u;
      c[k] = double(state >> 11) * 0x1.0p-53 * 1.4 - 0.2;
    }
    pixels.push_back(c);
  }
  pixels[3] = Color(-0.0, std::numeric_limits<double>::quiet_NaN(), 127.5 / 255.0);
  int mismatches = 0;
  for (std::size_t start = 0; start < 8; ++start) {
    for (std::size_t count = 0; count <= 24; ++count) {
      const std::span<const Color> run(pixels.data() + start, count);
      std::vector<std::uint8_t> out8(3 * count + 1, 77);
      std::vector<std::uint16_t> out16(3 * count + 1, 7777);
      quantise8(run, out8.data());
      quantise16(run, out16.data());
      for (std::size_t p = 0; p < count; ++p) {
        for (int c = 0; c < 3; ++c) {
          mismatches += out8[3 * p + c] != quantise8(run[p][c]);
          mismatches += out16[3 * p + c] != quantise16(run[p][c]);
        }
      }
      mismatches += out8[3 * count] != 77;
      mismatches += out16[3 * count] != 7777;
    }
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(ImageIoQuantise, QuantisesEveryChannelOfAnImage) {
  Image image(2, 1);
  image.at(0, 0) = Color(0.0, 0.5, 1.0);
  image.at(1, 0) = Color(-1.0, 127.5 / 255.0, 2.0);
  const Image8 q = quantise(image);
  ASSERT_EQ(q.width, 2);
  ASSERT_EQ(q.height, 1);
  ASSERT_EQ(q.channels, 3);
  EXPECT_EQ(q.values, (std::vector<std::uint8_t>{0, 128, 255, 0, 128, 255}));
}

TEST(ImageIoRoundTrip, PngKeepsEveryValue) {
  ScratchDirectory dir;
  const fs::path file = dir.path() / "round trip.png";
  const Image8 original = smallTestImage();
  writeImage8(file, original);
  const Image8 back = readImage8(file);
  EXPECT_EQ(back.width, original.width);
  EXPECT_EQ(back.height, original.height);
  EXPECT_EQ(back.channels, 3);
  EXPECT_EQ(back.values, original.values);
  EXPECT_EQ(dir.entryCount(), 1) << "only the image, no temporary file left";
}

TEST(ImageIoRoundTrip, PpmKeepsEveryValue) {
  ScratchDirectory dir;
  const fs::path file = dir.path() / "out.ppm";
  writeImage8(file, smallTestImage());
  EXPECT_EQ(readImage8(file).values, smallTestImage().values);
}

TEST(ImageIoRoundTrip, LinearImageIsQuantisedOnWrite) {
  ScratchDirectory dir;
  const fs::path file = dir.path() / "linear.png";
  Image image(1, 1);
  image.at(0, 0) = Color(127.5 / 255.0, 0.998, 1.2);
  writeImage(file, image);
  EXPECT_EQ(readImage8(file).values, (std::vector<std::uint8_t>{128, 254, 255}));
}

TEST(ImageIoRoundTrip, OverwritesAnExistingFile) {
  ScratchDirectory dir;
  const fs::path file = dir.path() / "out.png";
  Image8 first = smallTestImage();
  writeImage8(file, first);
  Image8 second = first;
  second.values.assign(second.values.size(), 7);
  writeImage8(file, second);
  EXPECT_EQ(readImage8(file).values, second.values);
  EXPECT_EQ(dir.entryCount(), 1);
}

TEST(ImageIoReadImage8, ExpandsGreyToRgb) {
  ScratchDirectory dir;
  const fs::path file = dir.path() / "grey.png";
  writeImage8(file, imageOf(2, 1, 1, {10, 200}));
  const Image8 rgb = readImage8(file);
  EXPECT_EQ(rgb.channels, 3);
  EXPECT_EQ(rgb.values, (std::vector<std::uint8_t>{10, 10, 10, 200, 200, 200}));
}

TEST(ImageIoReadImage8, DropsAlpha) {
  ScratchDirectory dir;
  const fs::path file = dir.path() / "alpha.png";
  writeImage8(file, imageOf(1, 1, 4, {1, 2, 3, 255}));
  EXPECT_EQ(readImage8(file).values, (std::vector<std::uint8_t>{1, 2, 3}));
}

TEST(ImageIoReadImage8, MissingFileNamesThePath) {
  try {
    readImage8("/nonexistent/hillray/missing.png");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/hillray/missing.png"), std::string::npos)
        << e.what();
  }
}

TEST(ImageIoWrite, UnknownExtensionIsNamedAndNothingIsWritten) {
  ScratchDirectory dir;
  try {
    writeImage8(dir.path() / "out.nosuchformat", smallTestImage());
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(".nosuchformat"), std::string::npos) << e.what();
  }
  EXPECT_EQ(dir.entryCount(), 0);
}

TEST(ImageIoWrite, MissingExtensionIsAnError) {
  ScratchDirectory dir;
  EXPECT_THROW(writeImage8(dir.path() / "noextension", smallTestImage()), std::runtime_error);
  EXPECT_EQ(dir.entryCount(), 0);
}

TEST(ImageIoWrite, FailedRenameLeavesNoTemporaryAndTargetUntouched) {
  // The target is a non-empty directory: the temporary image is written, the rename fails.
  ScratchDirectory dir;
  const fs::path target = dir.path() / "taken.png";
  fs::create_directory(target);
  fs::create_directory(target / "content");
  EXPECT_THROW(writeImage8(target, smallTestImage()), std::runtime_error);
  EXPECT_EQ(dir.entryCount(), 1) << "only the directory that was in the way";
  EXPECT_TRUE(fs::is_directory(target / "content"));
}

TEST(ImageIoWrite, MissingDirectoryFailsWithoutCreatingAnything) {
  ScratchDirectory dir;
  EXPECT_THROW(writeImage8(dir.path() / "absent" / "out.png", smallTestImage()),
               std::runtime_error);
  EXPECT_EQ(dir.entryCount(), 0);
}

TEST(ImageIoWrite, InconsistentImageIsRejectedBeforeWriting) {
  ScratchDirectory dir;
  Image8 broken = smallTestImage();
  broken.values.pop_back();
  EXPECT_THROW(writeImage8(dir.path() / "out.png", broken), std::runtime_error);
  EXPECT_EQ(dir.entryCount(), 0);
}

// ---------------------------------------------------------------------------------------
// Formats, bit depths, alpha

// An image whose channels take many values, including out-of-range ones, and an alpha ramp.
Image variedImage(bool withAlpha) {
  Image image(7, 5);
  const double values[] = {-0.25, 0.0, 1e-3, 0.2, 127.5 / 255.0, 0.5, 0.998, 1.0, 1.5, 3.0};
  int n = 0;
  for (Color& pixel : image.pixels) {
    pixel = Color(values[n % 10], values[(n + 3) % 10], values[(n + 7) % 10]);
    ++n;
  }
  if (withAlpha) {
    for (size_t p = 0; p < image.pixels.size(); ++p) {
      image.alpha.push_back(double(p % 5) / 4.0);  // 0, 0.25, 0.5, 0.75, 1
    }
  }
  return image;
}

double quantised(double value, int bits) {
  return bits == 16 ? quantise16(value) / 65535.0 : quantise8(value) / 255.0;
}

struct IntegerFormat {
  const char* extension;
  int bits;
  bool alpha;
};

void PrintTo(const IntegerFormat& format, std::ostream* out) {
  *out << format.extension << "-" << format.bits << (format.alpha ? "-alpha" : "");
}

class ImageIoIntegerFormats : public testing::TestWithParam<IntegerFormat> {};

// Every value comes back exactly as quantised: k / 255 or k / 65535; alpha too.
TEST_P(ImageIoIntegerFormats, RoundTripKeepsEveryQuantisedValue) {
  const IntegerFormat format = GetParam();
  ScratchDirectory dir;
  const fs::path file = dir.path() / (std::string("out") + format.extension);
  const Image original = variedImage(format.alpha);
  writeImage(file, original, {format.bits, format.alpha});
  EXPECT_EQ(dir.entryCount(), 1) << "only the image, no temporary file left";

  const Image back = readImage(file);
  ASSERT_EQ(back.width, original.width);
  ASSERT_EQ(back.height, original.height);
  ASSERT_EQ(back.alpha.size(), format.alpha ? original.pixels.size() : 0u);
  for (size_t p = 0; p < original.pixels.size(); ++p) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(back.pixels[p][c], quantised(original.pixels[p][c], format.bits))
          << "pixel " << p << " channel " << c;
    }
    if (format.alpha) {
      // Straight alpha: the colour above does not depend on it, even where it is 0.
      EXPECT_EQ(back.alpha[p], quantised(original.alpha[p], format.bits)) << "pixel " << p;
    }
  }

  // As 8-bit RGB: the nearest 8-bit value of what the file holds.
  const Image8 back8 = readImage8(file);
  ASSERT_EQ(back8.channels, 3);
  for (size_t p = 0; p < original.pixels.size(); ++p) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(back8.values[p * 3 + c], quantise8(back.pixels[p][c]))
          << "pixel " << p << " channel " << c;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Formats, ImageIoIntegerFormats,
    testing::Values(IntegerFormat{".png", 8, false}, IntegerFormat{".png", 16, false},
                    IntegerFormat{".png", 8, true}, IntegerFormat{".png", 16, true},
                    IntegerFormat{".ppm", 8, false}, IntegerFormat{".ppm", 16, false},
                    IntegerFormat{".tif", 8, false}, IntegerFormat{".tif", 16, false},
                    IntegerFormat{".tif", 8, true}, IntegerFormat{".tif", 16, true}),
    [](const testing::TestParamInfo<IntegerFormat>& info) {
      return std::string(info.param.extension + 1) + std::to_string(info.param.bits) +
             (info.param.alpha ? "Alpha" : "");
    });

TEST(ImageIoQuantise, SixteenBitsRoundHalfStepsUpAndClamp) {
  EXPECT_EQ(quantise16(0.5), 32768);  // 32767.5
  EXPECT_EQ(quantise16(0.25), 16384);  // 16383.75
  EXPECT_EQ(quantise16(1.0), 65535);
  EXPECT_EQ(quantise16(1.5), 65535);
  EXPECT_EQ(quantise16(-0.2), 0);
  EXPECT_EQ(quantise16(0.0), 0);
  EXPECT_EQ(quantise16(std::numeric_limits<double>::quiet_NaN()), 0);
  for (int k = 0; k < 65535; ++k) {
    ASSERT_EQ(quantise16((k + 0.5) / 65535.0), k + 1) << k;
    ASSERT_EQ(quantise16((k + 0.5 - 1e-4) / 65535.0), k) << k;
  }
}

// Every half-step (k + 0.5) / 65535 is stored as k + 1, and a value just below it as k, in
// each 16-bit format (PNG by libpng, PPM by hand, TIFF by OpenImageIO).
TEST(ImageIoRoundTrip, SixteenBitFilesRoundEveryHalfStepUp) {
  Image image(65535, 2);
  for (int k = 0; k < 65535; ++k) {
    image.at(k, 0) = Color((k + 0.5) / 65535.0);
    image.at(k, 1) = Color((k + 0.5 - 1e-4) / 65535.0);
  }
  ScratchDirectory dir;
  for (const char* extension : {".png", ".ppm", ".tif"}) {
    const fs::path file = dir.path() / (std::string("steps") + extension);
    writeImage(file, image, {.bitsPerChannel = 16});
    const Image back = readImage(file);
    ASSERT_EQ(back.width, 65535);
    int wrong = 0;
    for (int k = 0; k < 65535; ++k) {
      for (int c = 0; c < 3; ++c) {
        if (back.at(k, 0)[c] != (k + 1) / 65535.0) ++wrong;
        if (back.at(k, 1)[c] != k / 65535.0) ++wrong;
      }
    }
    EXPECT_EQ(wrong, 0) << extension;
  }
}

TEST(ImageIoRoundTrip, OpenExrKeepsFloatsUnclampedWithAlpha) {
  ScratchDirectory dir;
  const fs::path file = dir.path() / "linear.exr";
  Image image(3, 2);
  const double values[] = {3.5, -0.25, 1e-3, 1.0, 0.0, 100.0, 127.5 / 255.0, -7.0, 0.1};
  for (size_t p = 0; p < image.pixels.size(); ++p) {
    image.pixels[p] = Color(values[p], values[(p + 1) % 9], values[(p + 5) % 9]);
    image.alpha.push_back(p == 0 ? 0.0 : 1.0 / double(p));
  }
  writeImage(file, image, {.bitsPerChannel = 16, .alpha = true});  // bits: integer formats only
  EXPECT_EQ(dir.entryCount(), 1);
  const Image back = readImage(file);
  ASSERT_EQ(back.width, 3);
  ASSERT_EQ(back.height, 2);
  ASSERT_EQ(back.alpha.size(), image.pixels.size());
  for (size_t p = 0; p < image.pixels.size(); ++p) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(back.pixels[p][c], double(float(image.pixels[p][c]))) << p << " " << c;
    }
    EXPECT_EQ(back.alpha[p], double(float(image.alpha[p]))) << p;
  }
  // As 8 bits the floats are clamped and quantised.
  const Image8 back8 = readImage8(file);
  EXPECT_EQ(back8.value(0, 0, 0), 255);  // 3.5
  EXPECT_EQ(back8.value(0, 0, 1), 0);    // -0.25
}

TEST(ImageIoRoundTrip, FloatFilesHoldOnlyFiniteValues) {
  // Colours beyond the largest float (1e308: a light of that brightness) would round to
  // infinity; a float file gets the largest finite float of their sign instead, as PNG
  // clamps to its own range (issue 15, "smaller"). A NaN is written as 0.
  ScratchDirectory dir;
  Image image(2, 2);
  image.pixels[0] = Color(1e308, -1e308, 0.5);
  image.pixels[1] = Color(3.0e38, 3.5e38, std::numeric_limits<double>::infinity());
  image.pixels[2] = Color(std::numeric_limits<double>::quiet_NaN(), 1.0, 2.0);
  image.pixels[3] = Color(0.25, 0.0, -0.0);
  const double largest = FLT_MAX;
  const double expected[4][3] = {{largest, -largest, 0.5},
                                 {double(3.0e38f), largest, largest},
                                 {0.0, 1.0, 2.0},
                                 {0.25, 0.0, 0.0}};
  for (const char* name : {"bright.exr", "bright.hdr"}) {
    const fs::path file = dir.path() / name;
    writeImage(file, image, {});
    const Image back = readImage(file);
    ASSERT_EQ(back.width, 2) << name;
    for (size_t p = 0; p < image.pixels.size(); ++p) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(std::isfinite(back.pixels[p][c])) << name << " " << p << " " << c;
        if (std::string(name).ends_with(".exr")) {
          EXPECT_EQ(back.pixels[p][c], expected[p][c]) << p << " " << c;
        }
      }
    }
    // Radiance HDR shares one exponent per pixel (RGBE): the brightest channel stays bright.
    EXPECT_GE(back.pixels[0][0], 1e38) << name;
  }
}

TEST(ImageIoRoundTrip, OpacityIsWrittenWhenAlphaIsAskedOfAnOpaqueImage) {
  ScratchDirectory dir;
  const fs::path file = dir.path() / "opaque.png";
  writeImage(file, variedImage(false), {.alpha = true});
  const Image back = readImage(file);
  ASSERT_EQ(back.alpha.size(), back.pixels.size());
  for (double a : back.alpha) EXPECT_EQ(a, 1.0);
}

TEST(ImageIoRoundTrip, JpegIsWrittenLossily) {
  ScratchDirectory dir;
  const fs::path file = dir.path() / "flat.jpg";
  Image image(16, 16);
  for (Color& pixel : image.pixels) pixel = Color(0.2, 0.5, 0.8);
  writeImage(file, image);
  const Image8 back = readImage8(file);
  ASSERT_EQ(back.width, 16);
  ASSERT_EQ(back.height, 16);
  EXPECT_NEAR(back.value(8, 8, 0), quantise8(0.2), 4);
  EXPECT_NEAR(back.value(8, 8, 1), quantise8(0.5), 4);
  EXPECT_NEAR(back.value(8, 8, 2), quantise8(0.8), 4);
}

// The chunks a PNG holds, by type, and IHDR's bit depth and colour type.
struct PngChunks {
  int bitDepth = -1;
  int colourType = -1;
  std::vector<std::string> types;
  std::string gama;  // gAMA's four data bytes
};

PngChunks pngChunksOf(const fs::path& file) {
  const std::string bytes = readFile(file);
  PngChunks chunks;
  const auto u32 = [&](size_t at) {
    return (std::uint32_t(std::uint8_t(bytes[at])) << 24) |
           (std::uint32_t(std::uint8_t(bytes[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(bytes[at + 2])) << 8) | std::uint32_t(std::uint8_t(bytes[at + 3]));
  };
  for (size_t at = 8; at + 8 <= bytes.size();) {
    const std::uint32_t length = u32(at);
    const std::string type = bytes.substr(at + 4, 4);
    chunks.types.push_back(type);
    if (type == "IHDR") {
      chunks.bitDepth = std::uint8_t(bytes[at + 16]);
      chunks.colourType = std::uint8_t(bytes[at + 17]);
    }
    if (type == "gAMA") chunks.gama = bytes.substr(at + 8, 4);
    at += 12 + length;
  }
  return chunks;
}

// As POV-Ray writes with File_Gamma=1.0: gAMA 1.0 (100000) and no sRGB chunk.
TEST(ImageIoPng, HeaderSaysLinearAndTheDepthAndChannels) {
  ScratchDirectory dir;
  const std::string gamma1{'\x00', '\x01', '\x86', '\xa0'};  // 100000
  writeImage(dir.path() / "rgb8.png", variedImage(false));
  const PngChunks rgb8 = pngChunksOf(dir.path() / "rgb8.png");
  EXPECT_EQ(rgb8.bitDepth, 8);
  EXPECT_EQ(rgb8.colourType, 2);  // RGB
  EXPECT_EQ(rgb8.gama, gamma1);
  EXPECT_EQ(std::count(rgb8.types.begin(), rgb8.types.end(), "sRGB"), 0);
  EXPECT_EQ(rgb8.types.back(), "IEND");

  writeImage(dir.path() / "rgba16.png", variedImage(true), {16, true});
  const PngChunks rgba16 = pngChunksOf(dir.path() / "rgba16.png");
  EXPECT_EQ(rgba16.bitDepth, 16);
  EXPECT_EQ(rgba16.colourType, 6);  // RGB + alpha
  EXPECT_EQ(rgba16.gama, gamma1);
}

// libpng (hillray's PNG reader) and OpenImageIO read hillray's PNGs alike: same samples,
// same straight alpha.
TEST(ImageIoPng, OpenImageIoReadsTheSameSamples) {
  ScratchDirectory dir;
  for (const int bits : {8, 16}) {
    const fs::path file = dir.path() / ("alpha" + std::to_string(bits) + ".png");
    writeImage(file, variedImage(true), {bits, true});
    const Image ours = readImage(file);
    const image_files::Raster theirs = image_files::oiio::read(file, std::nullopt);
    ASSERT_EQ(theirs.channels, 4);
    ASSERT_EQ(theirs.type, bits == 16 ? image_files::SampleType::uint16
                                      : image_files::SampleType::uint8);
    for (size_t p = 0; p < ours.pixels.size(); ++p) {
      for (int c = 0; c < 4; ++c) {
        const double value = c < 3 ? ours.pixels[p][c] : ours.alpha[p];
        const int ourSample = bits == 16 ? quantise16(value) : quantise8(value);
        const int theirSample = bits == 16 ? theirs.u16[p * 4 + c] : theirs.u8[p * 4 + c];
        EXPECT_EQ(ourSample, theirSample) << bits << " bits, pixel " << p << " channel " << c;
      }
    }
  }
}

// The hand-written PPM writer, checked by OpenImageIO's reader (exact for 8 bits).
TEST(ImageIoPpm, OpenImageIoReadsTheSameSamples) {
  ScratchDirectory dir;
  const fs::path file = dir.path() / "out.ppm";
  writeImage(file, variedImage(false));
  const Image ours = readImage(file);
  const image_files::Raster theirs = image_files::oiio::read(file, std::nullopt);
  ASSERT_EQ(theirs.channels, 3);
  ASSERT_EQ(theirs.type, image_files::SampleType::uint8);
  for (size_t p = 0; p < ours.pixels.size(); ++p) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(quantise8(ours.pixels[p][c]), theirs.u8[p * 3 + c]) << p << " " << c;
    }
  }
}

// Byte for byte what Netpbm defines: P6, width, height, maxval, then samples, 16-bit ones
// most significant byte first.
TEST(ImageIoPpm, SixteenBitFileIsBigEndianAndReadsBack) {
  ScratchDirectory dir;
  const fs::path file = dir.path() / "two.ppm";
  Image image(2, 1);
  image.at(0, 0) = Color(1.0 / 65535, 2.0 / 65535, 0x8001 / 65535.0);
  image.at(1, 0) = Color(1.0, 0.0, 0xabcd / 65535.0);
  writeImage(file, image, {.bitsPerChannel = 16});
  EXPECT_EQ(readFile(file), std::string("P6\n2 1\n65535\n") +
                                std::string("\x00\x01\x00\x02\x80\x01\xff\xff\x00\x00\xab\xcd", 12));
  // A header with comments and odd spacing, as other programs write.
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      << "P6 # comment\n2\t1\n# another\n65535\n" << std::string("\x00\x01\x00\x02\x80\x01\xff\xff\x00\x00\xab\xcd", 12);
  const Image back = readImage(file);
  ASSERT_EQ(back.width, 2);
  EXPECT_EQ(quantise16(back.at(0, 0).b), 0x8001);
  EXPECT_EQ(quantise16(back.at(1, 0).r), 0xffff);
  EXPECT_EQ(quantise16(back.at(1, 0).b), 0xabcd);
  // Truncated: an error, not garbage.
  std::ofstream(file, std::ios::binary | std::ios::trunc) << "P6\n2 1\n65535\n\x01\x02";
  EXPECT_THROW(readImage8(file), std::runtime_error);
}

TEST(ImageIoPng, IsRecognisedByContentWhateverItsName) {
  ScratchDirectory dir;
  writeImage8(dir.path() / "out.png", smallTestImage());
  fs::rename(dir.path() / "out.png", dir.path() / "out.data");
  EXPECT_EQ(readImage8(dir.path() / "out.data").values, smallTestImage().values);
}

TEST(ImageIoPng, TruncatedFileIsAnErrorNamingIt) {
  ScratchDirectory dir;
  const fs::path file = dir.path() / "cut.png";
  writeImage(file, variedImage(false));
  const std::string bytes = readFile(file);
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
  try {
    readImage8(file);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read image '" + file.string() + "'"),
              std::string::npos)
        << e.what();
  }
  std::ofstream(file, std::ios::binary | std::ios::trunc) << "\x89PNG\r\n\x1a\n garbage";
  EXPECT_THROW(readImage(file), std::runtime_error);
}

TEST(ImageIoWrite, AlphaInAFormatWithoutItIsAnErrorBeforeWriting) {
  ScratchDirectory dir;
  for (const char* name : {"out.ppm", "out.jpg"}) {
    const fs::path file = dir.path() / name;
    try {
      checkImageOutputPath(file, {.alpha = true});
      FAIL() << "expected an exception for " << name;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("cannot hold an alpha channel"), std::string::npos)
          << e.what();
    }
    EXPECT_THROW(writeImage(file, variedImage(true), {.alpha = true}), std::runtime_error);
    EXPECT_NO_THROW(checkImageOutputPath(file));
  }
  EXPECT_THROW(writeImage8(dir.path() / "out.ppm", imageOf(1, 1, 4, {1, 2, 3, 4})),
               std::runtime_error);
  EXPECT_EQ(dir.entryCount(), 0);
  for (const char* name : {"out.png", "out.tif", "out.exr"}) {
    EXPECT_NO_THROW(checkImageOutputPath(dir.path() / name, {.alpha = true})) << name;
  }
}

TEST(ImageIoWrite, BitDepthOtherThan8Or16IsAnError) {
  ScratchDirectory dir;
  EXPECT_THROW(checkImageOutputPath(dir.path() / "out.png", {.bitsPerChannel = 12}),
               std::runtime_error);
  EXPECT_THROW(writeImage(dir.path() / "out.png", variedImage(false), {.bitsPerChannel = 32}),
               std::runtime_error);
  EXPECT_EQ(dir.entryCount(), 0);
}

TEST(ImageIoWrite, CheckNamesAnUnknownExtensionAndAMissingDirectory) {
  ScratchDirectory dir;
  try {
    checkImageOutputPath(dir.path() / "out.xyz");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown image file extension '.xyz'"),
              std::string::npos)
        << e.what();
  }
  try {
    checkImageOutputPath(dir.path() / "absent" / "out.png");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(checkImageOutputPath(dir.path() / "out.PNG"));
  EXPECT_NO_THROW(checkImageOutputPath(dir.path() / "out.tiff", {.bitsPerChannel = 16}));
  EXPECT_THROW(writeImage(dir.path() / "out.xyz", variedImage(false)), std::runtime_error);
  EXPECT_EQ(dir.entryCount(), 0);
}

// Each writer (libpng, PPM by hand, OpenImageIO) writes the temporary file, then the rename
// fails: the temporary file is removed and what was in the way is untouched.
TEST(ImageIoWrite, FailedRenameLeavesNothingInEveryFormat) {
  for (const char* name : {"taken.png", "taken.ppm", "taken.tif", "taken.exr"}) {
    ScratchDirectory dir;
    const fs::path target = dir.path() / name;
    fs::create_directory(target);
    fs::create_directory(target / "content");
    EXPECT_THROW(writeImage(target, variedImage(false), {.bitsPerChannel = 16}),
                 std::runtime_error)
        << name;
    EXPECT_EQ(dir.entryCount(), 1) << name << ": only the directory that was in the way";
    EXPECT_TRUE(fs::is_directory(target / "content"));
  }
}

// ---------------------------------------------------------------------------------------
// OpenImageIO is loaded only for formats other than PNG and PPM/PGM.
//
// Whether a process has loaded it can only be seen in a process that has done nothing else:
// the test binary may have run other tests first (when run directly rather than one test per
// process under CTest). So these tests start fresh processes: this test binary itself, in a
// child mode chosen by an environment variable and run before main (below), and `hillray`.

constexpr const char* kChildModeVariable = "HILLRAY_IMAGE_IO_TEST_CHILD";

bool mappedIntoThisProcess(const std::string& name) {
  return readFile("/proc/self/maps").find(name) != std::string::npos;
}

int fail(const std::string& why) {
  std::cerr << "child: " << why << "\n";
  return 1;
}

// Writes and reads PNGs every way there is, then checks that neither OpenImageIO nor the
// module is mapped; then writes a TIFF and checks that both are (so the check can see them).
int pngOnlyChild(const fs::path& dir) {
  if (mappedIntoThisProcess("libOpenImageIO")) {
    return fail("libOpenImageIO is mapped before any image was touched: something links it");
  }
  checkImageOutputPath(dir / "a.png", {.bitsPerChannel = 16, .alpha = true});
  writeImage(dir / "a.png", variedImage(true), {.bitsPerChannel = 16, .alpha = true});
  writeImage(dir / "b.png", variedImage(false));
  writeImage8(dir / "c.png", smallTestImage());
  writeImage(dir / "d.ppm", variedImage(false));
  if (readImage(dir / "a.png").alpha.empty()) return fail("a.png lost its alpha");
  if (readImage8(dir / "c.png").values != smallTestImage().values) return fail("c.png changed");
  readImage8(dir / "b.png");
  if (readImage8(dir / "d.ppm").values != readImage8(dir / "b.png").values) {
    return fail("d.ppm and b.png differ");
  }
  if (mappedIntoThisProcess("libOpenImageIO") || mappedIntoThisProcess("hillray_oiio_images") ||
      image_files::oiio::loaded()) {
    return fail("OpenImageIO was loaded for PNG and PPM files");
  }
  writeImage(dir / "e.tif", variedImage(false));
  if (!mappedIntoThisProcess("libOpenImageIO") || !mappedIntoThisProcess("hillray_oiio_images")) {
    return fail("writing a TIFF did not map OpenImageIO: the check above cannot see it");
  }
  return 0;
}

// HILLRAY_OIIO_MODULE names a missing file: a TIFF cannot be written, and says why; PNG works.
int missingModuleChild(const fs::path& dir) {
  try {
    writeImage(dir / "out.tif", variedImage(false));
    return fail("writing a TIFF without the module succeeded");
  } catch (const std::runtime_error& e) {
    std::cerr << e.what() << "\n";
  }
  writeImage(dir / "out.png", variedImage(false));
  return 0;
}

// Runs before main, so that nothing else has happened in the process.
const bool childModeChecked = [] {
  const char* mode = std::getenv(kChildModeVariable);
  if (!mode) return false;
  const std::string value(mode);
  const size_t colon = value.find(':');
  int status = 2;
  try {
    const std::string name = value.substr(0, colon);
    const fs::path dir = colon == std::string::npos ? fs::path() : fs::path(value.substr(colon + 1));
    status = name == "png-only"         ? pngOnlyChild(dir)
             : name == "missing-module" ? missingModuleChild(dir)
                                        : fail("unknown mode " + name);
  } catch (const std::exception& e) {
    status = fail(std::string("exception: ") + e.what());
  }
  std::fflush(nullptr);
  ::_exit(status);
}();

CommandResult runThisBinaryAsChild(const fs::path& dir, const std::string& mode,
                                   const std::string& environment = "") {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  testing_support::CommandOptions options;
  options.prefix = environment + " " + kChildModeVariable + "='" + mode + ":" + dir.string() + "'";
  return testing_support::runCommand("'" + self.string() + "'", options);
}

TEST(ImageIoStartUp, PngAndPpmNeverLoadOpenImageIo) {
  ScratchDirectory dir;
  const CommandResult child = runThisBinaryAsChild(dir.path(), "png-only");
  EXPECT_EQ(child.status, 0) << child.err;
}

TEST(ImageIoStartUp, MissingModuleIsAClearErrorAndPngStillWorks) {
  ScratchDirectory dir;
  const std::string missing = (dir.path() / "no-such-module.so").string();
  const CommandResult child =
      runThisBinaryAsChild(dir.path(), "missing-module", "HILLRAY_OIIO_MODULE='" + missing + "'");
  EXPECT_EQ(child.status, 0) << child.err;
  EXPECT_NE(child.err.find("cannot write image '" + (dir.path() / "out.tif").string() + "'"),
            std::string::npos)
      << child.err;
  EXPECT_NE(child.err.find("OpenImageIO"), std::string::npos) << child.err;
  EXPECT_NE(child.err.find(missing), std::string::npos) << child.err;
  EXPECT_FALSE(fs::exists(dir.path() / "out.tif"));
  EXPECT_TRUE(fs::exists(dir.path() / "out.png"));
}

// `hillray render` to a PNG: the dynamic loader's own record of every library it loads
// (LD_DEBUG=files) names neither OpenImageIO nor the module; to a TIFF, it names both.
TEST(ImageIoStartUp, HillrayRenderLoadsOpenImageIoOnlyForOtherFormats) {
  ScratchDirectory dir;
  std::ofstream(dir.path() / "scene.sdl") << "camera { eye 0 0 6 look 0 0 0 }\n"
                                             "light 4 5 6 1 1 1\n"
                                             "push translate 1.5 0 0 sphere pop\n";
  const auto render = [&](const std::string& output) {
    testing_support::CommandOptions options(dir.path());
    options.prefix = "LD_DEBUG=files";
    return testing_support::runHillray("render scene.sdl -o " + output + " --width 8 --height 6", options);
  };
  const CommandResult png = render("out.png");
  ASSERT_EQ(png.status, 0) << png.err;
  ASSERT_NE(png.err.find("libm.so"), std::string::npos) << "LD_DEBUG=files said nothing";
  EXPECT_EQ(png.err.find("libOpenImageIO"), std::string::npos) << png.err;
  EXPECT_EQ(png.err.find("hillray_oiio_images"), std::string::npos) << png.err;
  EXPECT_TRUE(fs::exists(dir.path() / "out.png"));

  const CommandResult tiff = render("out.tif");
  ASSERT_EQ(tiff.status, 0) << tiff.err;
  EXPECT_NE(tiff.err.find("hillray_oiio_images"), std::string::npos) << tiff.err;
  EXPECT_NE(tiff.err.find("libOpenImageIO"), std::string::npos) << tiff.err;
  EXPECT_TRUE(fs::exists(dir.path() / "out.tif"));
}

}  // namespace
}  // namespace hillray
