// `hillray render` under mpirun: the image of three ranks is the single process's, byte for
// byte (the showcase, a mesh scene, every antialiasing method); a rank that dies or a tile
// that fails ends the job with the rank and tile named and no image, and --continue then
// finishes the same image; --frames under mpirun writes the single process's frames, and
// --continue skips the finished ones. Skipped, saying so, only in a build without MPI.
#include "cli/antialiasing_options.hpp"
#include "cluster/mpi_world.hpp"
#include "tests/support/command_runner.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

namespace hillray {
namespace {

namespace fs = std::filesystem;
using testing_support::CommandResult;
using testing_support::hillrayCommand;
using testing_support::readFile;

// Three ranks on this machine, whatever its cores; as root too (the CI runs as root).
const std::string mpirun = "mpirun --oversubscribe --allow-run-as-root -np 3 ";

class DistributedRenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!cluster::builtWithMpi()) GTEST_SKIP() << "this build has no MPI (HILLRAY_MPI, docs/cluster.md)";
    write("scene.sdl",
          "camera { eye 0 1 6 look 0 0 0 }\n"
          "light 4 5 6 1 1 1\n"
          "include \"colours.sdl\"\n"
          "push translate -1.5 0 0 cube pop\n"
          "ambient .2 .2 .2 diffuse .2 .3 .9 reflectivity .3\n"
          "push translate 1.5 0 0 sphere pop\n"
          "push translate 0 -1 0 scale 4 .1 4 cube pop\n");
    write("colours.sdl", "ambient .2 .05 .05 diffuse .9 .2 .1 specular .5 .5 .5 specularExponent 30\n");
  }

  void write(const std::string& name, const std::string& text) {
    testing_support::writeFile(directory_.path() / name, text);
  }

  CommandResult run(const std::string& command, const std::string& environment = "") {
    testing_support::CommandOptions options(directory_.path());
    options.prefix = environment;
    options.stdinFromNull = true;
    return testing_support::runCommand(command, options);
  }

  CommandResult hillray(const std::string& arguments, const std::string& environment = "") {
    return run(hillrayCommand() + arguments, environment);
  }
  CommandResult distributed(const std::string& arguments, const std::string& environment = "",
                            const std::string& mpirunOptions = "") {
    // -x passes the test hooks to every rank.
    std::string exports = mpirunOptions;
    std::istringstream words(environment);
    for (std::string word; words >> word;) exports += "-x " + word.substr(0, word.find('=')) + " ";
    return run(mpirun + exports + hillrayCommand() + arguments, environment);
  }

  // The single process's image and three ranks' are the same bytes.
  void expectSameImage(const std::string& scene, const std::string& options, const std::string& extension = ".png") {
    const std::string single = "single" + extension;
    const std::string shared = "shared" + extension;
    const CommandResult one = hillray("render " + scene + " -o " + single + " " + options);
    ASSERT_EQ(one.status, 0) << one.err;
    const CommandResult three = distributed("render " + scene + " -o " + shared + " " + options);
    ASSERT_EQ(three.status, 0) << three.err;
    EXPECT_NE(three.err.find("3 ranks)"), std::string::npos) << three.err;
    EXPECT_EQ(readFile(directory_.path() / shared), readFile(directory_.path() / single)) << options;
  }

  fs::path path(const std::string& name) const { return directory_.path() / name; }

  testing_support::ScratchDirectory directory_{"hillray-distributed-test"};
};

TEST_F(DistributedRenderTest, TheShowcaseIsTheSingleProcessImage) {
  expectSameImage("'" HILLRAY_SOURCE_DIR "/examples/showcase.sdl'", "--width 160 --height 120 --threads 1");
}

TEST_F(DistributedRenderTest, AMeshSceneFromASearchDirectoryIsTheSingleProcessImage) {
  // An octahedron as a mesh file in a -I directory: the other ranks get it from rank 0.
  write("meshes/octa.3vn",
        "6 8 8\n"
        "1 0 0  -1 0 0  0 1 0  0 -1 0  0 0 1  0 0 -1\n"
        "1 1 1  -1 1 1  -1 -1 1  1 -1 1  1 1 -1  -1 1 -1  -1 -1 -1  1 -1 -1\n"
        "3 0 2 4 0 0 0\n3 2 1 4 1 1 1\n3 1 3 4 2 2 2\n3 3 0 4 3 3 3\n"
        "3 2 0 5 4 4 4\n3 1 2 5 5 5 5\n3 3 1 5 6 6 6\n3 0 3 5 7 7 7\n");
  write("mesh.sdl",
        "camera { eye 1 2 5 look 0 0 0 }\nlight 4 5 6 1 1 1\ndiffuse .8 .6 .2 specular .4 .4 .4\n"
        "push scale 1.5 1.5 1.5 mesh octa.3vn pop\n");
  expectSameImage("mesh.sdl", "-I meshes --width 96 --height 80 --aa grid --samples 2");
}

