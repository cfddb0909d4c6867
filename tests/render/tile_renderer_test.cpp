// The renderer's tile sets: any set of tiles, in any order, in any number of calls, on any
// number of threads, gives each tile the pixels of a whole render; a stop is obeyed between
// tiles; each finished tile is reported once, on the calling thread.
#include "render/renderer.hpp"
#include "render/shapes/cube.hpp"
#include "render/shapes/sphere.hpp"

#include "tests/render/render_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <mutex>
#include <bit>
#include <cstdint>
#include <numeric>
#include <set>
#include <stdexcept>
#include <thread>

namespace hillray {
namespace {

using testing_support::object;

Scene testScene() {
  Scene scene;
  Material red;
  red.ambient = Color(0.2, 0.05, 0.05);
  red.diffuse = Color(0.7, 0.1, 0.1);
  red.specular = Color(0.4);
  red.specularExponent = 20;
  Material mirror = red;
  mirror.reflectivity = 0.5;
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform::translate({0.8, 0, 0}), red));
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate({-1.2, 0, 0}) * Transform::scale({0.7, 0.7, 0.7}), mirror));
  scene.lights.push_back(PointLight{{3, 4, 5}, Color(1.0)});
  scene.camera = CameraSpec{{0, 0.5, 5}, {0, 0, 0}, {0, 1, 0}, 40};
  return scene;
}

RenderSettings settingsFor(AntialiasingMethod method) {
  RenderSettings settings;
  settings.width = 75;  // 3 x 2 tiles, the last column and row cut
  settings.height = 40;
  settings.antialiasing.method = method;
  settings.antialiasing.samplesPerAxis = 2;
  settings.alpha = true;
  settings.threads = 2;
  return settings;
}

std::vector<int> allTiles(const TileRenderer& renderer) {
  std::vector<int> indices(renderer.tiles().size());
  std::iota(indices.begin(), indices.end(), 0);
  return indices;
}

bool tileEqual(const Image& a, const Image& b, const Tile& tile) {
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      const size_t i = static_cast<size_t>(y) * a.width + x;
      if (a.pixels[i] != b.pixels[i] || a.alpha[i] != b.alpha[i]) return false;
    }
  }
  return true;
}

TEST(TileRendererTest, FrameTilesCoverTheFrameOnceInRowOrder) {
  const std::vector<Tile> tiles = frameTiles(75, 40);
  ASSERT_EQ(tiles.size(), 6u);
  std::vector<int> covered(75 * 40, 0);
  for (const Tile& tile : tiles) {
    for (int y = tile.y0; y < tile.y1; ++y) {
      for (int x = tile.x0; x < tile.x1; ++x) ++covered[static_cast<size_t>(y) * 75 + x];
    }
  }
  EXPECT_TRUE(std::all_of(covered.begin(), covered.end(), [](int n) { return n == 1; }));
  EXPECT_EQ(tiles[1].x0, tileSize);
  EXPECT_EQ(tiles[2].x1, 75);
  EXPECT_EQ(tiles[3].y0, tileSize);
  EXPECT_EQ(tiles[5].y1, 40);
}

