// The OpenImageIO module (image_files_oiio.hpp): the only code in hillray that calls
// OpenImageIO. Built as a MODULE library and dlopened on first use, so that a process pays
// OpenImageIO's start-up only when it reads or writes a format other than PNG or PPM.

#include "image/image_files_oiio.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <exception>
#include <memory>
#include <string>

namespace {

thread_local std::string lastErrorMessage;

int fail(std::string message) {
  lastErrorMessage = message.empty() ? std::string("unknown OpenImageIO error") : std::move(message);
  return 1;
}

OIIO::TypeDesc typeDescOf(int type) {
  switch (type) {
    case HILLRAY_OIIO_UINT8: return OIIO::TypeDesc::UINT8;
    case HILLRAY_OIIO_UINT16: return OIIO::TypeDesc::UINT16;
    default: return OIIO::TypeDesc::FLOAT;
  }
}

unsigned formatFlags(const char* fileName) {
  try {
    auto output = OIIO::ImageOutput::create(fileName);
    if (!output) {
      OIIO::geterror();  // clear OIIO's global error so it does not leak into a later call
      return 0;
    }
    const unsigned alpha = output->supports("alpha") ? unsigned(HILLRAY_OIIO_ALPHA) : 0u;
    return unsigned(HILLRAY_OIIO_WRITABLE) | alpha;
  } catch (...) {
    return 0;
  }
}

int write(const char* path, int width, int height, int channels, int type,
          const void* samples) {
  try {
    auto output = OIIO::ImageOutput::create(path);
    if (!output) return fail(OIIO::geterror());
    const OIIO::TypeDesc format = typeDescOf(type);
    OIIO::ImageSpec spec(width, height, channels, format);
    // The values are linear (File_Gamma=1.0, as POV-Ray writes them): formats that record a
    // colour space or gamma say so.
    spec.attribute("oiio:ColorSpace", "Linear");
    if (channels == 2 || channels == 4) {
      spec.alpha_channel = channels - 1;
      // Colour is not premultiplied by alpha: formats that can say so (TIFF's ExtraSamples)
      // do, and OpenImageIO does not un-premultiply on the way out.
      spec.attribute("oiio:UnassociatedAlpha", 1);
    }
    if (!output->open(path, spec)) return fail(output->geterror());
    if (!output->write_image(format, samples)) {
      const std::string message = output->geterror();
      output->close();
      return fail(message);
    }
    if (!output->close()) return fail(output->geterror());
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what());
  } catch (...) {
    return fail("unknown exception in OpenImageIO");
  }
}

int read(const char* path, int type, HillrayOiioAllocate allocate, void* context) {
  try {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // straight alpha, as stored
    auto input = OIIO::ImageInput::open(path, &config);
    if (!input) return fail(OIIO::geterror());
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) return fail("empty image");

    // Grey, grey + alpha, RGB or RGB + alpha; further channels are dropped.
    int channels = std::min(spec.nchannels, 4);
    if (channels == 4 && spec.alpha_channel != 3) channels = 3;

    if (type < 0) {
      const OIIO::TypeDesc stored = spec.format;
      type = stored == OIIO::TypeDesc::UINT8    ? HILLRAY_OIIO_UINT8
             : stored == OIIO::TypeDesc::UINT16 ? HILLRAY_OIIO_UINT16
                                                : HILLRAY_OIIO_FLOAT;
    }
    void* samples = allocate(context, spec.width, spec.height, channels, type);
    if (!samples) return fail("cannot allocate memory for the image");
    if (!input->read_image(/*subimage=*/0, /*miplevel=*/0, /*chbegin=*/0, /*chend=*/channels,
                           typeDescOf(type), samples)) {
      return fail(input->geterror());
    }
    input->close();
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what());
  } catch (...) {
    return fail("unknown exception in OpenImageIO");
  }
}

const char* lastError() { return lastErrorMessage.c_str(); }

constexpr HillrayOiioImages table{HILLRAY_OIIO_IMAGES_ABI, formatFlags, write, read, lastError};

}  // namespace

extern "C" __attribute__((visibility("default"))) const HillrayOiioImages* hillray_oiio_images() {
  return &table;
}
