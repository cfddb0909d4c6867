#include "platform/file_watcher.hpp"

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace hillray::platform {

namespace fs = std::filesystem;

namespace {

constexpr std::uint32_t watchedEvents =
    IN_CLOSE_WRITE | IN_MODIFY | IN_CREATE | IN_MOVED_TO | IN_DELETE | IN_MOVED_FROM | IN_ATTRIB;

fs::path normalised(const fs::path& path) {
  std::error_code error;
  const fs::path absolute = fs::absolute(path, error);
  return (error ? path : absolute).lexically_normal();
}

}  // namespace

FileWatcher::FileWatcher() : fd_(inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {
  if (fd_ < 0) throw std::runtime_error(std::string("cannot watch files (inotify): ") + std::strerror(errno));
}

FileWatcher::~FileWatcher() { close(fd_); }

void FileWatcher::watch(const std::vector<fs::path>& files) {
  std::set<fs::path> wanted;
  for (const fs::path& file : files) {
    wanted.insert(normalised(file));
    std::error_code error;
    if (fs::is_symlink(file, error)) {
      const fs::path target = fs::canonical(file, error);
      if (!error) wanted.insert(target);
    }
  }
  std::set<fs::path> directories;
  for (const fs::path& file : wanted) directories.insert(file.parent_path());

  for (auto it = directories_.begin(); it != directories_.end();) {
    if (directories.count(it->second) == 0) {
      inotify_rm_watch(fd_, it->first);
      it = directories_.erase(it);
    } else {
      directories.erase(it->second);  // already watched
      ++it;
    }
  }
  for (const fs::path& directory : directories) {
    const int wd = inotify_add_watch(fd_, directory.c_str(), watchedEvents | IN_ONLYDIR);
    if (wd >= 0) directories_[wd] = directory;
  }
  files_ = std::move(wanted);
}

bool FileWatcher::waitForChange(std::chrono::milliseconds timeout) {
  pollfd wait{fd_, POLLIN, 0};
  const int ready = poll(&wait, 1, static_cast<int>(timeout.count()));
  if (ready <= 0) return false;  // timeout, or a signal (EINTR)
  bool changed = false;
  alignas(inotify_event) std::array<char, 16384> buffer;
  for (;;) {
    const ssize_t length = read(fd_, buffer.data(), buffer.size());
    if (length <= 0) break;  // EAGAIN: drained
    for (ssize_t offset = 0; offset < length;) {
      const auto* event = reinterpret_cast<const inotify_event*>(buffer.data() + offset);
      offset += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
      if (event->len == 0) continue;
      const auto directory = directories_.find(event->wd);
      if (directory == directories_.end()) continue;
      if (files_.count(directory->second / event->name) != 0) changed = true;
    }
  }
  return changed;
}

}  // namespace hillray::platform
