// hillray's own adaptive antialiasing: one sample on flat pixels, many only on edges, and an
// image that does not depend on how the image is cut into tiles.
#include "render/antialiasing.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hillray {
namespace {

// A vertical edge at x = 10.3 across a 20 x 6 image: white left of it, black right of it.
Color edgeScene(double x, double) { return x < 10.3 ? Color(1.0) : Color(0.0); }

AntialiasingSettings adaptive(double threshold, int samplesPerAxis) {
  AntialiasingSettings settings;
  settings.method = AntialiasingMethod::adaptive;
  settings.threshold = threshold;
  settings.samplesPerAxis = samplesPerAxis;
  settings.seed = 7;
  return settings;
}

TEST(AdaptiveSamplingTest, ExtraSamplesGoOnlyToEdgePixels) {
  Image image(20, 6);
  std::vector<int> samplesInColumn(20, 0);
  const SampleTracer trace = [&](double x, double y) {
    ++samplesInColumn[static_cast<int>(x)];
    return edgeScene(x, y);
  };
  makeAntialiaser(adaptive(0.1, 8))->renderTile(Tile{0, 0, 20, 6}, trace, image);
  for (int column = 0; column < 20; ++column) {
    const bool edge = column == 9 || column == 10;  // their centres differ across the edge
    if (edge) {
      EXPECT_GT(samplesInColumn[column], 6) << column;
    } else {
      EXPECT_EQ(samplesInColumn[column], 6) << column;  // the centre of each of 6 rows
    }
  }
  // The pixel the edge crosses converges near its coverage, 0.3; flat pixels are exact.
  EXPECT_NEAR(image.at(10, 3).r, 0.3, 0.08);
  EXPECT_EQ(image.at(2, 3), Color(1.0));
  EXPECT_EQ(image.at(17, 3), Color(0.0));
}

TEST(AdaptiveSamplingTest, TilesDoNotChangeTheImage) {
  const SampleTracer trace = [](double x, double y) {
    return (x - 9.7) * (x - 9.7) + (y - 5.2) * (y - 5.2) < 16.0 ? Color(0.9, 0.5, 0.1) : Color(0.1);
  };
  const auto method = makeAntialiaser(adaptive(0.1, 6));
  Image whole(20, 12), pieces(20, 12);
  method->renderTile(Tile{0, 0, 20, 12}, trace, whole);
  for (int y = 0; y < 12; y += 5) {
    for (int x = 0; x < 20; x += 7) {
      method->renderTile(Tile{x, y, std::min(x + 7, 20), std::min(y + 5, 12)}, trace, pieces);
    }
  }
  EXPECT_EQ(whole.pixels, pieces.pixels);
}

TEST(AdaptiveSamplingTest, ErrorFallsBelowOneSamplePerPixel) {
  // A disc: the exact coverage of each pixel, against adaptive and centre-only sampling.
  const SampleTracer disc = [](double x, double y) {
    return (x - 10) * (x - 10) + (y - 6) * (y - 6) < 25.0 ? Color(1.0) : Color(0.0);
  };
  Image reference(20, 12), centre(20, 12), adaptiveImage(20, 12);
  AntialiasingSettings grid;
  grid.method = AntialiasingMethod::grid;
  grid.samplesPerAxis = 32;
  makeAntialiaser(grid)->renderTile(Tile{0, 0, 20, 12}, disc, reference);
  makeAntialiaser(AntialiasingSettings{})->renderTile(Tile{0, 0, 20, 12}, disc, centre);
  makeAntialiaser(adaptive(0.05, 8))->renderTile(Tile{0, 0, 20, 12}, disc, adaptiveImage);
  auto rmse = [&](const Image& image) {
    double sum = 0;
    for (size_t i = 0; i < image.pixels.size(); ++i) {
      const double d = image.pixels[i].r - reference.pixels[i].r;
      sum += d * d;
    }
    return std::sqrt(sum / static_cast<double>(image.pixels.size()));
  };
  EXPECT_LT(rmse(adaptiveImage), 0.5 * rmse(centre));
}

}  // namespace
}  // namespace hillray
