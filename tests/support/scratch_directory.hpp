#pragma once
// A fresh directory under the system temporary directory, removed with all its contents when
// the object goes out of scope (platform::TemporaryDirectory), for the tests.

#include "platform/temporary_directory.hpp"

#include <filesystem>
#include <iterator>
#include <string>

namespace hillray::testing_support {

class ScratchDirectory : public platform::TemporaryDirectory {
 public:
  // The directory is named `prefix` followed by a unique suffix.
  explicit ScratchDirectory(const std::string& prefix = "hillray-test")
      : platform::TemporaryDirectory(prefix + "-") {}

  // How many entries the directory holds (not counting those of its subdirectories).
  int entryCount() const {
    return static_cast<int>(std::distance(std::filesystem::directory_iterator(path()),
                                          std::filesystem::directory_iterator()));
  }
};

}  // namespace hillray::testing_support
