#include "platform/module_loader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>

namespace hillray::platform {

namespace fs = std::filesystem;

std::vector<fs::path> moduleCandidates(const ModuleLocation& location) {
  if (const char* chosen = std::getenv(location.environmentVariable); chosen && *chosen) {
    return {fs::path(chosen)};
  }
  const fs::path built(location.builtPath);
  std::vector<fs::path> paths;
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path directory = executable.parent_path();
    paths.push_back((directory / location.installDirectoryFromExecutable / built.filename()).lexically_normal());
    paths.push_back(directory / built.filename());
  }
  if (std::find(paths.begin(), paths.end(), built) == paths.end()) paths.push_back(built);
  return paths;
}

const void* openModule(const ModuleLocation& location, unsigned abi, ModuleTableType type) {
  std::string failures;
  for (const fs::path& path : moduleCandidates(location)) {
    if (!failures.empty()) failures += "; ";
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | (location.global ? RTLD_GLOBAL : RTLD_LOCAL));
    if (!handle) {
      const char* why = ::dlerror();
      failures += why ? why : path.string() + ": cannot be loaded";
      continue;
    }
    void* entry = ::dlsym(handle, location.entry);
    const void* table = entry ? type.callEntry(entry) : nullptr;
    std::string rejected;
    if (!table) {
      rejected = path.string() + ": no " + location.entry + " table";
    } else if (const unsigned found = type.abiOf(table); found != abi) {
      rejected = path.string() + ": interface version " + std::to_string(found) + ", expected " +
                 std::to_string(abi);
    }
    if (!rejected.empty()) {
      // Closed again: a module's entry only returns its static table, so nothing of the
      // rejected module has run, and its libraries (opened RTLD_GLOBAL for MPI) must not stay
      // in the global scope, where the next candidate's symbols would bind to them.
      ::dlclose(handle);
      failures += rejected;
      continue;
    }
    // The module taken is never closed: the libraries behind it register exit handlers and
    // keep global state.
    return table;
  }
  throw std::runtime_error(std::string(location.library) + ", which " + location.purpose +
                           ", is not available: cannot load its module (" + failures + ")");
}

}  // namespace hillray::platform
