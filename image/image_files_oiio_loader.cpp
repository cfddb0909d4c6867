#include "image/image_files_oiio_loader.hpp"

#include "image/image_files_oiio.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#ifndef HILLRAY_OIIO_MODULE_PATH
#error "HILLRAY_OIIO_MODULE_PATH (the module's build location) must be defined"
#endif
#ifndef HILLRAY_OIIO_MODULE_INSTALL_DIRECTORY
#error "HILLRAY_OIIO_MODULE_INSTALL_DIRECTORY (the installed module's directory, relative to the executable's) must be defined"
#endif

namespace hillray::image_files::oiio {
namespace {

namespace fs = std::filesystem;

std::mutex loadMutex;
std::atomic<const HillrayOiioImages*> module{nullptr};

std::vector<fs::path> candidatePaths() {
  if (const char* chosen = std::getenv("HILLRAY_OIIO_MODULE"); chosen && *chosen) {
    return {fs::path(chosen)};
  }
  const fs::path built(HILLRAY_OIIO_MODULE_PATH);
  std::vector<fs::path> paths;
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path directory = executable.parent_path();
    paths.push_back((directory / HILLRAY_OIIO_MODULE_INSTALL_DIRECTORY / built.filename()).lexically_normal());
    paths.push_back(directory / built.filename());
  }
  if (std::find(paths.begin(), paths.end(), built) == paths.end()) paths.push_back(built);
  return paths;
}

// Loads the module, or throws naming each path tried and why it failed.
const HillrayOiioImages& loadedModule() {
  if (const HillrayOiioImages* table = module.load(std::memory_order_acquire)) return *table;
  const std::lock_guard lock(loadMutex);
  if (const HillrayOiioImages* table = module.load(std::memory_order_acquire)) return *table;

  std::string failures;
  for (const fs::path& path : candidatePaths()) {
    if (!failures.empty()) failures += "; ";
    // Never closed: OpenImageIO registers exit handlers and keeps global state.
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = ::dlerror();
      failures += why ? why : path.string() + ": cannot be loaded";
      continue;
    }
    auto entry = reinterpret_cast<HillrayOiioImagesEntry>(::dlsym(handle, HILLRAY_OIIO_IMAGES_ENTRY));
    const HillrayOiioImages* table = entry ? entry() : nullptr;
    if (!table) {
      failures += path.string() + ": no " HILLRAY_OIIO_IMAGES_ENTRY " table";
      continue;
    }
    if (table->abi != HILLRAY_OIIO_IMAGES_ABI) {
      failures += path.string() + ": interface version " + std::to_string(table->abi) +
                  ", expected " + std::to_string(HILLRAY_OIIO_IMAGES_ABI);
      continue;
    }
    module.store(table, std::memory_order_release);
    return *table;
  }
  throw std::runtime_error(
      "OpenImageIO, which hillray uses for formats other than PNG and PPM, is not available: "
      "cannot load its module (" + failures + ")");
}

int typeCode(SampleType type) {
  switch (type) {
    case SampleType::uint8: return HILLRAY_OIIO_UINT8;
    case SampleType::uint16: return HILLRAY_OIIO_UINT16;
    case SampleType::float32: return HILLRAY_OIIO_FLOAT;
  }
  return HILLRAY_OIIO_FLOAT;
}

std::runtime_error moduleError(const HillrayOiioImages& table) {
  const char* message = table.lastError();
  return std::runtime_error(message && *message ? message : "unknown OpenImageIO error");
}

// HillrayOiioAllocate for a Raster; never throws into the module.
void* allocateRaster(void* context, int width, int height, int channels, int type) {
  auto& raster = *static_cast<Raster*>(context);
  raster.width = width;
  raster.height = height;
  raster.channels = channels;
  raster.type = type == HILLRAY_OIIO_UINT8    ? SampleType::uint8
                : type == HILLRAY_OIIO_UINT16 ? SampleType::uint16
                                              : SampleType::float32;
  try {
    raster.allocate();
  } catch (...) {
    return nullptr;
  }
  return raster.data();
}

}  // namespace

FormatSupport formatSupport(const fs::path& fileName) {
  const unsigned flags = loadedModule().formatFlags(fileName.c_str());
  return {(flags & HILLRAY_OIIO_WRITABLE) != 0, (flags & HILLRAY_OIIO_ALPHA) != 0};
}

void write(const fs::path& path, const Raster& raster) {
  const HillrayOiioImages& table = loadedModule();
  if (table.write(path.c_str(), raster.width, raster.height, raster.channels,
                  typeCode(raster.type), raster.data()) != 0) {
    throw moduleError(table);
  }
}

Raster read(const fs::path& path, std::optional<SampleType> type) {
  const HillrayOiioImages& table = loadedModule();
  Raster raster;
  if (table.read(path.c_str(), type ? typeCode(*type) : -1, allocateRaster, &raster) != 0) {
    throw moduleError(table);
  }
  return raster;
}

bool loaded() { return module.load(std::memory_order_acquire) != nullptr; }

}  // namespace hillray::image_files::oiio
