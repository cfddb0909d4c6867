#include "image/image_files_oiio_loader.hpp"

#include "image/image_files_oiio.hpp"

#include "platform/module_loader.hpp"

#include <stdexcept>
#include <string>

#ifndef HILLRAY_OIIO_MODULE_PATH
#error "HILLRAY_OIIO_MODULE_PATH (the module's build location) must be defined"
#endif
#ifndef HILLRAY_OIIO_MODULE_INSTALL_DIRECTORY
#error "HILLRAY_OIIO_MODULE_INSTALL_DIRECTORY (the installed module's directory, relative to the executable's) must be defined"
#endif

namespace hillray::image_files::oiio {
namespace {

namespace fs = std::filesystem;

// Looked for as platform/module_loader.hpp says, $HILLRAY_OIIO_MODULE first.
constinit platform::LazyModule<HillrayOiioImages> oiioModule(
    {"OpenImageIO", "hillray uses for formats other than PNG and PPM", "HILLRAY_OIIO_MODULE",
     HILLRAY_OIIO_MODULE_PATH, HILLRAY_OIIO_MODULE_INSTALL_DIRECTORY, HILLRAY_OIIO_IMAGES_ENTRY},
    HILLRAY_OIIO_IMAGES_ABI);

const HillrayOiioImages& loadedModule() { return oiioModule.table(); }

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

bool loaded() { return oiioModule.loaded(); }

}  // namespace hillray::image_files::oiio
