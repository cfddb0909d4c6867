// The state file of an interrupted render: what it stores comes back bit for bit, and a state
// that belongs to another render is told apart, saying why.
#include "cli/render_state.hpp"

#include "render/renderer.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

namespace hillray::cli {
namespace {

namespace fs = std::filesystem;

RenderState sampleState(bool alpha) {
  RenderState state;
  state.identity.scene = "/scenes/a b:c.sdl";  // spaces and colons survive
  state.identity.options = "--width=70 --height=40 --aa=pov1 --threshold=0.29999999999999999";
  state.identity.width = 70;
  state.identity.height = 40;
  state.identity.alpha = alpha;
  state.identity.files = {{"/scenes/a b:c.sdl", 120, 0x0123456789abcdefull}, {"/scenes/inc\nlude.sdl", 7, 42}};
  state.tiles = {4, 0, 2};
  state.image = Image(70, 40);
  if (alpha) state.image.alpha.assign(state.image.pixels.size(), 0.0);
  const std::vector<Tile> tiles = frameTiles(70, 40);
  double value = 0.1;
  for (const int index : state.tiles) {
    const Tile& tile = tiles[static_cast<size_t>(index)];
    for (int y = tile.y0; y < tile.y1; ++y) {
      for (int x = tile.x0; x < tile.x1; ++x) {
        value = std::nextafter(value * 1.0001 + 1e-7, 2.0);
        state.image.at(x, y) = Color(value, -0.0, 1.0 / 3.0 + value);
        if (alpha) state.image.alpha[static_cast<size_t>(y) * 70 + x] = value / 7.0;
      }
    }
  }
  state.image.at(0, 0).g = std::numeric_limits<double>::denorm_min();
  state.image.at(1, 0).b = 1e300;
  return state;
}

TEST(RenderStateTest, TilesAndIdentityComeBackBitForBit) {
  for (const bool alpha : {false, true}) {
    const testing_support::ScratchDirectory directory;
    const fs::path path = directory.path() / "out.png.hillray-state";
    const RenderState state = sampleState(alpha);
    writeRenderState(path, state);
    const RenderState back = readRenderState(path);
    EXPECT_EQ(back.identity.scene, state.identity.scene);
    EXPECT_EQ(back.identity.options, state.identity.options);
    EXPECT_EQ(back.identity.files, state.identity.files);
    EXPECT_EQ(back.identity.alpha, alpha);
    EXPECT_EQ(back.tiles, state.tiles);
    const std::vector<Tile> tiles = frameTiles(70, 40);
    for (const int index : state.tiles) {
      const Tile& tile = tiles[static_cast<size_t>(index)];
      for (int y = tile.y0; y < tile.y1; ++y) {
        for (int x = tile.x0; x < tile.x1; ++x) {
          const Color& a = state.image.at(x, y);
          const Color& b = back.image.at(x, y);
          for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(std::bit_cast<std::uint64_t>(a[c]), std::bit_cast<std::uint64_t>(b[c])) << x << "," << y;
          }
          if (alpha) {
            EXPECT_EQ(back.image.alpha[static_cast<size_t>(y) * 70 + x], state.image.alpha[static_cast<size_t>(y) * 70 + x]);
          }
        }
      }
    }
    EXPECT_TRUE(std::signbit(back.image.at(5, 5).g));  // -0.0 stays negative
    EXPECT_EQ(back.image.at(40, 5), Color(0.0));       // tile 1 was not finished
  }
}

TEST(RenderStateTest, TruncatedOrForeignFilesAreRefusedNamingTheFile) {
  const testing_support::ScratchDirectory directory;
  const fs::path path = directory.path() / "s.hillray-state";
  writeRenderState(path, sampleState(false));
  const std::string bytes = testing_support::readFile(path);
  for (const size_t keep : {bytes.size() - 1, bytes.size() - 5, bytes.size() / 2, size_t{30}, size_t{0}}) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes.substr(0, keep);
    try {
      readRenderState(path);
      ADD_FAILURE() << "accepted a file cut to " << keep << " bytes";
    } catch (const std::runtime_error& error) {
      EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
    }
  }
  std::string otherVersion = bytes;
  otherVersion.replace(otherVersion.find(" 1\n"), 3, " 2\n");
  std::ofstream(path, std::ios::binary | std::ios::trunc) << otherVersion;
  EXPECT_THROW(readRenderState(path), std::runtime_error);
  std::string badTile = bytes;
  badTile.replace(badTile.find("tiles 3 4 0 2"), 13, "tiles 3 9 0 2");  // 70x40 has 6 tiles
  std::ofstream(path, std::ios::binary | std::ios::trunc) << badTile;
  EXPECT_THROW(readRenderState(path), std::runtime_error);
}

TEST(RenderStateTest, AMismatchSaysWhatChanged) {
  const RenderIdentity stored = sampleState(false).identity;
  EXPECT_EQ(identityMismatch(stored, stored), "");

  RenderIdentity options = stored;
  options.options = "--width=70 --height=40 --aa=none";
  const std::string optionsWhy = identityMismatch(stored, options);
  EXPECT_NE(optionsWhy.find("--aa was pov1, now none"), std::string::npos) << optionsWhy;
  EXPECT_NE(optionsWhy.find("--threshold was 0.29999999999999999, now (not set)"), std::string::npos) << optionsWhy;

  RenderIdentity edited = stored;
  edited.files[1].hash = 43;
  EXPECT_NE(identityMismatch(stored, edited).find("has changed since"), std::string::npos);

  RenderIdentity more = stored;
  more.files.push_back({"/scenes/new.sdl", 1, 1});
  EXPECT_NE(identityMismatch(stored, more).find("now reads '/scenes/new.sdl'"), std::string::npos);

  RenderIdentity fewer = stored;
  fewer.files.pop_back();
  EXPECT_NE(identityMismatch(stored, fewer).find("no longer reads"), std::string::npos);

  RenderIdentity scene = stored;
  scene.scene = "/elsewhere.sdl";
  EXPECT_NE(identityMismatch(stored, scene).find("made for the scene"), std::string::npos);
}

TEST(RenderStateTest, TheHashIsFnv1a64) {
  // Reference values of 64-bit FNV-1a.
  EXPECT_EQ(contentHash(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(contentHash("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(contentHash("foobar"), 0x85944171f73967e8ull);
}

TEST(RenderStateTest, TheStateFileSitsBesideTheImage) {
  EXPECT_EQ(stateFileFor("renders/out.png"), fs::path("renders/out.png.hillray-state"));
}

}  // namespace
}  // namespace hillray::cli
