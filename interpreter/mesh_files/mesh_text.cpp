#include "interpreter/mesh_files/mesh_text.hpp"

#include "interpreter/mesh_files/mesh_limits.hpp"
#include "interpreter/mesh_files/text_chunks.hpp"
#include "platform/regular_file.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <new>
#include <optional>
#include <sys/mman.h>
#include <unistd.h>

namespace hillray {

namespace {

[[noreturn]] void fail(const SourceLocation* where, std::string message) {
  Diagnostic d;
  d.severity = Severity::error;
  if (where) d.location = *where;
  d.message = std::move(message);
  throw SourceError(std::move(d));
}

// Parts of the file each thread reads at least (smaller files are read by one).
constexpr std::size_t minimumPartBytes = std::size_t{8} << 20;

}  // namespace

// Anonymous memory of the file's size, asked for as huge pages where the system has them
// (fewer page faults; an advice, not a requirement).
struct MeshText::Bytes {
  explicit Bytes(std::size_t size) : size(size) {
    if (size == 0) return;
    void* p = ::mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    data = static_cast<char*>(p);
#ifdef MADV_HUGEPAGE
    ::madvise(p, size, MADV_HUGEPAGE);
#endif
  }
  ~Bytes() {
    if (data) ::munmap(data, size);
  }
  Bytes(const Bytes&) = delete;
  Bytes& operator=(const Bytes&) = delete;

  char* data = nullptr;
  std::size_t size = 0;
};

MeshText::MeshText(std::shared_ptr<const SourceFile> file)
    : name_(file ? file->name : std::string()), text_(file ? std::string_view(file->text) : std::string_view()),
      file_(std::move(file)) {}

MeshText::MeshText(std::string name, std::shared_ptr<const Bytes> bytes)
    : name_(std::move(name)), bytes_(std::move(bytes)), text_(bytes_->data ? bytes_->data : "", bytes_->size) {}

const std::shared_ptr<const SourceFile>& MeshText::sourceFile() const {
  if (!file_) {
    auto file = std::make_shared<SourceFile>();
    file->name = name_;
    file->text = std::string(text_);
    file_ = std::move(file);
  }
  return file_;
}

SourceLocation MeshText::locate(std::size_t offset) const { return locateOffset(*sourceFile(), offset); }

MeshText MeshText::read(const std::filesystem::path& path, const std::string& shownName, const SourceLocation* where) {
  // Refuses a FIFO, a device or a directory by kind, without blocking (platform/regular_file.hpp).
  std::optional<platform::RegularFile> file;
  try {
    file.emplace(path);
  } catch (const platform::FileReadError& error) {
    fail(where, "cannot read the mesh file '" + shownName + "': " + error.what());
  }
  const int descriptor = file->descriptor();
  const std::uint64_t size = file->size();
  if (size > limits::maxMeshFileBytes)
    fail(where, "mesh file '" + shownName + "' is " + std::to_string(size) +
                    " bytes; hillray reads mesh files of at most " + std::to_string(limits::maxMeshFileBytes) +
                    " bytes");

  auto bytes = std::make_shared<Bytes>(static_cast<std::size_t>(size));
  MeshChunking chunking;
  const std::size_t parts =
      std::max<std::size_t>(1, std::min<std::size_t>(chunkThreads(chunking, SIZE_MAX), size / minimumPartBytes));
  std::atomic<int> error{0};
  std::atomic<bool> shorter{false};
  forEachChunk(parts, chunkThreads(chunking, parts), [&](std::size_t part) {
    const std::size_t begin = size / parts * part, end = part + 1 == parts ? size : size / parts * (part + 1);
    for (std::size_t done = begin; done < end;) {
      const ssize_t got = ::pread(descriptor, bytes->data + done, end - done, static_cast<off_t>(done));
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) {
        error = errno;
        return;
      }
      if (got == 0) {
        shorter = true;
        return;
      }
      done += static_cast<std::size_t>(got);
    }
  });
  if (error != 0) fail(where, "cannot read the mesh file '" + shownName + "': " + std::strerror(error));
  if (shorter)
    fail(where, "the mesh file '" + shownName + "' became shorter while it was read (it was " +
                    std::to_string(size) + " bytes)");
  return MeshText(shownName, std::move(bytes));
}

}  // namespace hillray
