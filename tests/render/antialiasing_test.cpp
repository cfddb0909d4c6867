// The antialiasing family on synthetic images (a tracer that is a function of image position,
// no scene): the method table, which positions each method samples, how many, and how close it
// gets to the exact pixel coverage of a straight edge. POV-Ray's own renders are compared in
// tests/povray/povray_antialiasing_test.cpp.
#include "render/antialiasing/antialiasing.hpp"
#include "render/antialiasing/pov_method1.hpp"
#include "render/antialiasing/pov_method2.hpp"
#include "render/antialiasing/reconstruction_filter.hpp"
#include "render/antialiasing/sample_patterns.hpp"
#include "render/antialiasing/supersampling.hpp"
#include "render/renderer.hpp"
#include "render/sample_hash.hpp"
#include "render/shapes/cube.hpp"
#include "render/shapes/sphere.hpp"
#include "tests/render/render_test_support.hpp"

#include <gtest/gtest.h>

#include <span>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

namespace hillray {
namespace {

using testing_support::object;

constexpr int kSize = 32;  // one tile, one POV-Ray block

// Counts the samples that land in each pixel.
struct SampleCounter {
  std::map<std::pair<int, int>, int> perPixel;
  std::map<std::pair<int, int>, int> interior;  // samples on no pixel border
  int total = 0;
  SampleTracer wrap(SampleTracer inner) {
    return [this, inner](double x, double y) {
      ++perPixel[{int(std::floor(x)), int(std::floor(y))}];
      if (x != std::floor(x) && y != std::floor(y)) ++interior[{int(std::floor(x)), int(std::floor(y))}];
      ++total;
      return inner(x, y);
    };
  }
};

// White left of the vertical line x = edge, black right of it.
SampleTracer verticalEdge(double edge) {
  return [edge](double x, double) { return Color(x < edge ? 1.0 : 0.0); };
}

// White below the line y = slope * x + offset (in image coordinates, y down).
SampleTracer slantedEdge(double slope, double offset) {
  return [=](double x, double y) { return Color(y > slope * x + offset ? 1.0 : 0.0); };
}

// The exact fraction of each pixel of the tile that slantedEdge covers.
std::vector<double> exactCoverage(double slope, double offset, int size) {
  std::vector<double> coverage(size * size);
  constexpr int steps = 4096;  // midpoint rule on a piecewise linear integrand
  for (int j = 0; j < size; ++j) {
    for (int i = 0; i < size; ++i) {
      double sum = 0.0;
      for (int k = 0; k < steps; ++k) {
        const double x = i + (k + 0.5) / steps;
        sum += std::clamp(j + 1.0 - (slope * x + offset), 0.0, 1.0);
      }
      coverage[j * size + i] = sum / steps;
    }
  }
  return coverage;
}

double rmse(const Image& image, const std::vector<double>& reference) {
  double sum = 0.0;
  for (size_t i = 0; i < reference.size(); ++i) {
    const double d = image.pixels[i].r - reference[i];
    sum += d * d;
  }
  return std::sqrt(sum / reference.size());
}

Image renderTileWith(const Antialiaser& method, const SampleTracer& trace, int size = kSize) {
  Image image(size, size);
  method.renderTile(Tile{0, 0, size, size}, trace, image);
  return image;
}

TEST(AntialiasingTest, TheTableListsEveryMethodOnceByItsName) {
  ASSERT_EQ(antialiasingMethods().size(), size_t(AntialiasingMethod::count));
  for (size_t i = 0; i < size_t(AntialiasingMethod::count); ++i) {
    const auto method = static_cast<AntialiasingMethod>(i);
    const AntialiasingMethodInfo& row = antialiasingMethod(method);
    EXPECT_EQ(row.method, method);
    EXPECT_EQ(parseAntialiasingMethod(row.name), method) << row.name;
    EXPECT_EQ(&antialiasingMethods()[i], &row);
  }
  EXPECT_EQ(parseAntialiasingMethod("pov2"), AntialiasingMethod::pov2);
  EXPECT_THROW(antialiasingMethod(AntialiasingMethod::count), std::invalid_argument);
  try {
    parseAntialiasingMethod("stochastic");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("none, grid, jitter, random, pov1, pov2, adaptive)"),
              std::string::npos)
        << error.what();
  }
}

TEST(AntialiasingTest, NominalSamplesPerPixelComeFromEachMethodsRow) {
  AntialiasingSettings settings;
  settings.samplesPerAxis = 3;
  settings.depth = 3;
  const std::pair<AntialiasingMethod, int> expected[] = {
      {AntialiasingMethod::none, 1},   {AntialiasingMethod::grid, 9},  {AntialiasingMethod::jitter, 9},
      {AntialiasingMethod::random, 3}, {AntialiasingMethod::pov1, 10}, {AntialiasingMethod::pov2, 25},
      {AntialiasingMethod::adaptive, 17 * 17}};
  for (const auto& [method, samples] : expected) {
    settings.method = method;
    EXPECT_EQ(nominalSamplesPerPixel(settings), samples) << antialiasingMethod(method).name;
  }
}

// A smooth, not linear, shading with a hard edge across it: every option a method takes changes
// its image here.
Color shadedEdge(double x, double y) {
  const double s = std::sin(0.9 * x) * std::cos(0.8 * y);
  return Color((y > 0.37 * x + 4.1 ? 0.6 : 0.1) + 0.3 * s * s);
}

// Sets `option` to the first or the second of two values that differ.
void setOption(AntialiasingSettings& settings, AntialiasingOption option, bool second) {
  switch (option) {
    case AntialiasingOption::samples:
      settings.samplesPerAxis = second ? 3 : 2;
      return;
    case AntialiasingOption::threshold:
      settings.threshold = second ? 0.5 : 0.002;
      return;
    case AntialiasingOption::depth:
      settings.depth = second ? 3 : 2;
      return;
    case AntialiasingOption::seed:
      settings.seed = second ? 2 : 1;
      return;
    case AntialiasingOption::filter:
      settings.filter = second ? parseReconstructionFilter("tent") : ReconstructionFilter{};
      return;
    case AntialiasingOption::count:
      break;
  }
  FAIL() << "no such option";
}

// The table's "which options apply" is what the command line will warn by: an option the table
// gives a method changes its image; one it does not leaves the image alone (the filter, which
// only the default box leaves alone, is refused).
TEST(AntialiasingTest, OptionsChangeTheImageExactlyWhereTheTableSaysTheyApply) {
  for (const AntialiasingMethodInfo& row : antialiasingMethods()) {
    for (size_t o = 0; o < size_t(AntialiasingOption::count); ++o) {
      const auto option = static_cast<AntialiasingOption>(o);
      SCOPED_TRACE(std::string(row.name) + " option " + std::to_string(o));
      AntialiasingSettings settings;
      settings.method = row.method;
      setOption(settings, option, false);
      const Image first = renderTileWith(*makeAntialiaser(settings), shadedEdge);
      setOption(settings, option, true);
      if (option == AntialiasingOption::filter && !row.uses(option)) {
        EXPECT_THROW(makeAntialiaser(settings), std::invalid_argument);
        continue;
      }
      const Image second = renderTileWith(*makeAntialiaser(settings), shadedEdge);
      if (row.uses(option)) {
        EXPECT_NE(first.pixels, second.pixels) << "applies but changes nothing";
      } else {
        EXPECT_EQ(first.pixels, second.pixels) << "does not apply but changes the image";
      }
    }
  }
}

TEST(AntialiasingTest, UnsetThresholdIsTheMethodsDefault) {
  EXPECT_DOUBLE_EQ(antialiasingMethod(AntialiasingMethod::pov1).defaultThreshold, 0.3);
  EXPECT_DOUBLE_EQ(antialiasingMethod(AntialiasingMethod::pov2).defaultThreshold, 0.3);
  EXPECT_DOUBLE_EQ(antialiasingMethod(AntialiasingMethod::adaptive).defaultThreshold, 0.05);
  AntialiasingSettings settings;
  settings.method = AntialiasingMethod::pov1;
  EXPECT_DOUBLE_EQ(thresholdOf(settings), 0.3);
  settings.threshold = 0.1;
  EXPECT_DOUBLE_EQ(thresholdOf(settings), 0.1);
}

// Forced (threshold 0): every pixel of the block is supersampled once, the reference row and
// column never; R = 3 adds 9 samples to the centre: (w + h) + w*h*(1 + 9) in all.
TEST(AntialiasingTest, PovMethod1ForcedSupersamplesEveryBlockPixelOnce) {
  SampleCounter counter;
  const Tile tile{0, 0, 7, 5};
  Image image(7, 5);
  PovMethod1(0.0, 3).renderTile(tile, counter.wrap(verticalEdge(3.3)), image);
  EXPECT_EQ(counter.total, (7 + 5) + 7 * 5 * 10);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) EXPECT_EQ((counter.perPixel[{x, y}]), 10) << x << "," << y;
  }
  EXPECT_EQ((counter.perPixel[{-1, 2}]), 1);
  EXPECT_EQ((counter.perPixel[{3, -1}]), 1);
  // The edge pixel: centre (3.5) black, grid x offsets {-1/3, 0, 1/3} -> one column of three
  // white; the centre counts twice: 3 / 10.
  EXPECT_NEAR(image.at(3, 2).r, 0.3, 1e-7);  // summed in float, as POV-Ray does
  EXPECT_DOUBLE_EQ(image.at(2, 2).r, 1.0);
}

