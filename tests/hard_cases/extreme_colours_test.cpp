// Hard cases, family "extreme colours": a lit sphere rendered under lights of brightness 1 up
// to 1e308 (and a negative one, which Hill's arithmetic subtracts), written to every file
// format of float samples, read back. Every value read is finite, and a channel the render
// made brighter than the format holds reads as bright as the format allows, never as black.
// Issue 15, "smaller": colours near 1e308 became Inf in EXR output (PNG clamps).

#include "image/image_io.hpp"
#include "render/renderer.hpp"
#include "tests/interpreter/interpreter_test_support.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

namespace hillray {
namespace {

std::string litSphere(const std::string& brightness) {
  return "camera { eye 0 0 4 look 0 0 0 up 0 1 0 viewAngle 40 }\n"
         "light 3 4 5 " + brightness + " " + brightness + " " + brightness + "\n"
         "diffuse .7 .7 .7 sphere\n";
}

TEST(ExtremeColours, FloatFilesHoldOnlyFiniteValuesAndKeepTheBrightest) {
  testing_support::ScratchDirectory dir;
  for (const std::string brightness : {"1", "1e30", "1e39", "1e300", "1e308", "-1e308"}) {
    const testing_support::Evaluated scene = testing_support::run(litSphere(brightness));
    RenderSettings settings;
    settings.width = 8;
    settings.height = 6;
    settings.threads = 1;
    const Image image = renderScene(scene.scene(), settings);
    // The format's largest finite magnitude (docs/robustness.md, "Colours").
    for (const auto& [extension, largest] : {std::pair{".exr", 3.4e38}, std::pair{".hdr", 1.6e38}}) {
      const auto file = dir.path() / ("sphere" + std::string(extension));
      writeImage(file, image, {});
      const Image back = readImage(file);
      int infinite = 0, darkened = 0;
      for (std::size_t p = 0; p < image.pixels.size(); ++p) {
        for (int c = 0; c < 3; ++c) {
          const double written = image.pixels[p][c], read = back.pixels[p][c];
          if (!std::isfinite(read)) ++infinite;
          if (written > largest && read < 0.5 * largest) ++darkened;
        }
      }
      EXPECT_EQ(infinite, 0) << brightness << " " << extension;
      EXPECT_EQ(darkened, 0) << brightness << " " << extension;
    }
  }
}

}  // namespace
}  // namespace hillray