TEST_F(DistributedRenderTest, EveryAntialiasingMethodIsTheSingleProcessImage) {
  for (const std::string& method : cli::antialiasingMethodNames()) {
    SCOPED_TRACE(method);
    expectSameImage("scene.sdl", "--width 100 --height 70 --threads 2 --aa " + method);
  }
}

TEST_F(DistributedRenderTest, AdaptiveWithAlphaAndSixteenBitsIsTheSingleProcessImage) {
  expectSameImage("scene.sdl", "--width 120 --height 90 --aa adaptive --threshold 0.01 --alpha --bit-depth 16");
}

TEST_F(DistributedRenderTest, ARegionAndCropAreTheSingleProcessImage) {
  expectSameImage("scene.sdl", "--width 160 --height 120 --aa pov2 --region 30:20:130:100 --crop");
}

TEST_F(DistributedRenderTest, StatisticsCountEveryRanksRays) {
  const CommandResult one = hillray("render scene.sdl -o one.png --width 96 --height 64 --stats");
  const CommandResult three = distributed("render scene.sdl -o three.png --width 96 --height 64 --stats");
  ASSERT_EQ(three.status, 0) << three.err;
  // The same rays in all, however the tiles were shared out.
  const auto raysLine = [](const std::string& text) {
    const size_t at = text.find("Rays");
    return at == std::string::npos ? std::string("(none)") : text.substr(at, text.find('\n', at) - at);
  };
  EXPECT_EQ(raysLine(three.err), raysLine(one.err)) << three.err;
  EXPECT_NE(three.err.find("Ranks:             3"), std::string::npos) << three.err;
  EXPECT_NE(three.err.find("  rank 2: "), std::string::npos) << three.err;
}

TEST_F(DistributedRenderTest, ARankThatDiesIsNamedAndNoImageIsWrittenAndContinueFinishesIt) {
  const std::string options = " --width 192 --height 128 --aa grid --samples 3 --threads 2";
  // mpirun kills what is left of the job a moment after its SIGTERM (1 s by default): give
  // the ranks time to answer on a loaded machine, as docs/cluster.md advises.
  const CommandResult killed = distributed("render scene.sdl -o out.png" + options,
                                           "HILLRAY_TEST_RANK_DIES=1:1", "--mca odls_base_sigkill_timeout 5 ");
  EXPECT_NE(killed.status, 0) << killed.err;
  EXPECT_FALSE(fs::exists(path("out.png"))) << killed.err;
  EXPECT_NE(killed.err.find("rank 1 did not answer (it may have died) while it held tile"), std::string::npos)
      << killed.err;
  EXPECT_NE(killed.err.find("out.png was not written"), std::string::npos) << killed.err;

  const CommandResult continued = distributed("render scene.sdl -o out.png --continue" + options);
  ASSERT_EQ(continued.status, 0) << continued.err;
  if (fs::exists(path("out.png.hillray-state")) || killed.err.find("tiles are kept in") != std::string::npos) {
    EXPECT_NE(continued.err.find("continuing out.png: "), std::string::npos) << continued.err;
  }
  ASSERT_EQ(hillray("render scene.sdl -o single.png" + options).status, 0);
  EXPECT_EQ(readFile(path("out.png")), readFile(path("single.png")));
  EXPECT_FALSE(fs::exists(path("out.png.hillray-state")));
}

TEST_F(DistributedRenderTest, ATileThatFailsIsNamedAndContinueFinishesTheImage) {
  const std::string options = " --width 192 --height 128 --aa grid --samples 2";
  const CommandResult failed = distributed("render scene.sdl -o out.png" + options, "HILLRAY_TEST_TILE_FAILS=9");
  EXPECT_EQ(failed.status, 1) << failed.err;
  EXPECT_NE(failed.err.find(" failed on tile 9 (pixels 96..127 x 32..63): the test hook"), std::string::npos)
      << failed.err;
  EXPECT_FALSE(fs::exists(path("out.png")));

  const CommandResult continued = distributed("render scene.sdl -o out.png --continue" + options);
  ASSERT_EQ(continued.status, 0) << continued.err;
  ASSERT_EQ(hillray("render scene.sdl -o single.png" + options).status, 0);
  EXPECT_EQ(readFile(path("out.png")), readFile(path("single.png")));
}

