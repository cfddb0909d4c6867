#pragma once
// Storage for a mesh reader's large arrays reserved with its whole 2 MiB pages offered to the
// kernel for transparent huge pages (an advice, as platform/large_buffer.hpp's and the file
// bytes' in mesh_text.cpp): an array written once by a reader takes one page fault per 2 MiB
// instead of one per 4 KiB where the kernel gives huge pages, and on this project's machine
// the first touch of a fresh 4 KiB page costs about 10 us. The same elements either way.

#include "platform/large_buffer.hpp"

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hillray {

// v.reserve(n), then the whole huge pages of the reserved storage advised.
template <class T>
void reserveInHugePages(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  if (n == 0) return;
  constexpr std::uintptr_t hugePage = platform::hugePageBytes;
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t first = (begin + hugePage - 1) / hugePage * hugePage;
  const std::uintptr_t last = (begin + n * sizeof(T)) / hugePage * hugePage;
#ifdef MADV_HUGEPAGE
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#endif
}

}  // namespace hillray
