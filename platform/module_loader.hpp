#pragma once
// A library of hillray's own, built as a MODULE and opened with dlopen the first time it is
// needed, so that a process pays for the shared libraries behind it (OpenImageIO, Open MPI,
// libchafa and glib) only when its job uses them (docs/performance.md, "Start-up").
//
// A module exports one function, `entry`, returning a table of plain C function pointers
// whose first member is `unsigned abi`: nothing but C types crosses the boundary (no
// exceptions, no C++ objects). The entry does nothing but return its static table, so a
// module refused can be closed again. A module is looked for, in order: at $`environmentVariable` if
// that is set and not empty (and nowhere else); where `cmake --install` puts it relative to the
// running executable (/proc/self/exe), PREFIX/lib/hillray/ for PREFIX/bin/hillray; beside the
// executable; where the build put it. An installed hillray so takes its own module before any
// build tree's. The module taken is never closed: it stays loaded until the process ends; a
// candidate refused (no table, another interface version) is closed again at once.

#include <atomic>
#include <filesystem>
#include <mutex>
#include <vector>

namespace hillray::platform {

struct ModuleLocation {
  // The library behind the module and what hillray uses it for, as the error says when the
  // module cannot be loaded: "LIBRARY, which PURPOSE, is not available: ...", e.g.
  // "OpenImageIO" and "hillray uses for formats other than PNG and PPM".
  const char* library;
  const char* purpose;
  const char* environmentVariable;  // e.g. "HILLRAY_OIIO_MODULE"
  const char* builtPath;            // where the build put it (absolute)
  // The installed module's directory relative to the installed executable's, e.g. "../lib/hillray".
  const char* installDirectoryFromExecutable;
  const char* entry;  // the exported function returning the table
  // RTLD_GLOBAL rather than RTLD_LOCAL: for a library that itself dlopens plugins expecting
  // to find its symbols (Open MPI's components).
  bool global = false;
};

// The paths tried, in order.
std::vector<std::filesystem::path> moduleCandidates(const ModuleLocation& location);

// How LazyModule reads a module of its table type: the table the entry symbol returns, and
// the table's interface version.
struct ModuleTableType {
  const void* (*callEntry)(void* entrySymbol);
  unsigned (*abiOf)(const void* table);
};

// Opens the first candidate whose entry returns a table of interface version `abi`, and
// returns that table. Throws std::runtime_error "LIBRARY, which PURPOSE, is not available:
// cannot load its module (PATH: why; PATH: why...)" naming each path tried, if none does.
const void* openModule(const ModuleLocation& location, unsigned abi, ModuleTableType type);

// A module and its table of type Table (whose first member is `unsigned abi`), opened on the
// first call of table() from any thread. Constant-initialised: a LazyModule at namespace
// scope costs nothing at start-up.
template <typename Table>
class LazyModule {
 public:
  constexpr LazyModule(ModuleLocation location, unsigned abi) : location_(location), abi_(abi) {}

  // The table, opening the module if this is the first call; throws as openModule does
  // (and tries again at the next call).
  const Table& table() {
    if (const Table* opened = table_.load(std::memory_order_acquire)) return *opened;
    const std::lock_guard lock(mutex_);
    if (const Table* opened = table_.load(std::memory_order_acquire)) return *opened;
    const auto* opened = static_cast<const Table*>(openModule(location_, abi_, {&callEntry, &abiOf}));
    table_.store(opened, std::memory_order_release);
    return *opened;
  }

  // Whether this process has opened the module (never opens it).
  bool loaded() const { return table_.load(std::memory_order_acquire) != nullptr; }

 private:
  static const void* callEntry(void* entrySymbol) {
    return reinterpret_cast<const Table* (*)()>(entrySymbol)();
  }
  static unsigned abiOf(const void* table) { return static_cast<const Table*>(table)->abi; }

  ModuleLocation location_;
  unsigned abi_;
  std::mutex mutex_;
  std::atomic<const Table*> table_{nullptr};
};

}  // namespace hillray::platform
