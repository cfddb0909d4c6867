#pragma once
// The interface of the libchafa module (chafa_module.cpp, built as the MODULE library
// hillray_chafa). Linking libchafa binds it, glib and pcre2 at start-up (about 0.4 ms of CPU
// per process, docs/performance.md), so nothing in hillray links it: terminal_pictures.cpp
// opens the module the first time a picture is fitted to the terminal or drawn.
//
// Plain C, so that nothing but these few types crosses the dlopen boundary: no exceptions, no
// C++ objects. Every function catches everything inside the module.

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

// Bump when the table below changes; the loader refuses a module of another version.
#define HILLRAY_CHAFA_MODULE_ABI 1

// The exported function returning the table.
#define HILLRAY_CHAFA_MODULE_ENTRY "hillray_chafa"

// How a picture is drawn, as hillray::cli::PictureProtocol.
enum { HILLRAY_CHAFA_KITTY = 0, HILLRAY_CHAFA_SIXEL = 1, HILLRAY_CHAFA_ITERM = 2, HILLRAY_CHAFA_SYMBOLS = 3 };

// Receives the printed picture, in one or more pieces; returns 0, or nonzero to give up.
typedef int (*HillrayChafaAppend)(void* context, const char* text, size_t length);

struct HillrayChafa {
  unsigned abi;  // HILLRAY_CHAFA_MODULE_ABI

  // The largest canvas of at most *columns x *rows cells holding an image of imageWidth x
  // imageHeight pixels in its proportions, for cells of width / height `fontRatio`
  // (chafa_calc_canvas_geometry, zoomed to fit, not stretched): written to *columns, *rows.
  void (*fitCanvas)(int imageWidth, int imageHeight, int* columns, int* rows, float fontRatio);

  // Draws `rgb` (width x height pixels, 3 bytes each, rows width * 3 bytes apart) on a canvas
  // of columns x rows cells of cellWidth x cellHeight pixels with `protocol`, in 24-bit colour
  // if `trueColour` else the 256 indexed ones, with the control sequences libchafa knows for
  // the terminal the environment names (and its fallbacks for every protocol), and hands the
  // text to `append`. 0 on success; otherwise nonzero and lastError says why.
  int (*print)(const unsigned char* rgb, int width, int height, int columns, int rows, int cellWidth,
               int cellHeight, int protocol, int trueColour, HillrayChafaAppend append, void* context);

  // Why the last call on this thread failed; valid until the next call on this thread.
  const char* (*lastError)(void);
};

typedef const struct HillrayChafa* (*HillrayChafaEntry)(void);

#ifdef __cplusplus
}
#endif
