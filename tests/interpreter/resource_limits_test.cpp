// Every resource a scene can make the interpreter spend is bounded, and crossing a bound is an
// error located at the statement that crossed it, raised before the memory is spent
// (docs/language.md, Limits): transforms pushed, includes executed, included text.

#include "interpreter/evaluation_limits.hpp"
#include "tests/interpreter/interpreter_test_support.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace hillray {
namespace {

namespace fs = std::filesystem;
using testing_support::errorOf;
using testing_support::run;
using testing_support::ScratchDirectory;

void write(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

TEST(ResourceLimits, PushDepthIsBoundedAtThePushThatCrossesIt) {
  static_assert(limits::maxPushDepth == 100'000);
  // Exactly the limit is fine (and warned about, never popped).
  EXPECT_NO_THROW(run("repeat i from 1 to 100000 { push }\nsphere"));
  const auto error = errorOf("sphere\nrepeat i from 1 to 100001 { push }\n");
  EXPECT_EQ(error.message, "more than 100000 transforms pushed and not popped (a `push` without its `pop`?)");
  EXPECT_EQ(error.line, 2u);
  EXPECT_EQ(error.column, 29u);
  // Pops make room again.
  EXPECT_NO_THROW(run("repeat i from 1 to 300000 { push pop }\nsphere"));
}

TEST(ResourceLimits, AFileIncludedAgainIsReadOnceAndKeptOnce) {
  const ScratchDirectory directory;
  // About 1 MB of comments and one definition: 5000 includes of it once kept 5 GB alive.
  std::string big;
  while (big.size() < (1u << 20)) big += "! a comment line of the included file, to make it large\n";
  write(directory.path() / "big.sdl", big + "let size = 2\n");
  const fs::path scene = directory.path() / "scene.sdl";
  const auto evaluated = run("repeat i from 1 to 5000 { include \"big.sdl\" }\nsphere", {}, scene.string());
  EXPECT_EQ(evaluated.evaluation.includedPrograms.size(), 1u);
  EXPECT_EQ(evaluated.scene().objects.size(), 1u);
}

TEST(ResourceLimits, IncludesExecutedAreBounded) {
  static_assert(limits::maxIncludes == 100'000);
  const ScratchDirectory directory;
  write(directory.path() / "empty.sdl", "");
  const fs::path scene = directory.path() / "scene.sdl";
  const auto error = errorOf("sphere\nrepeat i from 1 to 100001 { include \"empty.sdl\" }\n", {}, scene.string());
  EXPECT_EQ(error.message, "the scene executes more than 100000 `include` statements");
  EXPECT_EQ(error.line, 2u);
  EXPECT_EQ(error.column, 29u);
}

TEST(ResourceLimits, IncludedTextIsBoundedBeforeTheFileIsRead) {
  static_assert(limits::maxIncludedBytes == std::size_t{256} << 20);
  const ScratchDirectory directory;
  write(directory.path() / "a.sdl", std::string(600, ' ') + "\n");
  write(directory.path() / "b.sdl", std::string(600, ' ') + "\n");
  const fs::path scene = directory.path() / "scene.sdl";
  EvaluationOptions options;
  options.limits.includedBytes = 1000;
  // Each file counts once: a.sdl five times is 601 bytes.
  EXPECT_NO_THROW(run("repeat i from 1 to 5 { include \"a.sdl\" }\nsphere", options, scene.string()));
  const auto error = errorOf("include \"a.sdl\"\ninclude \"b.sdl\"\nsphere", options, scene.string());
  EXPECT_EQ(error.message, "the files included add up to more than 1000 bytes (each file counted once)");
  EXPECT_EQ(error.line, 2u);
  EXPECT_EQ(error.column, 1u);
}

TEST(ResourceLimits, AnIncludeThatCannotBeReadIsLocated) {
  const ScratchDirectory directory;
  fs::create_directory(directory.path() / "folder.sdl");
  const fs::path scene = directory.path() / "scene.sdl";
  // A directory, and a file of /proc (which claims 0 bytes and may not seek): either an error
  // at the `include` (or, where the file is read, one located inside it), never an unlocated one.
  for (const std::string& text : {std::string("sphere\ninclude \"folder.sdl\""),
                                  std::string("sphere\ninclude \"/proc/self/mem\""),
                                  std::string("sphere\ninclude \"/proc/self/status\"")}) {
    SCOPED_TRACE(text);
    try {
      run(text, {}, scene.string());
      ADD_FAILURE() << "no error";
    } catch (const SourceError& error) {
      const SourceLocation& where = error.diagnostic().location;
      ASSERT_NE(where.file, nullptr) << error.what();
      EXPECT_GT(where.line, 0u) << error.what();
      if (where.file->name == scene.string()) {
        EXPECT_EQ(where.line, 2u) << error.what();
      }
    }
  }
}

}  // namespace
}  // namespace hillray
