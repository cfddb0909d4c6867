#pragma once
// A fresh directory under the system temporary directory (mkdtemp), removed with all its
// contents when the object goes out of scope. Header-only, for the tests.

#include <filesystem>
#include <iterator>
#include <stdexcept>
#include <string>
#include <system_error>
#include <unistd.h>

namespace hillray::testing_support {

class ScratchDirectory {
 public:
  // The directory is named `prefix` followed by a unique suffix.
  explicit ScratchDirectory(const std::string& prefix = "hillray-test") {
    std::string pattern =
        (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }

  // How many entries the directory holds (not counting those of its subdirectories).
  int entryCount() const {
    return static_cast<int>(std::distance(std::filesystem::directory_iterator(path_),
                                          std::filesystem::directory_iterator()));
  }

 private:
  std::filesystem::path path_;
};

}  // namespace hillray::testing_support