// Adaptive: the samples go only to the pixels either side of the edge, and to the one right of
// those, which differs from its left neighbour's supersampled value (0.3) as POV-Ray compares.
TEST(AntialiasingTest, PovMethod1SupersamplesOnlyEdgePixels) {
  SampleCounter counter;
  const Image image = renderTileWith(PovMethod1(0.3, 3), counter.wrap(verticalEdge(10.3)));
  int supersampled = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const int samples = counter.perPixel[{x, y}];
      if (x >= 9 && x <= 11) {
        EXPECT_EQ(samples, 10) << x << "," << y;
      } else {
        EXPECT_EQ(samples, 1) << x << "," << y;
      }
      supersampled += samples > 1;
    }
  }
  EXPECT_EQ(supersampled, 3 * kSize);
  EXPECT_DOUBLE_EQ(image.at(9, 0).r, 1.0);  // all 10 samples left of 10.3
  EXPECT_NEAR(image.at(10, 0).r, 0.3, 1e-7);  // one grid column (x = 10.17) of three white
  EXPECT_DOUBLE_EQ(image.at(11, 0).r, 0.0);
}

// Forced R = 3: corners shared within the block plus 21 per pixel (edge midpoints re-traced
// per pixel), and the weights are a tent over the 5 x 5 grid.
TEST(AntialiasingTest, PovMethod2ForcedTracesTwentyOneSamplesPerPixel) {
  SampleCounter counter;
  Image image(6, 4);
  PovMethod2(0.0, 3).renderTile(Tile{0, 0, 6, 4}, counter.wrap(verticalEdge(2.3)), image);
  EXPECT_EQ(counter.total, 7 * 5 + 6 * 4 * 21);
  // Pixel 2: grid columns x = 2, 2.25 white, 2.5, 2.75, 3 black; column weights (tent)
  // 1/8, 2/8, 2/8, 2/8, 1/8 -> 3/8.
  EXPECT_NEAR(image.at(2, 1).r, 3.0 / 8.0, 1e-12);
}

