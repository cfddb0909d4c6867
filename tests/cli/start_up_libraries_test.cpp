// What a hillray process loads: the binary names no Open MPI, libchafa, glib, Embree, TBB or
// OpenImageIO library among those the dynamic loader binds at start-up (its DT_NEEDED
// entries), a plain render loads none of them, and each comes in when a job needs it: libchafa
// (its module) when a picture is drawn, Open MPI (its module) when a render is distributed,
// Embree and TBB when a scene has a triangle mesh. A module that cannot be loaded is an error
// naming the path tried, exit status 1 (docs/performance.md, "Start-up").
#include "cluster/mpi_world.hpp"
#include "tests/cli/cli_test_support.hpp"
#include "tests/support/elf_needed.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

namespace hillray::cli_test {
namespace {

using testing_support::neededLibraries;

// The libraries that must never be bound at start-up, as the dynamic loader names them.
const std::vector<std::string> lazyLibraries = {"libmpi", "libopen-rte", "libopen-pal", "libhwloc", "libevent",
                                                "libchafa", "libglib", "libpcre2", "libembree",
                                                "libtbb", "libOpenImageIO"};

bool names(const std::vector<std::string>& libraries, const std::string& prefix) {
  for (const std::string& library : libraries) {
    if (library.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

TEST(StartUpLibraries, TheBinaryNeedsNoneOfTheLibrariesLoadedOnDemand) {
  const std::optional<std::vector<std::string>> needed = neededLibraries(readFile(HILLRAY_BINARY));
  ASSERT_TRUE(needed.has_value()) << HILLRAY_BINARY " is not a 64-bit ELF file with a dynamic section";
  EXPECT_TRUE(names(*needed, "libc.so")) << "the reader found no libc";
  EXPECT_TRUE(names(*needed, "libm.so")) << "the reader found no libm";
  // libpng, zlib and libdeflate are linked in from their static archives (image/CMakeLists.txt):
  // two shared objects fewer to map and relocate at every start.
  EXPECT_FALSE(names(*needed, "libpng16"));
  EXPECT_FALSE(names(*needed, "libz.so"));
  EXPECT_FALSE(names(*needed, "libdeflate"));
  for (const std::string& library : lazyLibraries) EXPECT_FALSE(names(*needed, library)) << library;
}

TEST(StartUpLibraries, EachModuleNeedsItsLibrary) {
  const std::optional<std::vector<std::string>> chafa =
      neededLibraries(readFile(HILLRAY_BUILD_DIR "/cli/libhillray_chafa.so"));
  ASSERT_TRUE(chafa.has_value());
  EXPECT_TRUE(names(*chafa, "libchafa"));
  if (cluster::builtWithMpi()) {
    const std::optional<std::vector<std::string>> mpi =
        neededLibraries(readFile(HILLRAY_BUILD_DIR "/cluster/libhillray_mpi.so"));
    ASSERT_TRUE(mpi.has_value());
    EXPECT_TRUE(names(*mpi, "libmpi"));
  }
}

TEST(StartUpLibraries, TheReaderRefusesWhatIsNotAnElfFile) {
  EXPECT_FALSE(neededLibraries("").has_value());
  EXPECT_FALSE(neededLibraries(std::string(200, '\x7f')).has_value());
  std::string truncated = readFile(HILLRAY_BINARY).substr(0, 4096);
  EXPECT_FALSE(neededLibraries(truncated).has_value());
}

class StartUp : public CliTest {
 protected:
  // The dynamic loader's record of every library it opens (glibc's LD_DEBUG=files), on stderr.
  CommandResult traced(const std::string& arguments, const std::string& environment = "") {
    return hillray(arguments, environment + " LD_DEBUG=files");
  }
};

TEST_F(StartUp, APlainRenderLoadsNoneOfThem) {
  write("scene.sdl", tinyScene);
  const CommandResult render = traced("render scene.sdl -o out.png --width 8 --height 6");
  ASSERT_EQ(render.status, 0) << render.err;
  ASSERT_NE(render.err.find("libm.so"), std::string::npos) << "LD_DEBUG=files said nothing";
  for (const std::string& library : lazyLibraries) EXPECT_EQ(render.err.find(library), std::string::npos) << library;
  EXPECT_EQ(render.err.find("hillray_mpi"), std::string::npos);
  EXPECT_EQ(render.err.find("hillray_chafa"), std::string::npos);
  EXPECT_TRUE(fs::exists(directory_ / "out.png"));
}

// Embree (and TBB, which it needs) is opened by the first triangle mesh: the teapot's patches
// are triangulated into one.
TEST_F(StartUp, ATriangleMeshLoadsEmbree) {
  write("scene.sdl", "camera { eye 0 2 6 look 0 0 0 }\nlight 4 5 6 1 1 1\nteapot\n");
  const CommandResult render = traced("render scene.sdl -o out.png --width 8 --height 6");
  ASSERT_EQ(render.status, 0) << render.err;
  EXPECT_NE(render.err.find("libembree3"), std::string::npos) << render.err.substr(0, 2000);
  EXPECT_NE(render.err.find("libtbb"), std::string::npos);
  EXPECT_TRUE(fs::exists(directory_ / "out.png"));
}

// A mesh of a few dozen runs is traced without Embree (render/accel/triangle_accelerator.hpp):
// a scene whose only meshes are that small never opens it, nor TBB.
TEST_F(StartUp, ASmallMeshLoadsNoEmbree) {
  write("arch.pts", "14\n0.6 0  1.0 0\n0.6 0.4  1.0 0.6\n0.3 0.7  0.5 1.0\n0 0.75  0 1.1\n"
                    "-0.2 0.95  -0.5 1.0\n-0.6 0.4  -1.0 0.6\n-0.8 0  -0.8 0\n");
  write("scene.sdl", "camera { eye 0 2 6 look 0 0 0 }\nlight 4 5 6 1 1 1\nscale .5 .5 .5 extrude arch.pts\n");
  const CommandResult render = traced("render scene.sdl -o out.png --width 8 --height 6");
  ASSERT_EQ(render.status, 0) << render.err;
  ASSERT_NE(render.err.find("libm.so"), std::string::npos) << "LD_DEBUG=files said nothing";
  EXPECT_EQ(render.err.find("libembree3"), std::string::npos);
  EXPECT_EQ(render.err.find("libtbb"), std::string::npos);
  EXPECT_TRUE(fs::exists(directory_ / "out.png"));
}

// `view` into a pipe draws with symbols: it needs libchafa.
TEST_F(StartUp, DrawingAPictureLoadsLibchafaAndAMissingModuleIsAClearError) {
  write("scene.sdl", tinyScene);
  ASSERT_EQ(hillray("render scene.sdl -o out.png --width 8 --height 6").status, 0);
  const CommandResult view = traced("view out.png");
  ASSERT_EQ(view.status, 0) << view.err;
  EXPECT_NE(view.err.find("libhillray_chafa.so"), std::string::npos) << view.err.substr(0, 2000);
  EXPECT_NE(view.err.find("libchafa"), std::string::npos);
  EXPECT_FALSE(view.out.empty());

  const std::string missing = (directory_ / "no-such-module.so").string();
  const CommandResult refused = hillray("view out.png", "HILLRAY_CHAFA_MODULE='" + missing + "'");
  EXPECT_EQ(refused.status, 1) << refused.err;
  EXPECT_NE(refused.err.find("libchafa, which hillray uses to draw pictures in the terminal, is not available"),
            std::string::npos)
      << refused.err;
  EXPECT_NE(refused.err.find(missing), std::string::npos) << refused.err;
}

// A distributed render is asked for (the launch is seen from the environment, as mpirun sets
// it) but the MPI module is missing: an error naming it, no image, and MPI never started.
TEST_F(StartUp, AMissingMpiModuleIsAClearError) {
  if (!cluster::builtWithMpi()) GTEST_SKIP() << "this build has no MPI (HILLRAY_MPI, docs/cluster.md)";
  write("scene.sdl", tinyScene);
  const std::string missing = (directory_ / "no-such-module.so").string();
  const CommandResult render = hillray("render scene.sdl -o out.png --width 8 --height 6",
                                       "OMPI_COMM_WORLD_SIZE=2 HILLRAY_MPI_MODULE='" + missing + "'");
  EXPECT_EQ(render.status, 1) << render.err;
  EXPECT_NE(render.err.find("MPI, which hillray uses to share a render between processes, is not available"),
            std::string::npos)
      << render.err;
  EXPECT_NE(render.err.find(missing), std::string::npos) << render.err;
  EXPECT_FALSE(fs::exists(directory_ / "out.png"));
}

// Named Distributed* as the MPI tests are: scripts/test-sanitizers runs those without leak
// detection (Open MPI keeps allocations past MPI_Finalize in components it has unloaded).
using DistributedStartUp = StartUp;

TEST_F(DistributedStartUp, ARenderUnderMpirunLoadsOpenMpiThroughItsModule) {
  if (!cluster::builtWithMpi()) GTEST_SKIP() << "this build has no MPI (HILLRAY_MPI, docs/cluster.md)";
  write("scene.sdl", tinyScene);
  testing_support::CommandOptions options(directory_);
  options.stdinFromNull = true;
  const CommandResult render = testing_support::runCommand(
      "mpirun --oversubscribe --allow-run-as-root -np 1 env LD_DEBUG=files " + testing_support::hillrayCommand() +
          "render scene.sdl -o out.png --width 8 --height 6",
      options);
  ASSERT_EQ(render.status, 0) << render.err;
  EXPECT_NE(render.err.find("libhillray_mpi.so"), std::string::npos) << render.err.substr(0, 2000);
  EXPECT_NE(render.err.find("libmpi.so"), std::string::npos);
  EXPECT_TRUE(fs::exists(directory_ / "out.png"));
}

}  // namespace
}  // namespace hillray::cli_test
