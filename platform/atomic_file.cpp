#include "platform/atomic_file.hpp"

#include "platform/interrupt.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

namespace hillray::platform {
namespace {

namespace fs = std::filesystem;

// Distinguishes the temporary files of concurrent writes within one process; the process id
// distinguishes processes.
std::atomic<unsigned> temporaryCounter{0};

// Linux's own bound on the links one lookup follows (ELOOP).
constexpr int maxSymlinkHops = 40;

// `directory/.NAME.tmp-<pid>-<n>EXTENSION`.
fs::path temporaryPath(const fs::path& directory, const std::string& name, const fs::path& extension) {
  return directory / ("." + name + ".tmp-" + std::to_string(::getpid()) + "-" +
                      std::to_string(temporaryCounter.fetch_add(1)) + extension.string());
}

// What `path` names once every symbolic link on its last component is followed (a link to a
// link included; a relative link is relative to the link's directory). A link to nothing
// names the file it would create.
fs::path followLinks(fs::path path) {
  for (int hop = 0; hop < maxSymlinkHops; ++hop) {
    std::error_code error;
    if (!fs::is_symlink(fs::symlink_status(path, error))) return path;
    const fs::path link = fs::read_symlink(path, error);
    if (error) throw std::runtime_error("cannot read the symbolic link '" + path.string() + "': " + error.message());
    path = link.is_absolute() ? link : path.parent_path() / link;
  }
  throw std::runtime_error("'" + path.string() + "': " + std::strerror(ELOOP));
}

// Removes the temporary file unless released; never throws.
class TemporaryFileGuard {
 public:
  explicit TemporaryFileGuard(fs::path path) : path_(std::move(path)) {}
  ~TemporaryFileGuard() {
    if (!released_) {
      std::error_code ignored;
      fs::remove(path_, ignored);
    }
  }
  TemporaryFileGuard(const TemporaryFileGuard&) = delete;
  TemporaryFileGuard& operator=(const TemporaryFileGuard&) = delete;
  void release() { released_ = true; }

 private:
  fs::path path_;
  bool released_ = false;
};

// SIGINT and SIGTERM wait while a file is written (platform/interrupt.hpp), so that neither
// can leave a temporary file behind: one that arrives meanwhile is raised again once the
// write is over (its temporary renamed or removed), and then does what it would have done.
// Inside an outer InterruptScope (a render, which polls the request itself) it only sets the
// request again.
class SignalsWaitForTheWrite {
 public:
  SignalsWaitForTheWrite() : scope_(std::in_place), alreadyRequested_(scope_->requested()) {}
  ~SignalsWaitForTheWrite() {
    const int arrived = !alreadyRequested_ && scope_->requested() ? scope_->signal() : 0;
    scope_.reset();  // the handlers that were there before, when this scope was the outermost
    if (arrived != 0) std::raise(arrived);
  }
  SignalsWaitForTheWrite(const SignalsWaitForTheWrite&) = delete;
  SignalsWaitForTheWrite& operator=(const SignalsWaitForTheWrite&) = delete;

 private:
  std::optional<InterruptScope> scope_;
  bool alreadyRequested_;
};

class FileDescriptor {
 public:
  explicit FileDescriptor(int descriptor) : descriptor_(descriptor) {}
  ~FileDescriptor() {
    if (descriptor_ >= 0) ::close(descriptor_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return descriptor_; }
  // Closes it, reporting what close() says (a write-back error shows here on some devices).
  int close() {
    const int result = ::close(descriptor_);
    descriptor_ = -1;
    return result;
  }

 private:
  int descriptor_;
};

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

[[noreturn]] void throwErrno(const std::string& what) {
  throw std::runtime_error(what + ": " + std::strerror(errno));
}

// Copies the finished temporary file into `target`, a device or a FIFO, opened as it is (not
// created, not truncated, not replaced). A FIFO nobody reads is an error, not a wait.
void copyInto(const fs::path& temporary, const fs::path& target) {
  const FileDescriptor in(::open(temporary.c_str(), O_RDONLY | O_CLOEXEC));
  if (in.get() < 0) throwErrno("cannot read back temporary file '" + temporary.string() + "'");
  FileDescriptor out(::open(target.c_str(), O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (out.get() < 0) {
    if (errno == ENXIO) throw std::runtime_error("no process is reading the FIFO or socket");
    throwErrno("cannot open it");
  }
  // Blocking writes from here on: a reader that is slow is waited for.
  const int flags = ::fcntl(out.get(), F_GETFL);
  if (flags < 0 || ::fcntl(out.get(), F_SETFL, flags & ~O_NONBLOCK) < 0) throwErrno("cannot open it");
  char buffer[1 << 16];
  while (true) {
    const ssize_t got = ::read(in.get(), buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throwErrno("cannot read back temporary file '" + temporary.string() + "'");
    if (got == 0) break;
    for (ssize_t done = 0; done < got;) {
      const ssize_t put = ::write(out.get(), buffer + done, static_cast<size_t>(got - done));
      if (put < 0 && errno == EINTR) continue;
      if (put < 0) throwErrno("cannot write it");
      done += put;
    }
  }
  if (out.close() != 0) throwErrno("cannot write it");
}

}  // namespace

void writeFileAtomically(const fs::path& path,
                         const std::function<void(const fs::path& temporary)>& write) {
  // What the name opens, every link followed by the system (so /dev/stdout, a link into
  // /proc/self/fd, is whatever the standard output is).
  std::error_code statusError;
  const fs::file_status status = fs::status(path, statusError);
  if (fs::is_directory(status)) throw std::runtime_error("it is a directory");
  const SignalsWaitForTheWrite signalsWait;
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    // A device or a FIFO cannot be replaced (and must not be: -o /dev/stdout): the file is
    // made in the temporary directory and copied into it.
    std::error_code error;
    fs::path directory = fs::temp_directory_path(error);
    if (error) directory = "/tmp";
    const fs::path temporary = temporaryPath(directory, "hillray-" + path.filename().string(), path.extension());
    const TemporaryFileGuard guard(temporary);
    write(temporary);
    copyInto(temporary, path);
    return;
  }
  // A regular file, or none yet: replaced (or made) by a rename in its own directory; through
  // a symbolic link, the file it points to is, and the link stays.
  const fs::path target = followLinks(path);
  const fs::path temporary = temporaryPath(target.parent_path(), target.filename().string(), path.extension());
  TemporaryFileGuard guard(temporary);
  write(temporary);
  std::error_code renameError;
  fs::rename(temporary, target, renameError);
  if (renameError) {
    throw std::runtime_error("cannot rename temporary file '" + temporary.string() +
                             "' onto it: " + renameError.message());
  }
  guard.release();
}

void writeTextFileAtomically(const fs::path& path, std::string_view text) {
  try {
    writeFileAtomically(path, [&](const fs::path& temporary) {
      std::unique_ptr<std::FILE, FileCloser> file(std::fopen(temporary.c_str(), "wb"));
      if (!file) throw std::runtime_error(std::strerror(errno));
      if (std::fwrite(text.data(), 1, text.size(), file.get()) != text.size() ||
          std::fflush(file.get()) != 0) {
        throw std::runtime_error(std::strerror(errno));
      }
      if (std::fclose(file.release()) != 0) throw std::runtime_error(std::strerror(errno));
    });
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot write '" + path.string() + "': " + e.what());
  }
}

}  // namespace hillray::platform