TEST(AntialiasingTest, PovMethod2UnsubdividedPixelIsTheMeanOfItsCorners) {
  SampleCounter counter;
  // R = 1: never subdivides, a 4-corner box filter.
  Image image(4, 4);
  PovMethod2(0.0, 1).renderTile(Tile{0, 0, 4, 4}, counter.wrap(verticalEdge(2.5)), image);
  EXPECT_EQ(counter.total, 5 * 5);
  EXPECT_DOUBLE_EQ(image.at(2, 0).r, 0.5);  // corners x = 2 white, x = 3 black
  EXPECT_DOUBLE_EQ(image.at(1, 0).r, 1.0);
}

TEST(AntialiasingTest, PovMethod2SubdividesOnlyEdgePixels) {
  SampleCounter counter;
  renderTileWith(PovMethod2(0.3, 3), counter.wrap(verticalEdge(10.3)));
  int subdivided = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      // Corners and edge midpoints lie on pixel borders; only a subdivided pixel gets
      // samples inside it (its centre and, a level down, its quadrants' centres).
      const int samples = counter.interior[{x, y}];
      if (x == 10) {
        EXPECT_EQ(samples, 6) << x << "," << y;  // centre, 3 + 2 in the left quadrants
      } else {
        EXPECT_EQ(samples, 0) << x << "," << y;
      }
      subdivided += samples > 0;
    }
  }
  EXPECT_EQ(subdivided, kSize);
}

