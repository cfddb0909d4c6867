#pragma once
// OpenImageIO for the formats hillray does not handle itself (all but PNG and binary PPM/PGM):
// the module hillray_oiio_images (image_files_oiio.hpp), dlopened on first use.
//
// The module is looked for as platform/module_loader.hpp says, at $HILLRAY_OIIO_MODULE if that
// is set (and nowhere else): where `cmake --install` puts it relative to the running
// executable (/proc/self/exe), PREFIX/lib/hillray/ for PREFIX/bin/hillray; beside the
// executable; where the build put it. An installed hillray so takes its own module before any
// build tree's. It stays loaded until the process ends.

#include "image/image_files.hpp"

#include <filesystem>
#include <optional>

namespace hillray::image_files::oiio {

struct FormatSupport {
  bool writable = false;  // OpenImageIO has a writer for the format the extension names
  bool alpha = false;     // ... which can store an alpha channel
};

// Each function loads the module if needed, and throws std::runtime_error naming every path
// tried if it cannot be loaded. Failures of OpenImageIO itself are std::runtime_error with
// OpenImageIO's message, not prefixed with the file name.
FormatSupport formatSupport(const std::filesystem::path& fileName);
void write(const std::filesystem::path& path, const Raster& raster);
// `type`: the sample type to convert to, or the file's own (uint8, uint16 or float32).
Raster read(const std::filesystem::path& path, std::optional<SampleType> type);

// Whether this process has loaded the module (never loads it).
bool loaded();

}  // namespace hillray::image_files::oiio
