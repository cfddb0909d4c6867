// The libchafa module (chafa_module.hpp): every libchafa and glib call hillray makes, behind a
// plain C table. Built as the MODULE library hillray_chafa, which alone links libchafa.
#include "cli/chafa_module.hpp"

#include <chafa.h>

#include <exception>
#include <memory>
#include <string>

extern char** environ;

namespace {

thread_local std::string lastErrorText;

ChafaPixelMode pixelMode(int protocol) {
  switch (protocol) {
    case HILLRAY_CHAFA_KITTY: return CHAFA_PIXEL_MODE_KITTY;
    case HILLRAY_CHAFA_SIXEL: return CHAFA_PIXEL_MODE_SIXELS;
    case HILLRAY_CHAFA_ITERM: return CHAFA_PIXEL_MODE_ITERM2;
    default: return CHAFA_PIXEL_MODE_SYMBOLS;
  }
}

// libchafa's reference-counted objects, released on every path out.
template <typename T, void (*Release)(T*)>
struct Released {
  void operator()(T* object) const { Release(object); }
};
using TermInfo = std::unique_ptr<ChafaTermInfo, Released<ChafaTermInfo, chafa_term_info_unref>>;
using CanvasConfig = std::unique_ptr<ChafaCanvasConfig, Released<ChafaCanvasConfig, chafa_canvas_config_unref>>;
using Canvas = std::unique_ptr<ChafaCanvas, Released<ChafaCanvas, chafa_canvas_unref>>;
struct FreeString {
  void operator()(GString* text) const { g_string_free(text, TRUE); }
};
using PrintedText = std::unique_ptr<GString, FreeString>;

// The terminal's control sequences as libchafa knows them from the environment, with its
// fallbacks for every graphics protocol (so a protocol asked for explicitly is always written).
TermInfo termInfo() {
  ChafaTermDb* database = chafa_term_db_get_default();
  TermInfo info(chafa_term_db_detect(database, environ));
  const TermInfo fallback(chafa_term_db_get_fallback_info(database));
  chafa_term_info_supplement(info.get(), fallback.get());
  return info;
}

void fitCanvas(int imageWidth, int imageHeight, int* columns, int* rows, float fontRatio) noexcept {
  chafa_calc_canvas_geometry(imageWidth, imageHeight, columns, rows, fontRatio, TRUE, FALSE);
}

int print(const unsigned char* rgb, int width, int height, int columns, int rows, int cellWidth, int cellHeight,
          int protocol, int trueColour, HillrayChafaAppend append, void* context) noexcept {
  try {
    const CanvasConfig config(chafa_canvas_config_new());
    chafa_canvas_config_set_geometry(config.get(), columns, rows);
    chafa_canvas_config_set_cell_geometry(config.get(), cellWidth, cellHeight);
    chafa_canvas_config_set_pixel_mode(config.get(), pixelMode(protocol));
    chafa_canvas_config_set_canvas_mode(config.get(),
                                        trueColour ? CHAFA_CANVAS_MODE_TRUECOLOR : CHAFA_CANVAS_MODE_INDEXED_256);
    const Canvas canvas(chafa_canvas_new(config.get()));
    if (!canvas) {
      lastErrorText = "libchafa could not make a canvas";
      return 1;
    }
    chafa_canvas_draw_all_pixels(canvas.get(), CHAFA_PIXEL_RGB8, rgb, width, height, width * 3);
    const TermInfo info = termInfo();
    const PrintedText printed(chafa_canvas_print(canvas.get(), info.get()));
    if (append(context, printed->str, printed->len) != 0) {
      lastErrorText = "the picture could not be kept";
      return 1;
    }
    return 0;
  } catch (const std::exception& error) {
    lastErrorText = error.what();
  } catch (...) {
    lastErrorText = "unknown error";
  }
  return 1;
}

const char* lastError() noexcept { return lastErrorText.c_str(); }

constexpr HillrayChafa table{HILLRAY_CHAFA_MODULE_ABI, fitCanvas, print, lastError};

}  // namespace

extern "C" __attribute__((visibility("default"))) const HillrayChafa* hillray_chafa() { return &table; }