TEST(AntialiasingTest, SampleHashIsAPureFunctionOfItsInputs) {
  EXPECT_EQ(sampleHash(1, 2, 3, 4, 0), sampleHash(1, 2, 3, 4, 0));
  EXPECT_NE(sampleHash(1, 2, 3, 4, 0), sampleHash(2, 2, 3, 4, 0));
  EXPECT_NE(sampleHash(1, 2, 3, 4, 0), sampleHash(1, 3, 2, 4, 0));
  EXPECT_NE(sampleHash(1, 2, 3, 4, 0), sampleHash(1, 2, 3, 4, 1));
  double sum = 0.0;
  for (int i = 0; i < 10000; ++i) {
    const double u = sampleUniform(7, i, -i, 0, 0);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 10000, 0.5, 0.01);
}

TEST(AntialiasingTest, JitterPutsOneSampleInEachStratum) {
  std::vector<SamplePoint> points;
  jitterSamples(4, 99, 3, 5, points);
  ASSERT_EQ(points.size(), 16u);
  std::vector<int> strata(16, 0);
  for (const auto& [x, y] : points) {
    ASSERT_EQ(int(std::floor(x)), 3);
    ASSERT_EQ(int(std::floor(y)), 5);
    ++strata[int((y - 5) * 4) * 4 + int((x - 3) * 4)];
  }
  for (int count : strata) EXPECT_EQ(count, 1);
}

TEST(AntialiasingTest, GridSamplesAreTheCentresOfAnNByNGrid) {
  std::vector<SamplePoint> points;
  gridSamples(2, 77, 4, 1, points);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[0].x, 4.25);
  EXPECT_EQ(points[0].y, 1.25);
  EXPECT_EQ(points[1].x, 4.75);
  EXPECT_EQ(points[3].y, 1.75);
  randomSamples(5, 1, 0, 0, points);
  EXPECT_EQ(points.size(), 5u);  // n in all, not n x n
}

