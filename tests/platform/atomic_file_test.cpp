// platform/atomic_file.hpp: a file is replaced whole or not at all, and no temporary file is
// left behind either way.
#include "platform/atomic_file.hpp"
#include "platform/interrupt.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace hillray::platform {
namespace {

namespace fs = std::filesystem;
using testing_support::readFile;
using testing_support::ScratchDirectory;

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

TEST(AtomicFile, ADirectoryInTheWayIsAnErrorAndLeavesNoTemporary) {
  ScratchDirectory dir("hillray-atomic-file");
  const fs::path target = dir.path() / "taken.txt";
  fs::create_directories(target / "content");
  try {
    writeTextFileAtomically(target, "text");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write '" + target.string() + "': it is a directory");
  }
  EXPECT_EQ(dir.entryCount(), 1) << "only the directory that was in the way";
  EXPECT_TRUE(fs::is_directory(target / "content"));
}

TEST(AtomicFile, ALinkToADirectoryIsAnErrorToo) {
  ScratchDirectory dir("hillray-atomic-file");
  const fs::path target = dir.path() / "link.txt";
  fs::create_directories(dir.path() / "folder");
  fs::create_directory_symlink("folder", target);
  EXPECT_THROW(writeTextFileAtomically(target, "text"), std::runtime_error);
  EXPECT_TRUE(fs::is_symlink(target));
  EXPECT_EQ(dir.entryCount(), 2);
}

TEST(AtomicFile, ASymbolicLinkIsFollowedAndKept) {
  ScratchDirectory dir("hillray-atomic-file");
  fs::create_directories(dir.path() / "real");
  fs::create_symlink("real/target.txt", dir.path() / "link.txt");
  fs::create_symlink("link.txt", dir.path() / "link2.txt");
  writeTextFileAtomically(dir.path() / "link2.txt", "through two links");
  EXPECT_TRUE(fs::is_symlink(dir.path() / "link.txt"));
  EXPECT_TRUE(fs::is_symlink(dir.path() / "link2.txt"));
  EXPECT_EQ(readFile(dir.path() / "real" / "target.txt"), "through two links");
  writeTextFileAtomically(dir.path() / "link.txt", "again");
  EXPECT_EQ(readFile(dir.path() / "real" / "target.txt"), "again");
  EXPECT_EQ(dir.entryCount(), 3);
  // A loop of links is an error, not a hang.
  fs::create_symlink("loop-b", dir.path() / "loop-a");
  fs::create_symlink("loop-a", dir.path() / "loop-b");
  EXPECT_THROW(writeTextFileAtomically(dir.path() / "loop-a", "x"), std::runtime_error);
  EXPECT_EQ(dir.entryCount(), 5);
}

TEST(AtomicFile, ADeviceIsWrittenThrough) {
  writeTextFileAtomically("/dev/null", "nothing");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  if (fs::exists("/dev/full")) {
    try {
      writeTextFileAtomically("/dev/full", "too much");
      ADD_FAILURE() << "writing /dev/full succeeded";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "cannot write '/dev/full': cannot write it: No space left on device");
    }
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
  }
}

// SIGTERM raised in the middle of the write: the write finishes, the signal then does what it
// does (here: the default, the process ends), and only the whole file is left.
TEST(AtomicFileDeathTest, ASignalWaitsForTheWriteAndLeavesNoTemporary) {
  // The "fast" style (the default): the child is a fork, so it writes where the parent looks.
  ScratchDirectory dir("hillray-atomic-file");
  const fs::path target = dir.path() / "out.txt";
  EXPECT_EXIT(
      {
        writeFileAtomically(target, [](const fs::path& temporary) {
          std::ofstream(temporary, std::ios::binary) << "first half, ";
          std::raise(SIGTERM);
          std::ofstream(temporary, std::ios::binary | std::ios::app) << "second half";
        });
        std::_Exit(0);  // not reached: SIGTERM is raised again once the file is whole
      },
      ::testing::KilledBySignal(SIGTERM), "");
  EXPECT_EQ(readFile(target), "first half, second half");
  EXPECT_EQ(dir.entryCount(), 1);
  // A write that fails after the signal: its temporary file is removed, then the signal acts.
  const fs::path failed = dir.path() / "failed.txt";
  EXPECT_EXIT(
      {
        try {
          writeFileAtomically(failed, [](const fs::path& temporary) {
            std::ofstream(temporary, std::ios::binary) << "part";
            std::raise(SIGINT);
            throw std::runtime_error("the writer failed");
          });
        } catch (const std::runtime_error&) {
        }
        std::_Exit(0);
      },
      ::testing::KilledBySignal(SIGINT), "");
  EXPECT_FALSE(fs::exists(failed));
  EXPECT_EQ(dir.entryCount(), 1);
}

// Inside an InterruptScope (a render, which polls the request itself), a signal during the
// write only sets the request again.
TEST(AtomicFile, InsideAnInterruptScopeASignalStaysARequest) {
  ScratchDirectory dir("hillray-atomic-file");
  const InterruptScope scope;
  writeFileAtomically(dir.path() / "out.txt", [](const fs::path& temporary) {
    std::ofstream(temporary, std::ios::binary) << "whole";
    std::raise(SIGINT);
  });
  EXPECT_TRUE(scope.requested());
  EXPECT_EQ(scope.signal(), SIGINT);
  EXPECT_EQ(readFile(dir.path() / "out.txt"), "whole");
  EXPECT_EQ(dir.entryCount(), 1);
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
