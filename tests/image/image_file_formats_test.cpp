// The closed family of image file formats (image/image_file_formats.hpp): one row per member,
// found by extension for writing and by content for reading.
#include "image/image.hpp"
#include "image/image_file_formats.hpp"
#include "image/image_files_oiio_loader.hpp"
#include "image/image_io.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace hillray::image_files {
namespace {

namespace fs = std::filesystem;

TEST(ImageFileFormats, ListEveryMemberAtItsIndexWithTheCatchAllLast) {
  const auto formats = fileFormats();
  ASSERT_EQ(formats.size(), 4u);
  for (std::size_t i = 0; i < formats.size(); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(formats[i].format), i);
    EXPECT_EQ(&fileFormat(formats[i].format), &formats[i]);
    EXPECT_NE(formats[i].outputSupport, nullptr);
    EXPECT_NE(formats[i].write, nullptr);
    EXPECT_NE(formats[i].read, nullptr);
  }
  EXPECT_EQ(formats.back().format, FileFormat::openImageIO);
  EXPECT_TRUE(formats.back().extension.empty());
  EXPECT_EQ(formats.back().recognises, nullptr);
}

TEST(ImageFileFormats, ChoosesTheWriterByLowerCaseExtension) {
  EXPECT_EQ(lowercaseExtension("dir.x/Out.PNG"), ".png");
  EXPECT_EQ(lowercaseExtension("out"), "");
  EXPECT_EQ(formatForExtension(".png").format, FileFormat::png);
  EXPECT_EQ(formatForExtension(".ppm").format, FileFormat::pnm);
  EXPECT_EQ(formatForExtension(".tif").format, FileFormat::openImageIO);
  EXPECT_EQ(formatForExtension(".pgm").format, FileFormat::openImageIO);
  // Choosing does not load OpenImageIO; asking what it can write does.
  const bool loadedBefore = oiio::loaded();
  const OutputSupport png = fileFormat(FileFormat::png).outputSupport("a.png");
  EXPECT_TRUE(png.writable && png.alpha && !png.floatSamples);
  const OutputSupport ppm = fileFormat(FileFormat::pnm).outputSupport("a.ppm");
  EXPECT_TRUE(ppm.writable && !ppm.alpha && !ppm.floatSamples);
  EXPECT_EQ(oiio::loaded(), loadedBefore);
}

TEST(ImageFileFormats, EachFormatRecognisesItsOwnContentOnly) {
  testing_support::ScratchDirectory dir("hillray-image-formats");
  Image8 image;
  image.width = 2;
  image.height = 1;
  image.values = {1, 2, 3, 4, 5, 6};
  // Written under swapped names: the content, not the name, decides.
  writeImage8(dir.path() / "png.png", image);
  writeImage8(dir.path() / "ppm.ppm", image);
  fs::rename(dir.path() / "png.png", dir.path() / "png.ppm");
  fs::rename(dir.path() / "ppm.ppm", dir.path() / "ppm.png");
  const FileFormatInfo& png = fileFormat(FileFormat::png);
  const FileFormatInfo& pnm = fileFormat(FileFormat::pnm);
  EXPECT_TRUE(png.recognises(dir.path() / "png.ppm"));
  EXPECT_FALSE(png.recognises(dir.path() / "ppm.png"));
  EXPECT_TRUE(pnm.recognises(dir.path() / "ppm.png"));
  EXPECT_FALSE(pnm.recognises(dir.path() / "png.ppm"));
  EXPECT_FALSE(png.recognises(dir.path() / "absent.png"));
  EXPECT_EQ(readImage8(dir.path() / "png.ppm").values, image.values);
  EXPECT_EQ(readImage8(dir.path() / "ppm.png").values, image.values);
}

}  // namespace
}  // namespace hillray::image_files

namespace hillray {
namespace {

TEST(LinearImage, IsTheInverseOfQuantisingEvery8BitValue) {
  Image8 rgb;
  rgb.width = 256;
  rgb.height = 1;
  for (int v = 0; v < 256; ++v) {
    for (int c = 0; c < 3; ++c) rgb.values.push_back(static_cast<std::uint8_t>((v + 85 * c) % 256));
  }
  const Image linear = linearImage(rgb);
  ASSERT_EQ(linear.width, 256);
  ASSERT_EQ(linear.height, 1);
  EXPECT_DOUBLE_EQ(linear.at(255, 0).r, 1.0);
  EXPECT_DOUBLE_EQ(linear.at(0, 0).r, 0.0);
  EXPECT_DOUBLE_EQ(linear.at(1, 0).g, 86.0 / 255.0);
  EXPECT_EQ(quantise(linear).values, rgb.values);
}

TEST(LinearImage, RepeatsGreyAndDropsAlpha) {
  Image8 greyAlpha;
  greyAlpha.width = 2;
  greyAlpha.height = 1;
  greyAlpha.channels = 2;
  greyAlpha.values = {51, 255, 102, 0};
  const Image grey = linearImage(greyAlpha);
  EXPECT_EQ(grey.at(0, 0), Color(0.2));
  EXPECT_EQ(grey.at(1, 0), Color(0.4));
  EXPECT_TRUE(grey.alpha.empty());

  Image8 rgba;
  rgba.width = 1;
  rgba.height = 1;
  rgba.channels = 4;
  rgba.values = {0, 51, 255, 7};
  EXPECT_EQ(linearImage(rgba).at(0, 0), Color(0.0, 0.2, 1.0));
}

}  // namespace
}  // namespace hillray