// The patterns are pure functions of (samples, seed, pixel): whichever tile, thread or
// neighbour asks, in whatever order, a pixel gets the same samples; they move with the seed.
TEST(AntialiasingTest, SamplePatternsArePureFunctionsOfThePixel) {
  for (const SamplePlacement place : {gridSamples, jitterSamples, randomSamples}) {
    std::vector<SamplePoint> first, other, again;
    place(3, 11, 7, 2, first);
    place(3, 11, 8, 2, other);
    place(3, 12, 7, 2, other);
    place(3, 11, 7, 2, again);
    ASSERT_EQ(first.size(), again.size());
    for (size_t i = 0; i < first.size(); ++i) {
      EXPECT_EQ(first[i].x, again[i].x);
      EXPECT_EQ(first[i].y, again[i].y);
      EXPECT_GE(first[i].x, 7.0);
      EXPECT_LT(first[i].x, 8.0);
      EXPECT_GE(first[i].y, 2.0);
      EXPECT_LT(first[i].y, 3.0);
    }
  }
  std::vector<SamplePoint> a, b;
  jitterSamples(2, 1, 0, 0, a);
  jitterSamples(2, 2, 0, 0, b);
  EXPECT_NE(a[0].x, b[0].x);
}

// Box averaging traces exactly the pattern's samples, pixel by pixel, and averages them.
TEST(AntialiasingTest, BoxAveragingTracesThePatternsSamples) {
  std::vector<std::pair<double, double>> traced;
  const SampleTracer record = [&](double x, double y) {
    traced.emplace_back(x, y);
    return Color(x - std::floor(x));
  };
  const SamplePattern pattern{randomSamples, 4, 21};
  Image image(2, 1);
  BoxAveraging(pattern).renderTile(Tile{0, 0, 2, 1}, record, image);
  std::vector<SamplePoint> expected, second;
  pattern.pixel(0, 0, expected);
  pattern.pixel(1, 0, second);
  expected.insert(expected.end(), second.begin(), second.end());
  ASSERT_EQ(traced.size(), expected.size());
  double mean = 0.0;
  for (size_t i = 0; i < traced.size(); ++i) {
    EXPECT_EQ(traced[i].first, expected[i].x);
    EXPECT_EQ(traced[i].second, expected[i].y);
    if (i >= 4) mean += (expected[i].x - 1.0) / 4;
  }
  EXPECT_DOUBLE_EQ(image.at(1, 0).r, mean);
}

// Jitter and random: the error against the exact coverage of an edge falls as samples rise,
// and jitter beats the regular grid at equal sample counts.
TEST(AntialiasingTest, StochasticErrorFallsWithSamples) {
  const double slope = 0.37, offset = 4.1;
  const std::vector<double> exact = exactCoverage(slope, offset, kSize);
  const SampleTracer edge = slantedEdge(slope, offset);
  double previousJitter = 1.0, previousRandom = 1.0;
  for (int n : {2, 4, 8}) {
    const double jitter = rmse(renderTileWith(BoxAveraging({jitterSamples, n, 5}), edge), exact);
    const double random = rmse(renderTileWith(BoxAveraging({randomSamples, n * n, 5}), edge), exact);
    EXPECT_LT(jitter, previousJitter) << n;
    EXPECT_LT(random, previousRandom) << n;
    EXPECT_LT(jitter, random) << n;  // stratification helps
    previousJitter = jitter;
    previousRandom = random;
  }
}

TEST(AntialiasingTest, JitterBeatsGridOnANearlyHorizontalEdge) {
  // A nearly axis-aligned edge is the regular grid's worst case: whole rows of samples switch
  // together, so its error is a staircase; jitter turns it into noise of smaller RMS. (At
  // 2 x 2 the two tie in expectation: each row's error is uniform in +-1/4 either way.)
  const double slope = 0.03, offset = 15.2;
  const std::vector<double> exact = exactCoverage(slope, offset, kSize);
  const SampleTracer edge = slantedEdge(slope, offset);
  for (int n : {4, 8}) {
    const double grid = rmse(renderTileWith(BoxAveraging({gridSamples, n, 0}), edge), exact);
    double jitter = 0.0;
    for (std::uint64_t seed = 0; seed < 4; ++seed) {
      jitter += rmse(renderTileWith(BoxAveraging({jitterSamples, n, seed}), edge), exact) / 4;
    }
    EXPECT_LT(jitter, grid) << n << " x " << n << ": jitter " << jitter << ", grid " << grid;
    RecordProperty("grid_rmse_" + std::to_string(n), std::to_string(grid));
    RecordProperty("jitter_rmse_" + std::to_string(n), std::to_string(jitter));
  }
}

