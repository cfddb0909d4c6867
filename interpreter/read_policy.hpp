#pragma once
// Which files a scene may read: so that running a scene one did not write (a student's, an
// upload) cannot read, use or show a file elsewhere on the machine. The rule, as
// docs/language.md ("Files a scene may read") tells users:
//
// A file a scene names (include, mesh, makePixmap, and every statement that names a file:
// interpreter/file_search.hpp) is read only if its resolved path (absolute, every symbolic
// link and `..` followed) lies under one of the allowed directories: the scene file's own
// directory, each -I directory, each HILLRAY_PATH directory, the current directory, and each
// --allow-read directory. `--io unrestricted` lifts the rule.
//
// The allowed directories are themselves resolved once, when the policy is made (a directory
// reached through a symbolic link allows its target); one that does not exist is left out.
//
// What the rule does not cover: another process changing the allowed directories between the
// check and the open (a symbolic link swapped in). Nothing a scene says writes a file, so a
// scene cannot do that itself; the rule is about what the scene says.

#include <filesystem>
#include <vector>

namespace hillray {

// What the command line says about reading.
struct ReadAccess {
  bool unrestricted = false;                              // --io unrestricted
  std::vector<std::filesystem::path> allowedDirectories;  // --allow-read DIR, repeatable
};

class ReadPolicy {
 public:
  // Any file may be read.
  static ReadPolicy unrestricted();
  // Only files under these directories (resolved now; those that do not exist are left out).
  static ReadPolicy under(const std::vector<std::filesystem::path>& directories);
  // The rule for a scene whose file is in `sceneDirectory`: under it, the search directories,
  // the current directory and access.allowedDirectories; or unrestricted.
  static ReadPolicy forScene(const std::filesystem::path& sceneDirectory,
                             const std::vector<std::filesystem::path>& searchDirectories,
                             const ReadAccess& access);

  bool isUnrestricted() const { return unrestricted_; }
  // `resolved` as resolvedPath() gives it.
  bool mayRead(const std::filesystem::path& resolved) const;
  // The allowed directories, resolved, each once (empty when unrestricted).
  const std::vector<std::filesystem::path>& directories() const { return directories_; }

 private:
  ReadPolicy(bool unrestricted, std::vector<std::filesystem::path> directories);

  bool unrestricted_;
  std::vector<std::filesystem::path> directories_;
};

// `path` as the rule sees it: absolute, every symbolic link and `..` followed (in a part that
// does not exist, or cannot be looked at, `..` is taken lexically).
std::filesystem::path resolvedPath(const std::filesystem::path& path);

}  // namespace hillray