TEST(TileRendererTest, TilesMeetingARegionAreThoseSharingAPixel) {
  const std::vector<Tile> tiles = frameTiles(75, 40);
  EXPECT_EQ(tilesMeeting(tiles, Tile{0, 0, 75, 40}), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(tilesMeeting(tiles, Tile{31, 31, 33, 33}), (std::vector<int>{0, 1, 3, 4}));
  EXPECT_EQ(tilesMeeting(tiles, Tile{32, 0, 64, 32}), (std::vector<int>{1}));  // ends exclusive
  EXPECT_EQ(tilesMeeting(tiles, Tile{70, 39, 75, 40}), (std::vector<int>{5}));
}

class TileSetsTest : public ::testing::TestWithParam<AntialiasingMethod> {};

// pov1 and adaptive compare neighbours within a tile, filters reach across tile borders: a
// tile rendered alone must still be the tile of the whole render.
TEST_P(TileSetsTest, AnySplitOrderAndThreadCountGivesTheWholeRendersPixels) {
  const Scene scene = testScene();
  const RenderSettings settings = settingsFor(GetParam());
  const Image whole = renderScene(scene, settings);

  RenderSettings oneThread = settings;
  oneThread.threads = 1;
  TileRenderer renderer(scene, oneThread);
  Image pieces = renderer.blankImage();
  const std::vector<int> firstSet{5, 1, 3};
  const std::vector<int> secondSet{0, 4};
  renderer.renderTiles(firstSet, pieces);
  renderer.renderTiles(secondSet, pieces);
  renderer.renderTile(2, pieces);
  EXPECT_EQ(pieces.pixels, whole.pixels);
  EXPECT_EQ(pieces.alpha, whole.alpha);

  RenderSettings threeThreads = settings;
  threeThreads.threads = 3;
  TileRenderer another(scene, threeThreads);
  Image single = another.blankImage();
  const std::vector<int> justOne{4};
  another.renderTiles(justOne, single);
  EXPECT_TRUE(tileEqual(single, whole, another.tiles()[4]));
  EXPECT_EQ(single.at(0, 0), Color(0.0));  // tiles not asked for are left black
}

// What a sink hears, put back into a frame: each tile's window and alpha copied to where the
// window says the pixels are, and how often each tile came.
class FrameFromTiles final : public TileSink {
 public:
  FrameFromTiles(const TileRenderer& renderer, bool alpha)
      : renderer_(renderer), frame_(renderer.width(), renderer.height()), counts_(renderer.tiles().size(), 0) {
    if (alpha) frame_.alpha.assign(frame_.pixels.size(), -1.0);
    for (Color& pixel : frame_.pixels) pixel = Color(-1.0);  // never a rendered colour
  }

  void take(int index, const ImageWindow& colours, std::span<const double> alpha) override {
    const Tile& tile = renderer_.tiles()[static_cast<size_t>(index)];
    // The window is exactly the tile, in a frame of the render's size.
    EXPECT_EQ(colours.x0(), tile.x0);
    EXPECT_EQ(colours.y0(), tile.y0);
    EXPECT_EQ(colours.x1(), tile.x1);
    EXPECT_EQ(colours.y1(), tile.y1);
    EXPECT_EQ(colours.frameWidth(), renderer_.width());
    EXPECT_EQ(colours.frameHeight(), renderer_.height());
    const size_t pixels = static_cast<size_t>(tile.x1 - tile.x0) * (tile.y1 - tile.y0);
    EXPECT_EQ(alpha.size(), frame_.alpha.empty() ? 0u : pixels);
    const std::lock_guard lock(mutex_);
    ++counts_[static_cast<size_t>(index)];
    size_t next = 0;
    for (int y = colours.y0(); y < colours.y1(); ++y) {
      for (int x = colours.x0(); x < colours.x1(); ++x, ++next) {
        frame_.at(x, y) = colours.at(x, y);
        if (!alpha.empty() && next < alpha.size()) frame_.alpha[static_cast<size_t>(y) * frame_.width + x] = alpha[next];
      }
    }
  }

  const Image& frame() const { return frame_; }
  const std::vector<int>& counts() const { return counts_; }

 private:
  const TileRenderer& renderer_;
  Image frame_;
  std::vector<int> counts_;
  std::mutex mutex_;
};

// Tiles handed to a sink from the workers' own tile-sized buffers are, bit for bit, the tiles
// rendered into the frame, alpha included; every tile comes once, the partial ones of the last
// column and row too; on 1 and 3 threads, in two sets.
TEST_P(TileSetsTest, TilesHandedToASinkAreTheFramesTiles) {
  const Scene scene = testScene();
  for (const int threads : {1, 3}) {
    for (const bool alpha : {true, false}) {
      RenderSettings settings = settingsFor(GetParam());
      settings.width = 71;  // 3 x 3 tiles, the last column 7 wide, the last row 1 high
      settings.height = 65;
      settings.threads = threads;
      settings.alpha = alpha;
      const Image whole = renderScene(scene, settings);
      TileRenderer renderer(scene, settings);
      FrameFromTiles sink(renderer, alpha);
      const std::vector<int> firstSet{8, 0, 4, 2};
      const std::vector<int> secondSet{1, 3, 5, 6, 7};
      EXPECT_EQ(renderer.renderTiles(firstSet, sink).size(), firstSet.size());
      EXPECT_EQ(renderer.renderTiles(secondSet, sink).size(), secondSet.size());
      EXPECT_EQ(sink.counts(), std::vector<int>(renderer.tiles().size(), 1));
      EXPECT_TRUE(sink.frame().pixels == whole.pixels) << threads << " threads, alpha " << alpha;
      EXPECT_EQ(sink.frame().alpha, whole.alpha);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, TileSetsTest,
                         ::testing::Values(AntialiasingMethod::none, AntialiasingMethod::grid,
                                           AntialiasingMethod::jitter, AntialiasingMethod::pov1,
                                           AntialiasingMethod::pov2, AntialiasingMethod::adaptive),
                         [](const ::testing::TestParamInfo<AntialiasingMethod>& info) {
                           return std::string(antialiasingMethod(info.param).name);
                         });

// `none` traces a tile's camera rays in batches of 4x4 pixels (packets of 16 through the scene,
// the screen offset of a row's y divided out once); `grid` with one sample per pixel traces the
// same pixel centres a batch of one each, each ray alone: every pixel bit for bit the same.
TEST(TileRendererTest, CameraRaysInBatchesGiveTheOneAtATimePixels) {
  const Scene scene = testScene();
  for (const int width : {75, 64, 3}) {
    RenderSettings batched = settingsFor(AntialiasingMethod::none);
    batched.width = width;
    batched.height = 41;
    RenderSettings alone = batched;
    alone.antialiasing.method = AntialiasingMethod::grid;
    alone.antialiasing.samplesPerAxis = 1;
    const Image a = renderScene(scene, batched);
    const Image b = renderScene(scene, alone);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    int lit = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(std::bit_cast<std::uint64_t>(a.pixels[i][c]), std::bit_cast<std::uint64_t>(b.pixels[i][c]))
            << "pixel " << i << " of " << width << " wide";
      lit += a.alpha[i] != 0.0;
    }
    EXPECT_GT(lit, 0);
    EXPECT_EQ(a.alpha, b.alpha);
  }
}

TEST(TileRendererTest, WideFilterTilesMatchTheWholeRender) {
  const Scene scene = testScene();
  RenderSettings settings = settingsFor(AntialiasingMethod::jitter);
  settings.antialiasing.filter = parseReconstructionFilter("gaussian:2");
  const Image whole = renderScene(scene, settings);
  TileRenderer renderer(scene, settings);
  Image image = renderer.blankImage();
  const std::vector<int> reversed{5, 4, 3, 2, 1, 0};
  renderer.renderTiles(reversed, image);
  EXPECT_EQ(image.pixels, whole.pixels);
  // A filter reaches across the tile's borders into the frame (the window's frame size), not
  // the tile-sized buffer's.
  FrameFromTiles sink(renderer, true);
  renderer.renderTiles(reversed, sink);
  EXPECT_EQ(sink.frame().pixels, whole.pixels);
}

TEST(TileRendererTest, EachFinishedTileIsReportedOnceOnTheCallingThread) {
  const Scene scene = testScene();
  TileRenderer renderer(scene, settingsFor(AntialiasingMethod::none));
  Image image = renderer.blankImage();
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<int> reported;
  bool allOnCaller = true;
  TileSetControl control;
  control.onTileDone = [&](int index) {
    reported.push_back(index);
    allOnCaller = allOnCaller && std::this_thread::get_id() == caller;
  };
  const std::vector<int> finished = renderer.renderTiles(allTiles(renderer), image, control);
  EXPECT_TRUE(allOnCaller);
  EXPECT_EQ(reported, finished);
  EXPECT_EQ(std::set<int>(reported.begin(), reported.end()), (std::set<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(reported.size(), 6u);
  EXPECT_GT(renderer.raysTraced(), 0u);
  EXPECT_EQ(renderer.raysTraced(), renderer.statistics().totalRays());
}

TEST(TileRendererTest, AStopStartsNoFurtherTile) {
  const Scene scene = testScene();
  RenderSettings settings = settingsFor(AntialiasingMethod::none);
  settings.width = 320;  // 60 tiles
  settings.height = 192;
  settings.threads = 1;
  const Image whole = renderScene(scene, settings);
  TileRenderer renderer(scene, settings);
  Image image = renderer.blankImage();
  int reports = 0;
  TileSetControl control;
  control.onTileDone = [&](int) { ++reports; };
  control.shouldStop = [&] { return reports >= 1; };
  const std::vector<int> finished = renderer.renderTiles(allTiles(renderer), image, control);
  // One worker: the tile under way when the stop is seen is finished, and nothing after it.
  ASSERT_GE(finished.size(), 1u);
  EXPECT_LT(finished.size(), renderer.tiles().size());
  EXPECT_EQ(static_cast<int>(finished.size()), reports);
  for (const int index : finished) EXPECT_TRUE(tileEqual(image, whole, renderer.tiles()[index])) << index;
  const Tile& last = renderer.tiles().back();
  EXPECT_EQ(image.at(last.x0, last.y0), Color(0.0));
}

TEST(TileRendererTest, ACallbacksExceptionComesOutAfterTheWorkersStop) {
  const Scene scene = testScene();
  TileRenderer renderer(scene, settingsFor(AntialiasingMethod::none));
  Image image = renderer.blankImage();
  TileSetControl control;
  control.onTileDone = [](int) { throw std::runtime_error("display failed"); };
  EXPECT_THROW(renderer.renderTiles(allTiles(renderer), image, control), std::runtime_error);
}

TEST(TileRendererTest, TilesOutsideTheFrameAndWrongImagesAreRefused) {
  const Scene scene = testScene();
  TileRenderer renderer(scene, settingsFor(AntialiasingMethod::none));
  Image image = renderer.blankImage();
  const std::vector<int> outside{6};
  EXPECT_THROW(renderer.renderTiles(outside, image), std::invalid_argument);
  Image small(10, 10);
  EXPECT_THROW(renderer.renderTile(0, small), std::invalid_argument);
  RenderSettings empty;
  empty.width = 0;
  EXPECT_THROW(TileRenderer(scene, empty), std::invalid_argument);
}

}  // namespace
}  // namespace hillray