// A scene with edges, for the whole-renderer checks.
Scene edgeScene() {
  Scene scene;
  scene.settings.background = Color(0.1, 0.1, 0.2);
  scene.settings.globalAmbient = Color(1.0);
  Material red;
  red.ambient = Color(0.8, 0.1, 0.1);
  red.diffuse = Color(0.0);
  Material white;
  white.ambient = Color(0.9);
  white.diffuse = Color(0.0);
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform::scale({1.3, 1.3, 1.3}), red));
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate({1.5, 0.4, -1}) * Transform::scale({0.7, 0.7, 0.7}),
                                 white));
  scene.camera = CameraSpec{{0, 0, 8}, {0, 0, 0}, {0.2, 1, 0}, 40};
  return scene;
}

Image renderEdgeScene(AntialiasingMethod method, int samples, std::uint64_t seed, int threads) {
  RenderSettings settings;
  settings.width = 70;  // three tiles across, so tiles run on different threads
  settings.height = 40;
  settings.threads = threads;
  settings.antialiasing.method = method;
  settings.antialiasing.samplesPerAxis = samples;
  settings.antialiasing.seed = seed;
  return renderScene(edgeScene(), settings);
}

TEST(AntialiasingTest, StochasticImagesDoNotDependOnThreadsButOnTheSeed) {
  for (AntialiasingMethod method : {AntialiasingMethod::jitter, AntialiasingMethod::random}) {
    const Image one = renderEdgeScene(method, 3, 11, 1);
    const Image three = renderEdgeScene(method, 3, 11, 3);
    EXPECT_EQ(one.pixels, three.pixels);
    const Image otherSeed = renderEdgeScene(method, 3, 12, 3);
    EXPECT_NE(one.pixels, otherSeed.pixels);
  }
}

TEST(AntialiasingTest, AdaptiveImageDoesNotDependOnThreads) {
  // Its tile storage is pooled and reused from tile to tile and thread to thread: nothing may
  // leak between tiles.
  const Image one = renderEdgeScene(AntialiasingMethod::adaptive, 3, 0, 1);
  const Image three = renderEdgeScene(AntialiasingMethod::adaptive, 3, 0, 3);
  EXPECT_EQ(one.pixels, three.pixels);
  EXPECT_NE(one.pixels, renderEdgeScene(AntialiasingMethod::none, 1, 0, 1).pixels);
}

TEST(AntialiasingTest, StochasticSceneErrorFallsTowardsAConvergedReference) {
  const Image reference = renderEdgeScene(AntialiasingMethod::grid, 16, 0, 0);
  auto error = [&](const Image& image) {
    double sum = 0.0;
    for (size_t i = 0; i < image.pixels.size(); ++i) {
      const Color d = image.pixels[i] - reference.pixels[i];
      sum += glm::dot(d, d);
    }
    return std::sqrt(sum / (3.0 * image.pixels.size()));
  };
  const double jitter2 = error(renderEdgeScene(AntialiasingMethod::jitter, 2, 1, 0));
  const double jitter6 = error(renderEdgeScene(AntialiasingMethod::jitter, 6, 1, 0));
  const double random4 = error(renderEdgeScene(AntialiasingMethod::random, 4, 1, 0));
  const double random36 = error(renderEdgeScene(AntialiasingMethod::random, 36, 1, 0));
  EXPECT_LT(jitter6, jitter2);
  EXPECT_LT(random36, random4);
  EXPECT_LT(jitter6, random36);
}

