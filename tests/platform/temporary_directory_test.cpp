// platform/temporary_directory.hpp: a new private directory, removed with its contents.
#include "platform/temporary_directory.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace hillray::platform {
namespace {

namespace fs = std::filesystem;

TEST(TemporaryDirectory, IsNewPrivateAndRemovedWithItsContents) {
  testing_support::ScratchDirectory parent("hillray-temporary-directory");
  fs::path made;
  {
    const TemporaryDirectory first(parent.path(), ".work-");
    const TemporaryDirectory second(parent.path(), ".work-");
    made = first.path();
    EXPECT_TRUE(made.is_absolute());
    EXPECT_EQ(made.parent_path(), parent.path());
    EXPECT_EQ(made.filename().string().rfind(".work-", 0), 0u) << made;
    EXPECT_NE(first.path(), second.path());
    struct stat status {};
    ASSERT_EQ(::stat(made.c_str(), &status), 0);
    EXPECT_TRUE(S_ISDIR(status.st_mode));
    EXPECT_EQ(status.st_mode & 0777, 0700u);
    fs::create_directories(made / "nested" / "deeper");
    std::ofstream(made / "nested" / "deeper" / "file.txt") << "content";
    EXPECT_EQ(parent.entryCount(), 2);
  }
  EXPECT_FALSE(fs::exists(made));
  EXPECT_EQ(parent.entryCount(), 0);
}

TEST(TemporaryDirectory, DefaultsToTheSystemTemporaryDirectory) {
  fs::path made;
  {
    const TemporaryDirectory directory("hillray-temporary-directory-test-");
    made = directory.path();
    EXPECT_EQ(made.parent_path(), fs::temp_directory_path());
    EXPECT_TRUE(fs::is_directory(made));
  }
  EXPECT_FALSE(fs::exists(made));
}

TEST(TemporaryDirectory, AMissingParentIsNamed) {
  testing_support::ScratchDirectory parent("hillray-temporary-directory");
  const fs::path absent = parent.path() / "absent";
  try {
    const TemporaryDirectory directory(absent, "x-");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot create a temporary directory in '" +
                                         absent.string() + "': No such file or directory");
  }
  EXPECT_EQ(parent.entryCount(), 0);
}

}  // namespace
}  // namespace hillray::platform
