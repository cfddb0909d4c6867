// A render without --continue makes its files' fingerprints only when it writes a state file,
// from the stamps it took when it began (cli/render_state.hpp, FileStamp): the fingerprints of
// files left alone are those `fingerprint` makes, and a file written, replaced or touched back
// to its old modification time since its stamp is refused, naming it.
#include "cli/render_state.hpp"

#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace hillray::cli {
namespace {

namespace fs = std::filesystem;
using testing_support::writeFile;

// Long enough for the file system's clock to move on however coarse its timestamps (a tick of
// the kernel's coarse clock is at most 10 ms).
void waitForTheClock() { std::this_thread::sleep_for(std::chrono::milliseconds(25)); }

// fingerprintsIfUnchanged's error, or "" if it gave fingerprints.
std::string refusal(const std::vector<FileStamp>& stamps) {
  try {
    fingerprintsIfUnchanged(stamps);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

TEST(RenderStateStampsTest, FilesLeftAloneHaveTheirFingerprints) {
  const testing_support::ScratchDirectory directory;
  const fs::path scene = writeFile(directory.path() / "scene.sdl", "sphere\n");
  const fs::path included = writeFile(directory.path() / "part.sdl", std::string(200'000, 'x'));
  const std::vector<FileStamp> stamps{fileStamp(scene), fileStamp(included)};
  waitForTheClock();
  EXPECT_EQ(fingerprintsIfUnchanged(stamps), (std::vector<FileFingerprint>{fingerprint(scene), fingerprint(included)}));
}

TEST(RenderStateStampsTest, AFileWrittenSinceItsStampIsRefused) {
  const testing_support::ScratchDirectory directory;
  const fs::path scene = writeFile(directory.path() / "scene.sdl", "sphere\n");
  const fs::path mesh = writeFile(directory.path() / "mesh.obj", "v 0 0 0\n");
  const std::vector<FileStamp> stamps{fileStamp(scene), fileStamp(mesh)};
  waitForTheClock();
  writeFile(mesh, "v 1 0 0\n");  // the same size
  const std::string why = refusal(stamps);
  EXPECT_NE(why.find(mesh.string()), std::string::npos) << why;
  EXPECT_NE(why.find("changed while the image was rendered"), std::string::npos) << why;
}

TEST(RenderStateStampsTest, AFileTouchedBackToItsOldTimeIsRefused) {
  const testing_support::ScratchDirectory directory;
  const fs::path scene = writeFile(directory.path() / "scene.sdl", "sphere\n");
  const FileStamp stamp = fileStamp(scene);
  waitForTheClock();
  writeFile(scene, "sphere\ncube\n");
  writeFile(scene, "sphere\n");  // the old bytes and size again
  const timespec times[2] = {{stamp.modifiedSeconds, stamp.modifiedNanoseconds},
                             {stamp.modifiedSeconds, stamp.modifiedNanoseconds}};
  ASSERT_EQ(::utimensat(AT_FDCWD, scene.c_str(), times, 0), 0);
  EXPECT_NE(refusal({stamp}), "") << "the inode's change time moved";
}

TEST(RenderStateStampsTest, AFileReplacedByAnotherIsRefused) {
  const testing_support::ScratchDirectory directory;
  const fs::path scene = writeFile(directory.path() / "scene.sdl", "sphere\n");
  const FileStamp stamp = fileStamp(scene);
  const fs::path other = writeFile(directory.path() / "other.sdl", "sphere\n");
  fs::rename(other, scene);  // another inode under the same name
  EXPECT_NE(refusal({stamp}), "");
}

TEST(RenderStateStampsTest, AFileGoneSinceItsStampIsRefused) {
  const testing_support::ScratchDirectory directory;
  const fs::path scene = writeFile(directory.path() / "scene.sdl", "sphere\n");
  const FileStamp stamp = fileStamp(scene);
  fs::remove(scene);
  EXPECT_NE(refusal({stamp}).find(scene.string()), std::string::npos);
  EXPECT_THROW(fileStamp(scene), std::runtime_error);
}

}  // namespace
}  // namespace hillray::cli
