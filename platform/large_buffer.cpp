#include "platform/large_buffer.hpp"

#include <sys/mman.h>

#include <cstdint>

namespace hillray::platform {
namespace {

constexpr std::size_t hugePage = hugePageBytes;

std::size_t mappedLength(std::size_t bytes) { return (bytes + hugePage - 1) / hugePage * hugePage; }

}  // namespace

void* allocateLargeBuffer(std::size_t bytes) {
  if (bytes < largeBufferThreshold) return ::operator new(bytes == 0 ? 1 : bytes);
  const std::size_t length = mappedLength(bytes);
  if (length < bytes || length > SIZE_MAX - hugePage) throw std::bad_alloc();
  // One huge page more than needed, then the unaligned head and the tail given back: what is
  // left starts on a 2 MiB boundary, which a huge page needs.
  void* mapped = ::mmap(nullptr, length + hugePage, PROT_READ | PROT_WRITE,
                        MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (mapped == MAP_FAILED) throw std::bad_alloc();
  const auto start = reinterpret_cast<std::uintptr_t>(mapped);
  const std::uintptr_t aligned = (start + hugePage - 1) / hugePage * hugePage;
  if (aligned > start) ::munmap(mapped, aligned - start);
  const std::size_t tail = start + length + hugePage - (aligned + length);
  if (tail > 0) ::munmap(reinterpret_cast<void*>(aligned + length), tail);
  void* buffer = reinterpret_cast<void*>(aligned);
  ::madvise(buffer, length, MADV_HUGEPAGE);  // advice only: without it the pages are small
  return buffer;
}

void releaseLargeBuffer(void* buffer, std::size_t bytes) noexcept {
  if (buffer == nullptr) return;
  if (bytes < largeBufferThreshold) {
    ::operator delete(buffer);
    return;
  }
  ::munmap(buffer, mappedLength(bytes));
}

}  // namespace hillray::platform
