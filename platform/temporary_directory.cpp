#include "platform/temporary_directory.hpp"

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

namespace hillray::platform {

namespace fs = std::filesystem;

TemporaryDirectory::TemporaryDirectory(const fs::path& parent, std::string_view prefix) {
  const fs::path directory = parent.empty() ? fs::path(".") : parent;
  std::string pattern = (fs::absolute(directory) / (std::string(prefix) + "XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error("cannot create a temporary directory in '" + directory.string() +
                             "': " + std::strerror(errno));
  }
  path_ = pattern;
}

TemporaryDirectory::TemporaryDirectory(std::string_view prefix)
    : TemporaryDirectory(fs::temp_directory_path(), prefix) {}

TemporaryDirectory::~TemporaryDirectory() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

}  // namespace hillray::platform
