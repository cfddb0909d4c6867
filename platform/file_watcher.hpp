#pragma once
// Waiting for files to change (Linux inotify). Each file is watched through its directory, not
// itself: editors save by writing a new file and renaming it over the old one, which a watch on
// the old file's inode would never see. An event counts when it names a watched file: written
// and closed, modified, created, moved there, or deleted (a file deleted and then written
// anew is seen twice; callers wait for the changes to settle).

#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <vector>

namespace hillray::platform {

class FileWatcher {
 public:
  FileWatcher();  // throws std::runtime_error if inotify is not available
  ~FileWatcher();
  FileWatcher(const FileWatcher&) = delete;
  FileWatcher& operator=(const FileWatcher&) = delete;

  // Watches exactly `files` from now on (and, for a symbolic link, the file it names).
  // Directories that do not exist are skipped.
  void watch(const std::vector<std::filesystem::path>& files);

  // The files watched, absolute and normalised.
  const std::set<std::filesystem::path>& files() const { return files_; }

  // Waits up to `timeout` for an event on a watched file; true if one came (every event
  // already queued is consumed). Returns early, false, when a signal interrupts the wait.
  bool waitForChange(std::chrono::milliseconds timeout);

 private:
  int fd_ = -1;
  std::map<int, std::filesystem::path> directories_;  // watch descriptor -> directory
  std::set<std::filesystem::path> files_;
};

}  // namespace hillray::platform
