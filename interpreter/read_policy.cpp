#include "interpreter/read_policy.hpp"

#include <algorithm>
#include <system_error>

namespace hillray {

namespace fs = std::filesystem;

namespace {

// Whether `path` is `directory` or lies under it, comparing whole components (so /a/bc is not
// under /a/b). Both are resolved, hence absolute and normal.
bool isUnder(const fs::path& path, const fs::path& directory) {
  auto p = path.begin();
  for (auto d = directory.begin(); d != directory.end(); ++d, ++p) {
    if (d->empty()) continue;  // a trailing separator's empty last component
    if (p == path.end() || *p != *d) return false;
  }
  return true;
}

}  // namespace

fs::path resolvedPath(const fs::path& path) {
  std::error_code error;
  fs::path absolute = fs::absolute(path, error);
  if (error) absolute = path;
  fs::path resolved = fs::weakly_canonical(absolute, error);
  if (error) return absolute.lexically_normal();
  return resolved;
}

ReadPolicy::ReadPolicy(bool unrestricted, std::vector<fs::path> directories)
    : unrestricted_(unrestricted), directories_(std::move(directories)) {}

ReadPolicy ReadPolicy::unrestricted() { return ReadPolicy(true, {}); }

ReadPolicy ReadPolicy::under(const std::vector<fs::path>& directories) {
  std::vector<fs::path> resolved;
  for (const fs::path& directory : directories) {
    std::error_code error;
    const fs::path canonical = fs::canonical(directory.empty() ? fs::path(".") : directory, error);
    if (error || !fs::is_directory(canonical, error)) continue;
    if (std::find(resolved.begin(), resolved.end(), canonical) == resolved.end()) resolved.push_back(canonical);
  }
  return ReadPolicy(false, std::move(resolved));
}

ReadPolicy ReadPolicy::forScene(const fs::path& sceneDirectory, const std::vector<fs::path>& searchDirectories,
                                const ReadAccess& access) {
  if (access.unrestricted) return unrestricted();
  std::vector<fs::path> directories{sceneDirectory};
  directories.insert(directories.end(), searchDirectories.begin(), searchDirectories.end());
  directories.push_back(fs::path("."));  // the current directory
  directories.insert(directories.end(), access.allowedDirectories.begin(), access.allowedDirectories.end());
  return under(directories);
}

bool ReadPolicy::mayRead(const fs::path& resolved) const {
  if (unrestricted_) return true;
  return std::any_of(directories_.begin(), directories_.end(),
                     [&](const fs::path& directory) { return isUnder(resolved, directory); });
}

}  // namespace hillray
