#include "render/image.hpp"
#include "render/image_io.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hillray {
namespace {

namespace fs = std::filesystem;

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

}  // namespace
}  // namespace hillray
