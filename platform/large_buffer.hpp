#pragma once
// Memory for buffers that are filled once and dropped whole: a frame's pixels
// (image/image.hpp), an image file's samples (image/image_files.hpp). From half a megabyte on,
// the buffer is a mapping of its own, aligned to 2 MiB and offered to the kernel for
// transparent huge pages (madvise MADV_HUGEPAGE), so that filling it takes one page fault per
// 2 MiB instead of one per 4 KiB. On the project's machine (a virtual machine) the first touch
// of a small page costs about 10 us; a huge page, the kernel's clearing of 2 MiB included,
// about 0.2-0.3 ms, as much as 20-30 small pages. A 640x480 frame of double colours (7.4 MB)
// took 1800 faults and about 7 ms of CPU time to fill in small pages, against about 1 ms in
// huge pages; the 8-bit samples of the same frame (0.9 MB, 225 small pages) 2.2-3.4 ms against
// 0.15-0.3 ms. The threshold is a quarter of a huge page: a buffer there holds at most four
// times its size in memory (a mapping is whole huge pages), and is well past the 20-30 small
// pages where a huge page costs less. Where the kernel gives none (THP off, memory
// fragmented) the mapping is ordinary pages: the same memory, only slower to fill. Smaller
// buffers come from operator new.

#include <cstddef>
#include <new>

namespace hillray::platform {

inline constexpr std::size_t hugePageBytes = std::size_t(2) << 20;  // x86-64's transparent huge page
inline constexpr std::size_t largeBufferThreshold = hugePageBytes / 4;

// `bytes` of memory, aligned for any type; throws std::bad_alloc.
void* allocateLargeBuffer(std::size_t bytes);
// Gives back what allocateLargeBuffer(bytes) returned, with the same `bytes`.
void releaseLargeBuffer(void* buffer, std::size_t bytes) noexcept;

// A standard allocator over allocateLargeBuffer, for std::vector.
template <typename T>
struct LargeBufferAllocator {
  using value_type = T;

  LargeBufferAllocator() = default;
  template <typename U>
  LargeBufferAllocator(const LargeBufferAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(allocateLargeBuffer(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { releaseLargeBuffer(p, n * sizeof(T)); }

  template <typename U>
  bool operator==(const LargeBufferAllocator<U>&) const noexcept { return true; }
};

}  // namespace hillray::platform
