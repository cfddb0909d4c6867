// The pieces of a distributed render that need no MPI: the scene's files as one message and
// their copy on another rank, the tile messages, rank 0's dealing of tiles.
#include "cluster/scene_bundle.hpp"
#include "cluster/tile_dealer.hpp"
#include "cluster/tile_messages.hpp"
#include "cli/scene_loading.hpp"
#include "render/renderer.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace hillray::cluster {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

TEST(SceneBundleTest, AnotherRankResolvesEveryNameToACopyOfTheFileRankZeroRead) {
  const testing_support::ScratchDirectory here("hillray-bundle-here");
  const testing_support::ScratchDirectory there("hillray-bundle-there");
  // The mesh is in the first search directory; a same-named file in the second is never read
  // and must not be the one found on the other rank.
  write(here.path() / "scene" / "scene.sdl", "include \"parts/colour.sdl\"\nmesh tri.3vn\n");
  write(here.path() / "scene" / "parts" / "colour.sdl", "diffuse .9 .2 .1\n");
  write(here.path() / "first" / "tri.3vn", "3 1 1\n0 0 0  1 0 0  0 1 0\n0 0 1\n3 0 1 2 0 0 0\n");
  write(here.path() / "second" / "tri.3vn", "not a mesh\n");
  const std::vector<fs::path> search{here.path() / "first", here.path() / "second"};
  const cli::LoadedScene loaded = cli::loadSceneFrom(here.path() / "scene" / "scene.sdl", search, 8, ReadAccess{}, {});
  ASSERT_EQ(loaded.evaluation.filesRead.size(), 3u);

  const SceneBundle bundle = bundleScene(here.path() / "scene" / "scene.sdl", loaded.evaluation.filesRead, search, 5,
                                         {{"clock", 0.25}, {"spin", -3.5}});
  const SceneBundle received = decodeSceneBundle(encodeSceneBundle(bundle));
  EXPECT_EQ(received.scene, bundle.scene);
  EXPECT_EQ(received.teapotTessellation, 5);
  EXPECT_EQ(received.names, bundle.names);
  ASSERT_EQ(received.files.size(), 3u);
  EXPECT_EQ(received.files[0].path, bundle.scene);  // the scene file first
  EXPECT_EQ(received.files[2].bytes, "3 1 1\n0 0 0  1 0 0  0 1 0\n0 0 1\n3 0 1 2 0 0 0\n");

  const SceneBundle moved = writeMirror(received, there.path());
  EXPECT_EQ(moved.scene, (there.path() / fs::path(bundle.scene).relative_path()).string());
  std::vector<fs::path> movedSearch(moved.searchDirectories.begin(), moved.searchDirectories.end());
  ASSERT_EQ(movedSearch.size(), 2u);
  EXPECT_TRUE(fs::is_directory(movedSearch[1]));
  EXPECT_FALSE(fs::exists(movedSearch[1] / "tri.3vn"));  // never read: not copied
  const cli::LoadedScene again = cli::loadSceneFrom(moved.scene, movedSearch, 8, ReadAccess{}, moved.names);
  ASSERT_EQ(again.evaluation.filesRead.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(fs::absolute(again.evaluation.filesRead[i]).lexically_normal(),
              mirroredPath(there.path(), fs::absolute(loaded.evaluation.filesRead[i]).lexically_normal().string()));
  }
  EXPECT_EQ(again.evaluation.scene.objects.size(), loaded.evaluation.scene.objects.size());
}

TEST(SceneBundleTest, ACutMessageIsRefused) {
  SceneBundle bundle;
  bundle.scene = "/a/scene.sdl";
  bundle.files = {{"/a/scene.sdl", "sphere\n"}};
  const std::string bytes = encodeSceneBundle(bundle);
  EXPECT_THROW(decodeSceneBundle(bytes.substr(0, bytes.size() - 1)), std::runtime_error);
  EXPECT_THROW(decodeSceneBundle(bytes + "x"), std::runtime_error);
}