TEST(AntialiasingFilterTest, ParsesNamesAndRadii) {
  EXPECT_EQ(parseReconstructionFilter("box").radius, 0.5);
  EXPECT_EQ(parseReconstructionFilter("tent").radius, 1.0);
  EXPECT_EQ(parseReconstructionFilter("gaussian").radius, 1.5);
  EXPECT_EQ(parseReconstructionFilter("mitchell").radius, 2.0);
  const ReconstructionFilter custom = parseReconstructionFilter("mitchell:1.25");
  EXPECT_EQ(custom.kind, FilterKind::mitchell);
  EXPECT_EQ(custom.radius, 1.25);
  for (const char* bad : {"cubic", "tent:", "tent:0", "tent:-1", "tent:1x", "box:99"}) {
    EXPECT_THROW(parseReconstructionFilter(bad), std::invalid_argument) << bad;
  }
  AntialiasingSettings settings;
  settings.method = AntialiasingMethod::pov1;
  settings.filter = parseReconstructionFilter("tent");
  try {
    makeAntialiaser(settings);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "a reconstruction filter needs --aa grid, jitter or random");
  }
}

TEST(AntialiasingFilterTest, FilterTextReadsBackAsTheSameFilter) {
  EXPECT_EQ(filterText(ReconstructionFilter{}), "box");
  EXPECT_EQ(filterText(defaultFilter(FilterKind::gaussian)), "gaussian");
  EXPECT_EQ(filterText({FilterKind::mitchell, 1.25}), "mitchell:1.25");
  for (const char* text : {"box", "tent:0.1", "gaussian:3", "mitchell:16", "tent:0.3333333333333333"}) {
    const ReconstructionFilter filter = parseReconstructionFilter(text);
    EXPECT_EQ(parseReconstructionFilter(filterText(filter)), filter) << text;
  }
  ASSERT_EQ(filterKinds().size(), size_t(FilterKind::count));
  for (const FilterKindInfo& kind : filterKinds()) {
    EXPECT_EQ(parseReconstructionFilter(std::string(kind.name)), defaultFilter(kind.kind));
  }
}

TEST(AntialiasingFilterTest, WeightsAreNormalisedAndVanishAtTheRadius) {
  for (const char* name : {"tent", "gaussian", "mitchell"}) {
    const ReconstructionFilter filter = parseReconstructionFilter(name);
    EXPECT_GT(filter.weight(0, 0), 0.0) << name;
    EXPECT_NEAR(filter.weight(filter.radius, 0), 0.0, 1e-12) << name;
    EXPECT_EQ(filter.weight(filter.radius * 1.01, 0), 0.0) << name;
  }
}

// box:0.5 through the filtering path gives the unfiltered methods' images.
TEST(AntialiasingFilterTest, PixelBoxReproducesTheUnfilteredMethods) {
  const SampleTracer edge = slantedEdge(0.37, 4.1);
  const ReconstructionFilter box = parseReconstructionFilter("box");
  for (AntialiasingMethod method : {AntialiasingMethod::grid, AntialiasingMethod::jitter,
                                    AntialiasingMethod::random}) {
    AntialiasingSettings settings;
    settings.method = method;
    settings.samplesPerAxis = 3;
    settings.seed = 4;
    const SamplePlacement place = method == AntialiasingMethod::grid     ? gridSamples
                                  : method == AntialiasingMethod::jitter ? jitterSamples
                                                                         : randomSamples;
    const Image filtered = renderTileWith(FilteredReconstruction({place, 3, 4}, box), edge);
    const Image plain = renderTileWith(*makeAntialiaser(settings), edge);
    for (size_t i = 0; i < plain.pixels.size(); ++i) {
      ASSERT_NEAR(filtered.pixels[i].r, plain.pixels[i].r, 1e-12) << i;
    }
  }
}

