// platform/atomic_file.hpp: a file is replaced whole or not at all, and no temporary file is
// left behind either way.
#include "platform/atomic_file.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace hillray::platform {
namespace {

namespace fs = std::filesystem;
using testing_support::ScratchDirectory;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(AtomicFile, WritesTextAsItIsAndLeavesOnlyTheTarget) {
  ScratchDirectory dir("hillray-atomic-file");
  const fs::path file = dir.path() / "scene.pov";
  const std::string text("line\r\nwith a NUL \0 inside\n", 26);
  writeTextFileAtomically(file, text);
  EXPECT_EQ(readFile(file), text);
  EXPECT_EQ(dir.entryCount(), 1);
}

TEST(AtomicFile, ReplacesAnExistingFile) {
  ScratchDirectory dir("hillray-atomic-file");
  const fs::path file = dir.path() / "out.txt";
  writeTextFileAtomically(file, "a much longer first version\n");
  writeTextFileAtomically(file, "second\n");
  EXPECT_EQ(readFile(file), "second\n");
  EXPECT_EQ(dir.entryCount(), 1);
}

TEST(AtomicFile, TheTemporaryFileIsHiddenBesideTheTargetWithItsExtension) {
  ScratchDirectory dir("hillray-atomic-file");
  const fs::path target = dir.path() / "out.tif";
  fs::path seen;
  writeFileAtomically(target, [&](const fs::path& temporary) {
    seen = temporary;
    std::ofstream(temporary) << "x";
  });
  EXPECT_EQ(seen.parent_path(), target.parent_path());
  EXPECT_EQ(seen.extension(), ".tif");
  EXPECT_EQ(seen.filename().string().rfind(".out.tif.tmp-", 0), 0u) << seen;
  EXPECT_FALSE(fs::exists(seen));
  EXPECT_EQ(readFile(target), "x");
}

TEST(AtomicFile, AFailingWriterLeavesTheTargetUntouchedAndNoTemporary) {
  ScratchDirectory dir("hillray-atomic-file");
  const fs::path target = dir.path() / "out.png";
  writeTextFileAtomically(target, "old");
  try {
    writeFileAtomically(target, [](const fs::path& temporary) {
      std::ofstream(temporary) << "half of the new";
      throw std::runtime_error("the writer's own message");
    });
    FAIL() << "expected the writer's exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "the writer's own message") << "passed on as it is";
  }
  EXPECT_EQ(readFile(target), "old");
  EXPECT_EQ(dir.entryCount(), 1);
}

TEST(AtomicFile, AFailedRenameLeavesNoTemporary) {
  // The target is a non-empty directory: the file is written, the rename fails.
  ScratchDirectory dir("hillray-atomic-file");
  const fs::path target = dir.path() / "taken.txt";
  fs::create_directories(target / "content");
  try {
    writeTextFileAtomically(target, "text");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    const std::string expected =
        "cannot write '" + target.string() + "': cannot rename temporary file '";
    EXPECT_EQ(message.rfind(expected, 0), 0u) << message;
  }
  EXPECT_EQ(dir.entryCount(), 1) << "only the directory that was in the way";
  EXPECT_TRUE(fs::is_directory(target / "content"));
}

TEST(AtomicFile, AMissingDirectoryIsReportedWithTheSystemsReason) {
  ScratchDirectory dir("hillray-atomic-file");
  const fs::path target = dir.path() / "absent" / "out.txt";
  try {
    writeTextFileAtomically(target, "text");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write '" + target.string() + "': No such file or directory");
  }
  EXPECT_EQ(dir.entryCount(), 0);
}

TEST(AtomicFile, ConcurrentWritesUseDistinctTemporaryFiles) {
  ScratchDirectory dir("hillray-atomic-file");
  constexpr int kThreads = 8;
  std::mutex mutex;
  std::set<fs::path> temporaries;
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i) {
    threads.emplace_back([&, i] {
      // All to the same target: each write is whole, whichever lands last.
      writeFileAtomically(dir.path() / "same.txt", [&](const fs::path& temporary) {
        {
          const std::lock_guard lock(mutex);
          temporaries.insert(temporary);
        }
        std::ofstream(temporary) << "writer " << i;
      });
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(temporaries.size(), static_cast<size_t>(kThreads));
  EXPECT_EQ(readFile(dir.path() / "same.txt").rfind("writer ", 0), 0u);
  EXPECT_EQ(dir.entryCount(), 1);
}

}  // namespace
}  // namespace hillray::platform
