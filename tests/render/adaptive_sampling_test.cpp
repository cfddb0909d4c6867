// hillray's own adaptive antialiasing: samples only where the image is not flat, cells only as
// deep as their possible error asks, thin features followed from pixel to pixel, and error
// falling as the threshold falls.
#include "render/antialiasing.hpp"
#include "render/antialiasing/adaptive.hpp"
#include "render/antialiasing/pov_method2.hpp"
#include "image/image_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

namespace hillray {
namespace {

// Counts, per pixel, the samples strictly inside it (on no pixel border).
struct InteriorSampleCounter {
  std::map<std::pair<int, int>, int> perPixel;
  int total = 0;
  SampleTracer wrap(SampleTracer inner) {
    return [this, inner](double x, double y) {
      ++total;
      if (x != std::floor(x) && y != std::floor(y)) ++perPixel[{int(std::floor(x)), int(std::floor(y))}];
      return inner(x, y);
    };
  }
};

// The mean of `scene` over each pixel, by a 64 x 64 midpoint rule (the reference).
Image converged(const SampleTracer& scene, int width, int height) {
  Image image(width, height);
  constexpr int n = 64;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      Color sum(0.0);
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) sum += scene(x + (i + 0.5) / n, y + (j + 0.5) / n);
      }
      image.at(x, y) = sum / double(n * n);
    }
  }
  return image;
}

// In 8-bit steps over R, G and B, as `hillray accuracy` measures (the scenes here lie in [0, 1]).
double rmse(const Image& image, const Image& reference) { return measureError(image, reference).all.rmse; }

Image render(const Antialiaser& method, const SampleTracer& scene, int width, int height) {
  Image image(width, height);
  method.renderTile(Tile{0, 0, width, height}, scene, image);
  return image;
}

TEST(AdaptiveSamplingTest, ExtraSamplesGoOnlyToPixelsTheEdgeCrosses) {
  // A vertical edge at x = 10.3: white left of it, black right of it.
  const SampleTracer edge = [](double x, double) { return x < 10.3 ? Color(1.0) : Color(0.0); };
  InteriorSampleCounter counter;
  const Image image = render(AdaptiveSampling(0.1), counter.wrap(edge), 20, 6);
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 20; ++x) {
      if (x == 10) {
        EXPECT_GT((counter.perPixel[{x, y}]), 0) << x << "," << y;
      } else {
        EXPECT_EQ((counter.perPixel[{x, y}]), 0) << x << "," << y;
      }
    }
  }
  // Flat pixels cost their corners alone: 21 x 7 of them, plus the edge column's refinement.
  EXPECT_LT(counter.total, 21 * 7 + 6 * 40);
  // Full contrast at threshold 0.1 refines down to cells of 1/8 pixel: the leaf the edge
  // crosses, [10.25, 10.375], is half white, so the estimate is 0.25 + 0.125 / 2.
  EXPECT_DOUBLE_EQ(image.at(10, 3).r, 0.3125);
  EXPECT_EQ(image.at(2, 3), Color(1.0));
  EXPECT_EQ(image.at(17, 3), Color(0.0));
}

TEST(AdaptiveSamplingTest, FaintStepsStopAtTheFirstSplit) {
  // A step of 0.15 (above the threshold 0.1, below the 0.2 a quarter-pixel cell needs at
  // tolerance 0.05) against a full-contrast one: the faint pixel gets its centre and four edge
  // midpoints only (its centre the one interior sample); the full one goes deeper.
  const SampleTracer steps = [](double x, double y) {
    if (y < 3) return x < 5.3 ? Color(0.5) : Color(0.65);
    return x < 5.3 ? Color(1.0) : Color(0.0);
  };
  InteriorSampleCounter counter;
  render(AdaptiveSampling(0.1), counter.wrap(steps), 10, 6);
  EXPECT_EQ((counter.perPixel[{5, 1}]), 1);
  EXPECT_GT((counter.perPixel[{5, 4}]), 8);
}

// Renders `line` (white on black) with adaptive at `threshold` and with POV-Ray's method 2,
// against its converged mean: every pixel it covers partly (by 1 to 99 %) must have been
// refined, and the error must be well below method 2's.
void expectLineFollowed(const SampleTracer& line, double threshold) {
  constexpr int width = 24, height = 10;
  const Image reference = converged(line, width, height);
  InteriorSampleCounter counter;
  const Image adaptive = render(AdaptiveSampling(threshold), counter.wrap(line), width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (reference.at(x, y).r > 0.01 && reference.at(x, y).r < 0.99) {
        EXPECT_GT((counter.perPixel[{x, y}]), 0) << x << "," << y << " at threshold " << threshold;
      }
    }
  }
  const Image pov2 = render(PovMethod2(0.1, 4), line, width, height);
  EXPECT_LT(rmse(adaptive, reference), 0.25 * rmse(pov2, reference)) << threshold;
}

