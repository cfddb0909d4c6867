#pragma once
// What the kernel says of the memory mapping that holds an address: for the tests that check a
// buffer was advised for huge pages (large buffers, the PNG writer's compressor memory).

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

namespace hillray::testing_support {

// The VmFlags line of the mapping of /proc/self/smaps that holds `address`, or "" if none does.
inline std::string mappingFlags(const void* address) {
  const auto at = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t start = 0, end = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> start >> dash >> end && dash == '-') {
      inside = start <= at && at < end;
      continue;
    }
    if (inside && line.rfind("VmFlags:", 0) == 0) return line;
  }
  return "";
}

}  // namespace hillray::testing_support