// Wide filters reach into neighbouring tiles: rendering tile by tile gives the image that
// one tile covering everything gives, and a constant stays constant up to the image border.
// Every method renders the same pixels whether it hands its samples over in batches or one
// at a time; none, grid, jitter, random (box or filtered) and pov1 do use batches and trace
// each sample once, as they would alone.
TEST(AntialiasingTest, BatchedTilesAreTheOneAtATimeTiles) {
  const SampleTracer edge = slantedEdge(0.37, 4.1);
  for (const AntialiasingMethodInfo& row : antialiasingMethods()) {
    for (const char* filter : {"box", "tent", "mitchell:2"}) {
      AntialiasingSettings settings;
      settings.method = row.method;
      if (std::string(filter) != "box") {
        if (!row.uses(AntialiasingOption::filter)) continue;
        settings.filter = parseReconstructionFilter(filter);
      }
      SCOPED_TRACE(std::string(row.name) + " " + filter);
      const auto method = makeAntialiaser(settings);
      int alone = 0, batched = 0, batches = 0;
      const SampleTracer counted = [&](double x, double y) { ++alone; return edge(x, y); };
      const SampleBatchTracer inBatches = [&](std::span<const SamplePosition> positions,
                                              std::span<Color> colours) {
        ASSERT_EQ(positions.size(), colours.size());
        ++batches;
        for (std::size_t i = 0; i < positions.size(); ++i) {
          ++batched;
          colours[i] = edge(positions[i].x, positions[i].y);
        }
      };
      for (const Tile& tile : {Tile{0, 0, 32, 32}, Tile{32, 0, 45, 7}}) {
        Image one(45, 32), many(45, 32);
        alone = batched = batches = 0;
        method->renderTile(tile, counted, one);
        const int single = alone;
        alone = 0;
        method->renderTileInBatches(tile, counted, inBatches, many);
        EXPECT_EQ(one.pixels, many.pixels);
        EXPECT_EQ(alone + batched, single);
        if (row.uses(AntialiasingOption::filter) || row.method == AntialiasingMethod::none ||
            row.method == AntialiasingMethod::pov1) {
          EXPECT_GT(batches, 0);
          EXPECT_EQ(alone, 0);
        }
      }
    }
  }
}

TEST(AntialiasingFilterTest, FilteredTilesJoinWithoutSeams) {
  const SampleTracer edge = slantedEdge(0.37, 4.1);
  for (const char* name : {"tent", "gaussian", "mitchell:3"}) {
    const FilteredReconstruction method({jitterSamples, 2, 9}, parseReconstructionFilter(name));
    Image whole(40, 24), tiled(40, 24);
    method.renderTile(Tile{0, 0, 40, 24}, edge, whole);
    for (const Tile& tile : {Tile{0, 0, 17, 10}, Tile{17, 0, 40, 10}, Tile{0, 10, 17, 24},
                             Tile{17, 10, 40, 24}}) {
      method.renderTile(tile, edge, tiled);
    }
    EXPECT_EQ(whole.pixels, tiled.pixels) << name;
    Image flat(9, 9);
    method.renderTile(Tile{0, 0, 9, 9}, [](double, double) { return Color(0.25, 0.5, 1.0); }, flat);
    for (const Color& c : flat.pixels) {
      ASSERT_NEAR(c.r, 0.25, 1e-12) << name;
      ASSERT_NEAR(c.b, 1.0, 1e-12) << name;
    }
  }
}

TEST(AntialiasingFilterTest, FilteredRenderDoesNotDependOnThreads) {
  RenderSettings settings;
  settings.width = 70;
  settings.height = 40;
  settings.antialiasing.method = AntialiasingMethod::random;
  settings.antialiasing.samplesPerAxis = 4;
  settings.antialiasing.filter = parseReconstructionFilter("gaussian");
  settings.threads = 1;
  const Image one = renderScene(edgeScene(), settings);
  settings.threads = 3;
  const Image three = renderScene(edgeScene(), settings);
  EXPECT_EQ(one.pixels, three.pixels);
  settings.antialiasing.filter = ReconstructionFilter{};
  EXPECT_NE(renderScene(edgeScene(), settings).pixels, one.pixels);
}

}  // namespace
}  // namespace hillray
