#include "platform/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>

namespace hillray::platform {
namespace {

namespace fs = std::filesystem;

// Distinguishes the temporary files of concurrent writes within one process; the process id
// distinguishes processes.
std::atomic<unsigned> temporaryCounter{0};

fs::path temporaryPathFor(const fs::path& target) {
  const std::string name = "." + target.filename().string() + ".tmp-" +
                           std::to_string(::getpid()) + "-" +
                           std::to_string(temporaryCounter.fetch_add(1)) +
                           target.extension().string();
  return target.parent_path() / name;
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

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

}  // namespace

void writeFileAtomically(const fs::path& path,
                         const std::function<void(const fs::path& temporary)>& write) {
  const fs::path temporary = temporaryPathFor(path);
  TemporaryFileGuard guard(temporary);
  write(temporary);
  std::error_code renameError;
  fs::rename(temporary, path, renameError);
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