TEST(TileMessagesTest, ATileComesBackBitForBitIntoItsPlace) {
  for (const bool alpha : {false, true}) {
    const std::vector<Tile> tiles = frameTiles(70, 40);  // 3 x 2 tiles, the last ones cut
    Image rendered(70, 40);
    if (alpha) rendered.alpha.assign(rendered.pixels.size(), 0.0);
    double value = 0.3;
    for (size_t i = 0; i < rendered.pixels.size(); ++i) {
      value = std::nextafter(value * 1.0003 + 1e-9, 5.0);
      rendered.pixels[i] = Color(value, -0.0, 1.0 / 3.0 + value);
      if (alpha) rendered.alpha[i] = value / 9.0;
    }
    const std::string message = encodeTileDone(5, tiles[5], rendered, 1234);
    EXPECT_EQ(decodeTileDoneHeader(message).index, 5);
    EXPECT_EQ(decodeTileDoneHeader(message).raysSoFar, 1234u);
    Image assembled(70, 40);
    if (alpha) assembled.alpha.assign(assembled.pixels.size(), 0.0);
    applyTileDone(message, tiles, assembled);
    for (int y = 0; y < 40; ++y) {
      for (int x = 0; x < 70; ++x) {
        const bool inside = x >= tiles[5].x0 && x < tiles[5].x1 && y >= tiles[5].y0 && y < tiles[5].y1;
        const size_t i = static_cast<size_t>(y) * 70 + x;
        const Color expected = inside ? rendered.pixels[i] : Color(0.0);
        EXPECT_EQ(std::memcmp(&assembled.pixels[i], &expected, sizeof(Color)), 0) << x << "," << y;
        if (alpha) {
          EXPECT_EQ(assembled.alpha[i], inside ? rendered.alpha[i] : 0.0);
        }
      }
    }
    // Another frame's tile, a cut message: refused.
    EXPECT_THROW(applyTileDone(encodeTileDone(5, tiles[5], rendered, 0), frameTiles(32, 32), assembled),
                 std::runtime_error);
    EXPECT_THROW(applyTileDone(message.substr(0, message.size() - 8), tiles, assembled), std::runtime_error);
  }
}

TEST(TileMessagesTest, TheSmallMessagesRoundTrip) {
  EXPECT_EQ(decodeCount(encodeCount(4)), 4);
  EXPECT_EQ(decodeTileList(encodeTileList({7, 3, 9})), (std::vector<int>{7, 3, 9}));
  EXPECT_TRUE(decodeTileList(encodeTileList({})).empty());
  const Failure failure = decodeFailure(encodeFailure({12, "no memory"}));
  EXPECT_EQ(failure.tile, 12);
  EXPECT_EQ(failure.what, "no memory");
  RankStatistics statistics;
  statistics.counters.rays[1] = 99;
  statistics.counters.maxLevel = 4;
  statistics.seconds = 1.5;
  statistics.waitingSeconds = 0.25;
  statistics.tiles = 17;
  const RankStatistics back = decodeRankStatistics(encodeRankStatistics(statistics));
  EXPECT_EQ(back.counters.rays[1], 99u);
  EXPECT_EQ(back.counters.maxLevel, 4);
  EXPECT_EQ(back.seconds, 1.5);
  EXPECT_EQ(back.waitingSeconds, 0.25);
  EXPECT_EQ(back.tiles, 17);
  EXPECT_THROW(decodeCount("abc"), std::runtime_error);
}

TEST(TileDealerTest, DealsInOrderAndKnowsWhoHoldsWhat) {
  TileDealer dealer({4, 5, 6, 7, 8}, 3);
  EXPECT_EQ(dealer.deal(1, 2), (std::vector<int>{4, 5}));
  EXPECT_EQ(dealer.deal(2, 2), (std::vector<int>{6, 7}));
  EXPECT_TRUE(dealer.finished(2, 7));
  EXPECT_FALSE(dealer.finished(1, 7));  // not its tile
  EXPECT_FALSE(dealer.finished(2, 7));  // not twice
  EXPECT_EQ(dealer.held(1), (std::vector<int>{4, 5}));
  EXPECT_EQ(dealer.held(2), (std::vector<int>{6}));
  EXPECT_EQ(dealer.deal(0, 4), (std::vector<int>{8}));
  EXPECT_TRUE(dealer.deal(1, 4).empty());
  for (const auto& [rank, tile] : {std::pair{1, 4}, {1, 5}, {2, 6}, {0, 8}}) EXPECT_TRUE(dealer.finished(rank, tile));
  EXPECT_TRUE(dealer.allFinished());
  EXPECT_EQ(dealer.finishedBy(1), 2);
  EXPECT_EQ(dealer.finishedBy(2), 2);
  EXPECT_EQ(dealer.finishedBy(0), 1);

  TileDealer stopped({1, 2, 3}, 2);
  stopped.stopDealing();
  EXPECT_TRUE(stopped.deal(1, 3).empty());
  EXPECT_FALSE(stopped.allFinished());
}

}  // namespace
}  // namespace hillray::cluster
