#pragma once
// Running the `hillray` binary as a user does, in a directory of its own, for the CLI tests.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace hillray::cli_test {

namespace fs = std::filesystem;

struct CommandResult {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() /
                 ("hillray-cli-test-" + std::to_string(getpid()) + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path path = directory_ / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // Runs hillray with `arguments` (already shell-quoted where needed) in the test directory;
  // `environment` is put before the command ("NO_COLOR=1 ").
  CommandResult hillray(const std::string& arguments, const std::string& environment = "") {
    const fs::path out = directory_ / "stdout.txt";
    const fs::path err = directory_ / "stderr.txt";
    const std::string command = "cd '" + directory_.string() + "' && " + environment + "'" HILLRAY_BINARY "' " +
                                arguments + " >'" + out.string() + "' 2>'" + err.string() + "'";
    const int raw = std::system(command.c_str());
    CommandResult run;
    run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    run.out = readFile(out);
    run.err = readFile(err);
    fs::remove(out);
    fs::remove(err);
    return run;
  }

  fs::path directory_;
};

inline bool povrayInstalled() { return std::system("command -v povray >/dev/null 2>&1") == 0; }

// A small scene with a light, a camera and two objects.
inline const char* const tinyScene =
    "camera { eye 0 0 6 look 0 0 0 }\n"
    "light 4 5 6 1 1 1\n"
    "push translate -1.5 0 0 cube pop\n"
    "push translate 1.5 0 0 sphere pop\n";

}  // namespace hillray::cli_test
