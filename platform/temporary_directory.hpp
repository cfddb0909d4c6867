#pragma once
// A new directory of one's own, removed with everything in it when the object goes out of
// scope: the one way hillray makes and cleans up scratch space.

#include <filesystem>
#include <string_view>

namespace hillray::platform {

class TemporaryDirectory {
 public:
  // Creates `parent/<prefix>XXXXXX` (an empty parent: the current directory) with a unique
  // suffix, readable only by the user (mkdtemp).
  // Throws std::runtime_error "cannot create a temporary directory in 'PARENT': why".
  TemporaryDirectory(const std::filesystem::path& parent, std::string_view prefix);
  // Under the system's temporary directory ($TMPDIR, else /tmp).
  explicit TemporaryDirectory(std::string_view prefix);
  // Removes the directory and its contents; errors are ignored (never throws).
  ~TemporaryDirectory();

  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;

  // Absolute.
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace hillray::platform