TEST(AdaptiveSamplingTest, FollowsAThinLineBetweenCorners) {
  // A line 0.16 pixels high, y = 2.5 + x / 4: it passes through a pixel corner only every
  // fourth column (x = 2, 6, 10, ...), and between all four corners of the pixels in between.
  expectLineFollowed([](double x, double y) {
    return std::abs(y - (2.5 + 0.25 * x)) < 0.08 ? Color(1.0) : Color(0.0);
  }, 0.1);
}

TEST(AdaptiveSamplingTest, FollowsAThinLineThatMissesEveryCorner) {
  // A line at a slope of 0.13 that no pixel corner lies on, running out of a white block
  // (x < 2.3) whose edge is refined: it is found there and followed through the points each
  // refinement traces on the edges it shares with the next cells and pixels. Followed as long as
  // it is wider than the finest cells the threshold allows: 1/8 pixel at 0.1, 1/16 at 0.01.
  for (const auto& [threshold, halfWidth] : {std::pair{0.1, 0.08}, std::pair{0.01, 0.04}}) {
    expectLineFollowed([halfWidth = halfWidth](double x, double y) {
      return x < 2.3 || std::abs(y - (3.37 + 0.13 * x)) < halfWidth ? Color(1.0) : Color(0.0);
    }, threshold);
  }
}

TEST(AdaptiveSamplingTest, ErrorFallsAsTheThresholdFalls) {
  // A disc with a soft radial gradient: the exact mean of each pixel, against adaptive at
  // falling thresholds and centre-only sampling.
  const SampleTracer disc = [](double x, double y) {
    const double r2 = (x - 10) * (x - 10) + (y - 6.3) * (y - 6.3);
    return r2 < 25.0 ? Color(1.0 - r2 / 50.0, 0.4, 0.2) : Color(0.05, 0.1, 0.3);
  };
  const Image reference = converged(disc, 20, 12);
  const double centreError = rmse(render(CentreSampling(), disc, 20, 12), reference);
  double previousError = centreError;
  int previousSamples = 20 * 12;
  for (double threshold : {0.3, 0.1, 0.03, 0.01}) {
    InteriorSampleCounter counter;
    const double error = rmse(render(AdaptiveSampling(threshold), counter.wrap(disc), 20, 12), reference);
    EXPECT_LT(error, previousError) << threshold;
    EXPECT_GT(counter.total, previousSamples) << threshold;
    previousError = error;
    previousSamples = counter.total;
  }
  EXPECT_LT(previousError, 0.1 * centreError);
}

TEST(AdaptiveSamplingTest, TileOrderAndStorageReuseDoNotChangeTheImage) {
  // The same tiles in two orders: tile storage is pooled and reused from tile to tile, and
  // nothing of one tile may leak into the next.
  const SampleTracer disc = [](double x, double y) {
    return (x - 9.7) * (x - 9.7) + (y - 5.2) * (y - 5.2) < 16.0 ? Color(0.9, 0.5, 0.1) : Color(0.1);
  };
  const AdaptiveSampling method(0.05);
  const Tile tiles[] = {{0, 0, 10, 6}, {10, 0, 20, 6}, {0, 6, 10, 12}, {10, 6, 20, 12}};
  Image forward(20, 12), backward(20, 12);
  for (const Tile& tile : tiles) method.renderTile(tile, disc, forward);
  for (int i = 3; i >= 0; --i) method.renderTile(tiles[i], disc, backward);
  EXPECT_EQ(forward.pixels, backward.pixels);
}

TEST(AdaptiveSamplingTest, RejectsThresholdsOutsideZeroToOne) {
  EXPECT_THROW(AdaptiveSampling(0.0), std::invalid_argument);
  EXPECT_THROW(AdaptiveSampling(1.5), std::invalid_argument);  // nothing could ever be refined
  EXPECT_NO_THROW(AdaptiveSampling(1.0));
}

TEST(AdaptiveSamplingTest, UnsetThresholdMeansItsOwnDefault) {
  // 0.05 for adaptive, not POV-Ray's 0.3: the settings leave the threshold to the method.
  const SampleTracer disc = [](double x, double y) {
    return (x - 6.2) * (x - 6.2) + (y - 4.1) * (y - 4.1) < 9.0 ? Color(0.6, 0.5, 0.4) : Color(0.5);
  };
  AntialiasingSettings settings;
  settings.method = AntialiasingMethod::adaptive;
  const Image byDefault = render(*makeAntialiaser(settings), disc, 12, 8);
  EXPECT_EQ(byDefault.pixels, render(AdaptiveSampling(0.05), disc, 12, 8).pixels);
  EXPECT_NE(byDefault.pixels, render(AdaptiveSampling(0.3), disc, 12, 8).pixels);
  EXPECT_DOUBLE_EQ(defaultThreshold(AntialiasingMethod::pov2), 0.3);
}

}  // namespace
}  // namespace hillray
