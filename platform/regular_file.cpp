#include "platform/regular_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace hillray::platform {

namespace fs = std::filesystem;

namespace {

fs::file_type typeOfMode(mode_t mode) {
  if (S_ISREG(mode)) return fs::file_type::regular;
  if (S_ISDIR(mode)) return fs::file_type::directory;
  if (S_ISFIFO(mode)) return fs::file_type::fifo;
  if (S_ISCHR(mode)) return fs::file_type::character;
  if (S_ISBLK(mode)) return fs::file_type::block;
  if (S_ISSOCK(mode)) return fs::file_type::socket;
  if (S_ISLNK(mode)) return fs::file_type::symlink;
  return fs::file_type::unknown;
}

}  // namespace

std::string_view fileKindName(fs::file_type type) {
  switch (type) {
    case fs::file_type::regular: return "a regular file";
    case fs::file_type::directory: return "a directory";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::socket: return "a socket";
    case fs::file_type::symlink: return "a symbolic link";
    default: break;
  }
  return "a file of unknown kind";
}

RegularFile::RegularFile(const fs::path& path) {
  descriptor_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (descriptor_ < 0) throw FileReadError(std::strerror(errno));
  struct stat status {};
  if (::fstat(descriptor_, &status) != 0) {
    const int reason = errno;
    ::close(descriptor_);
    throw FileReadError(std::strerror(reason));
  }
  if (!S_ISREG(status.st_mode)) {
    ::close(descriptor_);
    throw FileReadError("it is " + std::string(fileKindName(typeOfMode(status.st_mode))) +
                        ", not a regular file");
  }
  size_ = static_cast<std::uint64_t>(status.st_size);
}

RegularFile::~RegularFile() { ::close(descriptor_); }

std::string RegularFile::readAll(std::size_t maxBytes) const {
  std::string bytes;
  // The size said, plus one byte to see the end (or a file that grew); at least a block.
  constexpr std::size_t minimumRead = 4096;
  std::size_t capacity = static_cast<std::size_t>(std::min<std::uint64_t>(size_, maxBytes)) + 1;
  capacity = std::max(capacity, minimumRead);
  std::size_t done = 0;
  for (;;) {
    if (done == bytes.size()) {
      if (done > maxBytes) {
        throw FileReadError("it holds more than " + std::to_string(maxBytes) + " bytes");
      }
      bytes.resize(std::max(capacity, std::min(bytes.size() * 2, maxBytes + 1)));
    }
    const ssize_t got = ::pread(descriptor_, bytes.data() + done, bytes.size() - done, static_cast<off_t>(done));
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw FileReadError(std::strerror(errno));
    if (got == 0) break;
    done += static_cast<std::size_t>(got);
  }
  if (done > maxBytes) throw FileReadError("it holds more than " + std::to_string(maxBytes) + " bytes");
  bytes.resize(done);
  return bytes;
}

}  // namespace hillray::platform
