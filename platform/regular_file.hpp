#pragma once
// Opening a file to read it, refusing anything but a regular file by its kind: a FIFO (which
// would wait for a writer, or never end), a device (/dev/zero never ends, /dev/tty waits for a
// key), a directory or a socket. The one way hillray opens a file it reads as input.
//
// The kind is checked on the open descriptor (fstat), not only by an earlier stat of the path,
// so a path swapped for a FIFO in between is refused too; and the file is opened with
// O_NONBLOCK, so that opening a FIFO does not itself wait for a writer before it can be refused.
// (O_NONBLOCK means nothing to reads of a regular file.)

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hillray::platform {

// "a directory", "a FIFO", "a character device", "a block device", "a socket", "a symbolic
// link" (when not followed), "a regular file"; "a file of unknown kind" otherwise.
std::string_view fileKindName(std::filesystem::file_type type);

// Why a file could not be opened or read. what() is the reason alone ("No such file or
// directory", "it is a FIFO, not a regular file"): callers say which file, and what for.
class FileReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RegularFile {
 public:
  // Opens `path` read-only (O_NONBLOCK, O_CLOEXEC) and checks it is a regular file; throws
  // FileReadError.
  explicit RegularFile(const std::filesystem::path& path);
  ~RegularFile();
  RegularFile(const RegularFile&) = delete;
  RegularFile& operator=(const RegularFile&) = delete;

  int descriptor() const { return descriptor_; }
  // The size fstat gave at opening (a file of /proc says 0 and has bytes: readAll reads on).
  std::uint64_t size() const { return size_; }

  // Every byte from the start to the end of the file, however many the size said; throws
  // FileReadError on a read error, or when the file holds more than `maxBytes` (bytes past
  // it are not read).
  std::string readAll(std::size_t maxBytes) const;

 private:
  int descriptor_ = -1;
  std::uint64_t size_ = 0;
};

}  // namespace hillray::platform
