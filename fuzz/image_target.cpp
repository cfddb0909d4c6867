// The image-file target: the bytes as a file, read by every format of image/'s table that
// recognises its content itself (PNG, binary PNM, and whatever member is added with a content
// test), then through readImage and readImage8 as a scene's pixmap or `compare` reads it.
// OpenImageIO, the catch-all, is not fuzzed: it is a Debian library, not hillray's code, and
// a file no other member recognises is left alone.

#include "fuzz/fuzz_target.hpp"
#include "fuzz/scratch_files.hpp"
#include "image/image_file_formats.hpp"
#include "image/image_io.hpp"

#include <cmath>
#include <exception>
#include <fstream>
#include <stdexcept>
#include <string>
#include <typeinfo>

namespace hillray::fuzz {
namespace {

namespace fs = std::filesystem;

// The file the bytes are written to (in the scratch directory, named without an extension:
// formats are read by content).
const fs::path& inputFile() {
  static const fs::path path = scratchDirectory() / "image-input";
  return path;
}

void writeInput(Bytes input) {
  std::ofstream out(inputFile(), std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(input.data()), static_cast<std::streamsize>(input.size()));
  out.close();
  if (!out) throw std::runtime_error("cannot write the fuzz input to " + inputFile().string());
}

[[noreturn]] void failUnexpected(const std::string& stage, const std::exception& error) {
  fail(stage + " threw " + typeid(error).name() + " instead of a std::runtime_error: " + error.what());
}

void checkRaster(const image_files::Raster& raster, std::string_view format) {
  const std::string where = "the " + std::string(format) + " reader";
  if (raster.width <= 0 || raster.height <= 0 || raster.channels < 1 || raster.channels > 4) {
    fail(where + " returned a " + std::to_string(raster.width) + "x" + std::to_string(raster.height) + " image of " +
         std::to_string(raster.channels) + " channels");
  }
  const std::size_t held = raster.type == image_files::SampleType::uint8    ? raster.u8.size()
                           : raster.type == image_files::SampleType::uint16 ? raster.u16.size()
                                                                             : raster.f32.size();
  if (held != raster.sampleCount()) {
    fail(where + " returned " + std::to_string(held) + " samples for " + std::to_string(raster.sampleCount()));
  }
  for (const float sample : raster.f32) {
    if (!(sample >= 0.0f && sample <= 1.0f)) fail(where + " returned a float sample outside [0, 1]");
  }
}

}  // namespace

void runImageRead(Bytes input) {
  writeInput(input);
  const fs::path& path = inputFile();
  bool recognised = false;
  for (const image_files::FileFormatInfo& format : image_files::fileFormats()) {
    if (format.recognises == nullptr || !format.recognises(path)) continue;
    recognised = true;
    const std::string name(format.extension);
    try {
      checkRaster(format.read(path, std::nullopt), name);
    } catch (const Finding&) {
      throw;
    } catch (const std::runtime_error&) {
      // The documented error for a file the format cannot read.
    } catch (const std::exception& error) {
      failUnexpected("the " + name + " reader", error);
    }
  }
  if (!recognised) return;  // it would go to OpenImageIO
  try {
    const Image image = readImage(path);
    for (const Color& colour : image.pixels) {
      if (!(std::isfinite(colour.r) && std::isfinite(colour.g) && std::isfinite(colour.b))) {
        fail("readImage returned a colour that is not finite");
      }
    }
    readImage8(path);
  } catch (const Finding&) {
    throw;
  } catch (const std::runtime_error&) {
  } catch (const std::exception& error) {
    failUnexpected("readImage", error);
  }
}

}  // namespace hillray::fuzz
