#pragma once
// The shared libraries an ELF file names in its dynamic section (its DT_NEEDED entries, what
// the dynamic loader binds at start-up, `readelf -d`), read from the file's bytes: for the
// tests that keep large libraries out of hillray's start-up (docs/performance.md).

#include <elf.h>

#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace hillray::testing_support {

// The DT_NEEDED names in order, from a 64-bit little-endian ELF file's bytes; none when the
// bytes are not one or have no dynamic section (or it does not fit in them).
inline std::optional<std::vector<std::string>> neededLibraries(const std::string& elf) {
  const auto fits = [&](std::uint64_t offset, std::uint64_t size) {
    return offset <= elf.size() && size <= elf.size() - offset;
  };
  Elf64_Ehdr header;
  if (!fits(0, sizeof header)) return std::nullopt;
  std::memcpy(&header, elf.data(), sizeof header);
  if (std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0 || header.e_ident[EI_CLASS] != ELFCLASS64 ||
      header.e_ident[EI_DATA] != ELFDATA2LSB || header.e_shentsize != sizeof(Elf64_Shdr)) {
    return std::nullopt;
  }
  const auto section = [&](unsigned index) -> std::optional<Elf64_Shdr> {
    Elf64_Shdr entry;
    const std::uint64_t at = header.e_shoff + std::uint64_t{index} * sizeof entry;
    if (index >= header.e_shnum || !fits(at, sizeof entry)) return std::nullopt;
    std::memcpy(&entry, elf.data() + at, sizeof entry);
    return entry;
  };
  for (unsigned index = 0; index < header.e_shnum; ++index) {
    const std::optional<Elf64_Shdr> dynamic = section(index);
    if (!dynamic) return std::nullopt;
    if (dynamic->sh_type != SHT_DYNAMIC) continue;
    const std::optional<Elf64_Shdr> strings = section(dynamic->sh_link);
    if (!strings || !fits(dynamic->sh_offset, dynamic->sh_size) || !fits(strings->sh_offset, strings->sh_size)) {
      return std::nullopt;
    }
    std::vector<std::string> needed;
    for (std::uint64_t at = 0; at + sizeof(Elf64_Dyn) <= dynamic->sh_size; at += sizeof(Elf64_Dyn)) {
      Elf64_Dyn entry;
      std::memcpy(&entry, elf.data() + dynamic->sh_offset + at, sizeof entry);
      if (entry.d_tag == DT_NULL) break;
      if (entry.d_tag != DT_NEEDED) continue;
      if (entry.d_un.d_val >= strings->sh_size) return std::nullopt;
      const char* name = elf.data() + strings->sh_offset + entry.d_un.d_val;
      needed.emplace_back(name, strnlen(name, strings->sh_size - entry.d_un.d_val));
    }
    return needed;
  }
  return std::nullopt;
}

}  // namespace hillray::testing_support