// A scene that moves with the clock and reads a -D name: each frame's scene travels with its
// names.
TEST_F(DistributedRenderTest, FramesAreTheSingleProcessFrames) {
  write("moving.sdl",
        "camera { eye 0 1 6 look 0 0 0 }\nlight 4 5 6 1 1 1\ninclude \"colours.sdl\"\n"
        "push translate (-2 + 4 * clock) 0 0 scale ballsize ballsize ballsize sphere pop\n"
        "push translate 0 -1 0 scale 4 .1 4 cube pop\n");
  const std::string options = " -D ballsize=0.7 --frames 0:3 --width 80 --height 60 --aa adaptive --threads 1";
  const CommandResult one = hillray("render moving.sdl -o single.png" + options);
  ASSERT_EQ(one.status, 0) << one.err;
  const CommandResult three = distributed("render moving.sdl -o shared%d.png" + options);
  ASSERT_EQ(three.status, 0) << three.err;
  for (int frame = 0; frame <= 3; ++frame) {
    SCOPED_TRACE(frame);
    const std::string shared = "shared" + std::to_string(frame) + ".png";
    EXPECT_NE(three.err.find("wrote " + shared + " ("), std::string::npos) << three.err;
    ASSERT_TRUE(fs::exists(path(shared)));
    EXPECT_EQ(readFile(path(shared)), readFile(path("single" + std::to_string(frame) + ".png")));
  }
  // The frames differ (the clock reached every rank).
  EXPECT_NE(readFile(path("shared0.png")), readFile(path("shared3.png")));
}

TEST_F(DistributedRenderTest, AFrameThatFailsStopsTheFramesAndContinueSkipsTheFinishedOnes) {
  write("moving.sdl",
        "camera { eye 0 1 6 look 0 0 0 }\nlight 4 5 6 1 1 1\n"
        "push translate (-2 + 4 * clock) 0 0 sphere pop\n");
  const std::string options = " --frames 0:2 --width 96 --height 64 --aa grid --samples 2 --threads 1";
  // Tile 4 of the middle frame (clock 0.5) fails: frame 0 is written, frame 1 is not, frame 2
  // is not started.
  const CommandResult failed =
      distributed("render moving.sdl -o anim.png" + options, "HILLRAY_TEST_TILE_FAILS=4@0.5");
  EXPECT_EQ(failed.status, 1) << failed.err;
  EXPECT_NE(failed.err.find(" failed on tile 4 (pixels 32..63 x 32..63): the test hook"), std::string::npos)
      << failed.err;
  EXPECT_TRUE(fs::exists(path("anim0.png"))) << failed.err;
  EXPECT_FALSE(fs::exists(path("anim1.png"))) << failed.err;
  EXPECT_FALSE(fs::exists(path("anim2.png"))) << failed.err;
  const std::string frame0 = readFile(path("anim0.png"));

  const CommandResult continued = distributed("render moving.sdl -o anim.png --continue" + options);
  ASSERT_EQ(continued.status, 0) << continued.err;
  EXPECT_NE(continued.err.find("anim.png: frame 0 already finished, skipped"), std::string::npos) << continued.err;
  EXPECT_EQ(continued.err.find("wrote anim0.png"), std::string::npos) << continued.err;
  EXPECT_NE(continued.err.find("wrote anim2.png"), std::string::npos) << continued.err;
  ASSERT_EQ(hillray("render moving.sdl -o single.png" + options).status, 0);
  EXPECT_EQ(frame0, readFile(path("single0.png")));
  for (int frame = 0; frame <= 2; ++frame) {
    SCOPED_TRACE(frame);
    EXPECT_EQ(readFile(path("anim" + std::to_string(frame) + ".png")),
              readFile(path("single" + std::to_string(frame) + ".png")));
    EXPECT_FALSE(fs::exists(path("anim" + std::to_string(frame) + ".png.hillray-state")));
  }
}

TEST_F(DistributedRenderTest, ASceneErrorIsReportedOnceByRankZero) {
  write("broken.sdl", "sphere\ntranslate 1 2\n");
  const CommandResult run = distributed("render broken.sdl -o out.png --width 32 --height 32");
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_NE(run.err.find("broken.sdl:2:"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("broken.sdl:2:"), run.err.rfind("broken.sdl:2:")) << run.err;  // once, not per rank
  EXPECT_FALSE(fs::exists(path("out.png")));
}

}  // namespace
}  // namespace hillray
