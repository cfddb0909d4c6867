#pragma once
// The interface of the OpenImageIO module (image_files_oiio.cpp, built as the MODULE library
// hillray_oiio_images). Linking OpenImageIO binds about 260 shared libraries at start-up
// (0.3 s per process), so nothing in hillray links it: image_files_oiio_loader.cpp dlopens the
// module the first time a format other than PNG or PPM is written or read.
//
// Plain C, so that nothing but these few types crosses the dlopen boundary: no exceptions, no
// C++ objects. Every function catches everything inside the module.

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

// Bump when the table below changes; the loader refuses a module of another version.
#define HILLRAY_OIIO_IMAGES_ABI 1

// The exported symbol the loader looks up.
#define HILLRAY_OIIO_IMAGES_ENTRY "hillray_oiio_images"

// Sample types, as hillray::image_files::SampleType.
enum { HILLRAY_OIIO_UINT8 = 0, HILLRAY_OIIO_UINT16 = 1, HILLRAY_OIIO_FLOAT = 2 };

// Bits of formatFlags' result.
enum {
  HILLRAY_OIIO_WRITABLE = 1,  // OpenImageIO has a writer for the format
  HILLRAY_OIIO_ALPHA = 2,     // ... and it can store an alpha channel
};

// Called once by read with the size and sample type of the image; returns a buffer for
// width * height * channels samples of that type, or NULL to give up.
typedef void* (*HillrayOiioAllocate)(void* context, int width, int height, int channels,
                                     int type);

struct HillrayOiioImages {
  unsigned abi;  // HILLRAY_OIIO_IMAGES_ABI

  // What OpenImageIO can write in the format `fileName`'s extension names; 0 if nothing.
  unsigned (*formatFlags)(const char* fileName);

  // Writes width * height * channels interleaved samples of `type` to `path` in the format
  // its extension names, `type` also being the type stored (OpenImageIO converts when the
  // format cannot hold it). Colour is linear; alpha, if there (2 or 4 channels), is straight.
  // 0 on success; otherwise nonzero, `path` may be partly written, and lastError says why.
  int (*write)(const char* path, int width, int height, int channels, int type,
               const void* samples);

  // Reads the first subimage of `path`, with straight (not premultiplied) alpha. `type` is a
  // sample type to convert to, or -1 for the file's own: HILLRAY_OIIO_UINT8 or _UINT16 for
  // 8- and 16-bit integer files, HILLRAY_OIIO_FLOAT for anything else. 0 on success.
  int (*read)(const char* path, int type, HillrayOiioAllocate allocate, void* context);

  // Why the last call on this thread failed; valid until the next call on this thread.
  const char* (*lastError)(void);
};

typedef const struct HillrayOiioImages* (*HillrayOiioImagesEntry)(void);

#ifdef __cplusplus
}
#endif
