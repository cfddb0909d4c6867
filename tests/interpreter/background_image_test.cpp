// `backgroundImage FILE` (render/backdrop.hpp): read and found like makePixmap's files, with
// located errors; the backdrop fills the frame, so a camera ray through a pixel centre shows
// the texel at that place of the picture, scaled to the frame; mirror rays do not see it.
#include "grammar/parser.hpp"
#include "image/image_io.hpp"
#include "interpreter/interpreter.hpp"
#include "render/backdrop.hpp"
#include "render/camera.hpp"
#include "render/default_camera.hpp"
#include "render/renderer.hpp"
#include "tests/interpreter/interpreter_test_support.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace hillray {
namespace {

namespace fs = std::filesystem;
using testing_support::errorOf;

// 4 x 3 texels, each of its own colour: red is 10 + 60 x, green 10 + 80 y (y from the top).
Image8 testPicture() {
  Image8 picture;
  picture.width = 4;
  picture.height = 3;
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) {
      picture.values.insert(picture.values.end(), {static_cast<std::uint8_t>(10 + 60 * x),
                                                   static_cast<std::uint8_t>(10 + 80 * y), 7});
    }
  }
  return picture;
}

std::string writeScene(const fs::path& dir, const std::string& text) {
  const fs::path path = dir / "scene.sdl";
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

TEST(BackgroundImage, FillsTheFrameBehindTheSceneAtAnyImageSize) {
  testing_support::ScratchDirectory dir("hillray-background");
  writeImage8(dir.path() / "sky.bmp", testPicture());
  const Evaluation e = evaluate(parseFile(writeScene(
      dir.path(), "camera { eye 0 0 5 look 0 0 0 }\nbackgroundImage sky.bmp\n"
                  "push translate 0 0 -1 scale .01 .01 .01 sphere pop\n")));
  ASSERT_NE(e.scene.settings.backgroundImage, nullptr);
  EXPECT_EQ(e.scene.settings.backgroundImage->width, 4);
  for (const auto& [width, height] : {std::pair{40, 30}, std::pair{24, 9}}) {
    RenderSettings settings;
    settings.width = width;
    settings.height = height;
    const Image8 image = quantise(renderScene(e.scene, settings));
    for (int y = 0; y < height; y += 2) {
      for (int x = 0; x < width; x += 3) {
        const int u = (2 * x + 1) * 4 / (2 * width);   // the texel under the pixel's centre
        const int v = (2 * y + 1) * 3 / (2 * height);
        if (std::abs(x - width / 2) < 3 && std::abs(y - height / 2) < 3) continue;  // the ball
        EXPECT_EQ(image.value(x, y, 0), 10 + 60 * u) << width << "x" << height << " at " << x << "," << y;
        EXPECT_EQ(image.value(x, y, 1), 10 + 80 * v) << width << "x" << height << " at " << x << "," << y;
      }
    }
  }
}

TEST(BackgroundImage, MirrorsShowTheBackgroundColour) {
  testing_support::ScratchDirectory dir("hillray-background");
  writeImage8(dir.path() / "sky.png", testPicture());
  // A large mirror square turned 80 degrees from facing the camera: the camera rays glance
  // off it and go on forward, 20 degrees aside, into the backdrop's rectangle (which lies at
  // depth 29.6, 22.8 wide each side), yet show the background colour.
  const Evaluation e = evaluate(parseFile(writeScene(
      dir.path(), "camera { eye 0 0 5 look 0 0 0 viewAngle 60 }\nbackground 0 .5 0\n"
                  "backgroundImage sky.png\nambient 0 0 0 diffuse 0 0 0 reflectivity 1\n"
                  "rotate 80 0 1 0 scale 10 10 1 square\n")));
  RenderSettings settings;
  settings.width = 8;
  settings.height = 6;
  const Image8 image = quantise(renderScene(e.scene, settings));
  EXPECT_EQ(image.value(4, 3, 1), 128);
  EXPECT_EQ(image.value(4, 3, 0), 0);
}

TEST(BackgroundImage, ErrorsNameTheFileAndWhereItWasLooked) {
  testing_support::ScratchDirectory dir("hillray-background");
  EvaluationOptions options;
  options.searchDirectories = {dir.path() / "pictures"};
  const auto missing = errorOf("backgroundImage sky.png", options, (dir.path() / "s.sdl").string());
  EXPECT_NE(missing.message.find("backgroundImage file `sky.png` not found"), std::string::npos)
      << missing.message;
  ASSERT_GE(missing.notes.size(), 2u);
  EXPECT_NE(missing.notes[1].find("pictures"), std::string::npos);
  std::ofstream(dir.path() / "bad.png") << "no picture";
  const auto bad = errorOf("backgroundImage bad.png", {}, (dir.path() / "s.sdl").string());
  EXPECT_NE(bad.message.find("cannot be read as a picture"), std::string::npos) << bad.message;
  EXPECT_EQ(bad.column, 17u);
  try {
    parseText("backgroundImage\n", "t.sdl");
    ADD_FAILURE() << "no error without a file name";
  } catch (const SourceError& error) {
    EXPECT_NE(std::string(error.what()).find("backgroundImage FILE"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace hillray
