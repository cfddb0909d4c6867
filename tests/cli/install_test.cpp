// `cmake --install` (scripts/install): the command, its man page, the docs and editor files
// land under the prefix, and the installed hillray loads its own modules (OpenImageIO, libchafa).
#include "cluster/mpi_world.hpp"
#include "tests/cli/cli_test_support.hpp"

#include <gtest/gtest.h>

#include <string>

namespace hillray::cli_test {
namespace {

class Install : public CliTest {};

TEST_F(Install, PutsHillrayItsManPageAndItsModuleUnderThePrefix) {
  const fs::path prefix = directory_ / "prefix";
  const CommandResult install = testing_support::runCommand(
      "'" HILLRAY_CMAKE_COMMAND "' --install '" HILLRAY_BUILD_DIR "' --prefix '" + prefix.string() + "'");
  ASSERT_EQ(install.status, 0) << install.out << install.err;
  const fs::path hillray = prefix / "bin" / "hillray";
  ASSERT_TRUE(fs::exists(hillray));
  if (HILLRAY_HAS_MAN_PAGE) {
    const std::string man = readFile(prefix / "share" / "man" / "man1" / "hillray.1");
    EXPECT_NE(man.find(".TH HILLRAY"), std::string::npos);
    EXPECT_NE(man.find(".SH \"EXIT STATUS\""), std::string::npos);
    EXPECT_NE(man.find(".SH COMMANDS"), std::string::npos);
    EXPECT_NE(man.find("\\-\\-frames"), std::string::npos);  // every command's options
  }
  EXPECT_TRUE(fs::exists(prefix / "share" / "doc" / "hillray" / "tutorial.md"));
  EXPECT_TRUE(fs::exists(prefix / "share" / "doc" / "hillray" / "examples" / "tutorial" / "step5.sdl"));
  EXPECT_TRUE(fs::exists(prefix / "share" / "hillray" / "editors" / "vim" / "syntax" / "hillray.vim"));

  // The installed binary runs, and for a TIFF loads the module installed beside it (glibc's
  // LD_DEBUG names each library it opens), not the build tree's.
  write("scene.sdl", tinyScene);
  testing_support::CommandOptions options(directory_);
  options.prefix = "LD_DEBUG=files";
  const CommandResult render =
      testing_support::runCommand("'" + hillray.string() + "' render scene.sdl --width 8 --height 6 -o out.tif", options);
  ASSERT_EQ(render.status, 0) << render.err;
  const std::string& debug = render.err;
  EXPECT_NE(debug.find("file=" + (prefix / "lib").string()), std::string::npos) << debug.substr(0, 2000);
  EXPECT_EQ(debug.find("file=" HILLRAY_BUILD_DIR "/image/"), std::string::npos);
  EXPECT_TRUE(fs::exists(directory_ / "out.tif"));

  // The other modules are installed beside it, and `view` (symbols into a pipe) takes the
  // installed libchafa module.
  EXPECT_TRUE(fs::exists(prefix / "lib" / "hillray" / "libhillray_chafa.so"));
  if (cluster::builtWithMpi()) {
    EXPECT_TRUE(fs::exists(prefix / "lib" / "hillray" / "libhillray_mpi.so"));
  }
  ASSERT_EQ(testing_support::runCommand("'" + hillray.string() + "' render scene.sdl --width 8 --height 6 -o out.png",
                                        options).status, 0);
  const CommandResult view = testing_support::runCommand("'" + hillray.string() + "' view out.png", options);
  ASSERT_EQ(view.status, 0) << view.err;
  EXPECT_NE(view.err.find("file=" + (prefix / "lib" / "hillray" / "libhillray_chafa.so").string()), std::string::npos)
      << view.err.substr(0, 2000);
  EXPECT_EQ(view.err.find("file=" HILLRAY_BUILD_DIR "/cli/"), std::string::npos);
}

}  // namespace
}  // namespace hillray::cli_test
