#pragma once
// Running the `hillray` binary as a user does, in a directory of its own, for the CLI tests:
// the fixture the CLI tests share, on the tests' shared support (tests/support).

#include "tests/support/command_runner.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace hillray::cli_test {

namespace fs = std::filesystem;
using testing_support::CommandResult;
using testing_support::readFile;

class CliTest : public ::testing::Test {
 protected:
  // Writes `text` as `name` in the test directory (making its folders); returns its path.
  fs::path write(const std::string& name, const std::string& text) {
    return testing_support::writeFile(directory_ / name, text);
  }

  // Runs hillray with `arguments` (already shell-quoted where needed) in the test directory;
  // `prefix` is put before the command ("NO_COLOR=1 ").
  CommandResult hillray(const std::string& arguments, const std::string& prefix = "") {
    testing_support::CommandOptions options = commandOptions_;
    options.prefix = prefix;
    return testing_support::runHillray(arguments, options);
  }

  // A fresh directory for each test, removed with all it holds after the test.
  testing_support::ScratchDirectory scratch_{"hillray-cli-test"};
  const fs::path directory_ = scratch_.path();
  // How hillray() runs it there (a fixture may set a time limit or stdin from /dev/null).
  testing_support::CommandOptions commandOptions_{directory_};
};

inline bool povrayInstalled() { return testing_support::programInstalled("povray"); }

// A small scene with a light, a camera and two objects.
inline const char* const tinyScene =
    "camera { eye 0 0 6 look 0 0 0 }\n"
    "light 4 5 6 1 1 1\n"
    "push translate -1.5 0 0 cube pop\n"
    "push translate 1.5 0 0 sphere pop\n";

}  // namespace hillray::cli_test
