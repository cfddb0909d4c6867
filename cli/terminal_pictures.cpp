#include "cli/terminal_pictures.hpp"

#include <chafa.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace hillray::cli {
namespace {

using Format = PreviewChoice::Format;

struct FormatName {
  Format format;
  std::string_view name;
};
constexpr std::array<FormatName, 6> formatNames{{{Format::automatic, "auto"},
                                                 {Format::kitty, "kitty"},
                                                 {Format::sixel, "sixel"},
                                                 {Format::iterm, "iterm"},
                                                 {Format::symbols, "symbols"},
                                                 {Format::none, "none"}}};

std::optional<Format> formatNamed(std::string_view name) {
  for (const FormatName& entry : formatNames) {
    if (entry.name == name) return entry.format;
  }
  return std::nullopt;
}

bool startsWith(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

// A variable's value; empty when it is not set (an empty value says nothing either).
std::string_view variableOr(const std::function<const char*(const char*)>& variable, const char* name) {
  const char* value = variable(name);
  return value == nullptr ? std::string_view() : std::string_view(value);
}

ChafaPixelMode pixelMode(PictureProtocol protocol) {
  switch (protocol) {
    case PictureProtocol::kitty: return CHAFA_PIXEL_MODE_KITTY;
    case PictureProtocol::sixel: return CHAFA_PIXEL_MODE_SIXELS;
    case PictureProtocol::iterm: return CHAFA_PIXEL_MODE_ITERM2;
    case PictureProtocol::symbols: return CHAFA_PIXEL_MODE_SYMBOLS;
  }
  return CHAFA_PIXEL_MODE_SYMBOLS;
}

// libchafa's reference-counted objects, released on every path out.
template <typename T, void (*Release)(T*)>
struct Released {
  void operator()(T* object) const { Release(object); }
};
using TermInfo = std::unique_ptr<ChafaTermInfo, Released<ChafaTermInfo, chafa_term_info_unref>>;
using CanvasConfig = std::unique_ptr<ChafaCanvasConfig, Released<ChafaCanvasConfig, chafa_canvas_config_unref>>;
using Canvas = std::unique_ptr<ChafaCanvas, Released<ChafaCanvas, chafa_canvas_unref>>;

// The terminal's control sequences as libchafa knows them from the environment, with its
// fallbacks for every graphics protocol (so a protocol asked for explicitly is always written).
TermInfo termInfo() {
  ChafaTermDb* database = chafa_term_db_get_default();
  TermInfo info(chafa_term_db_detect(database, environ));
  const TermInfo fallback(chafa_term_db_get_fallback_info(database));
  chafa_term_info_supplement(info.get(), fallback.get());
  return info;
}

}  // namespace

std::string_view protocolName(PictureProtocol protocol) {
  switch (protocol) {
    case PictureProtocol::kitty: return "kitty";
    case PictureProtocol::sixel: return "sixel";
    case PictureProtocol::iterm: return "iterm";
    case PictureProtocol::symbols: return "symbols";
  }
  return "symbols";
}

PreviewChoice parsePreviewChoice(std::string_view text) {
  PreviewChoice choice;
  bool formatGiven = false;
  std::string_view rest = text;
  while (true) {
    const size_t comma = rest.find(',');
    const std::string_view word = rest.substr(0, comma);
    if (word == "live") {
      choice.live = true;
    } else if (const std::optional<Format> format = formatNamed(word); format && !formatGiven) {
      choice.format = *format;
      formatGiven = true;
    } else {
      throw std::invalid_argument("--preview takes auto, kitty, sixel, iterm, symbols, none or live "
                                  "(or live,FORMAT), not `" + std::string(text) + "`");
    }
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  if (choice.live && choice.format == Format::none) {
    throw std::invalid_argument("--preview live,none shows nothing: choose one");
  }
  return choice;
}

std::string previewChoiceHelp() {
  return "picture in the terminal: auto (the finished image, in what the terminal speaks, when "
         "stderr is a terminal), kitty, sixel, iterm, symbols (Unicode blocks), none; live "
         "(or live,FORMAT) redraws it as tiles finish";
}

EnvironmentVerdict protocolFromEnvironment(const std::function<const char*(const char*)>& variable) {
  const std::string_view term = variableOr(variable, "TERM");
  const std::string_view program = variableOr(variable, "TERM_PROGRAM");
  EnvironmentVerdict verdict;
  if (term.empty() || term == "dumb") {
    verdict.dumb = true;
    return verdict;
  }
  // A multiplexer answers for itself and passes no pictures through: say so before the
  // variables of the terminal around it (which it inherits) are asked.
  if (!variableOr(variable, "TMUX").empty() || startsWith(term, "screen") || startsWith(term, "tmux")) {
    verdict.protocol = PictureProtocol::symbols;
  } else if (!variableOr(variable, "KITTY_WINDOW_ID").empty() || term == "xterm-kitty" || term == "xterm-ghostty" ||
             program == "ghostty") {
    verdict.protocol = PictureProtocol::kitty;
  } else if (program == "iTerm.app" || program == "WezTerm" || variableOr(variable, "LC_TERMINAL") == "iTerm2") {
    verdict.protocol = PictureProtocol::iterm;
  } else if (startsWith(term, "foot") || startsWith(term, "mlterm") || startsWith(term, "contour") ||
             startsWith(term, "yaft") || program == "mintty") {
    verdict.protocol = PictureProtocol::sixel;
  }
  return verdict;
}

bool deviceAttributesSaySixel(std::string_view reply) {
  const size_t start = reply.find("[?");
  if (start == std::string_view::npos || reply.empty() || reply.back() != 'c') return false;
  std::string_view parameters = reply.substr(start + 2, reply.size() - start - 3);
  while (!parameters.empty()) {
    const size_t semicolon = parameters.find(';');
    if (parameters.substr(0, semicolon) == "4") return true;
    if (semicolon == std::string_view::npos) break;
    parameters = parameters.substr(semicolon + 1);
  }
  return false;
}

std::optional<PictureProtocol> choosePictureProtocol(Format format, int fd, bool symbolsWhenNotTerminal) {
  switch (format) {
    case Format::none: return std::nullopt;
    case Format::kitty: return PictureProtocol::kitty;
    case Format::sixel: return PictureProtocol::sixel;
    case Format::iterm: return PictureProtocol::iterm;
    case Format::symbols: return PictureProtocol::symbols;
    case Format::automatic: break;
  }
  if (!platform::isTerminal(fd)) {
    return symbolsWhenNotTerminal ? std::optional(PictureProtocol::symbols) : std::nullopt;
  }
  const EnvironmentVerdict verdict = protocolFromEnvironment([](const char* name) { return std::getenv(name); });
  if (verdict.dumb) return std::nullopt;
  if (verdict.protocol) return verdict.protocol;
  const std::string reply = platform::queryTerminal("\033[c", 'c', deviceAttributesTimeout);
  return deviceAttributesSaySixel(reply) ? PictureProtocol::sixel : PictureProtocol::symbols;
}

bool terminalHasTrueColour() {
  const char* colourTerm = std::getenv("COLORTERM");
  if (colourTerm != nullptr && (std::string_view(colourTerm) == "truecolor" || std::string_view(colourTerm) == "24bit")) {
    return true;
  }
  const EnvironmentVerdict verdict = protocolFromEnvironment([](const char* name) { return std::getenv(name); });
  return verdict.protocol == PictureProtocol::kitty || verdict.protocol == PictureProtocol::iterm;
}

PictureGeometry fitPicture(int imageWidth, int imageHeight, const platform::TerminalSize& terminal,
                           int reservedRows) {
  PictureGeometry geometry;
  if (terminal.pixelWidth > 0 && terminal.pixelHeight > 0 && terminal.columns > 0 && terminal.rows > 0) {
    geometry.cellWidth = std::max(1, terminal.pixelWidth / terminal.columns);
    geometry.cellHeight = std::max(1, terminal.pixelHeight / terminal.rows);
  }
  int columns = std::max(1, terminal.columns);
  int rows = std::max(1, terminal.rows - reservedRows);
  const float fontRatio = static_cast<float>(geometry.cellWidth) / static_cast<float>(geometry.cellHeight);
  chafa_calc_canvas_geometry(std::max(1, imageWidth), std::max(1, imageHeight), &columns, &rows, fontRatio,
                             TRUE, FALSE);
  geometry.columns = std::max(1, columns);
  geometry.rows = std::max(1, rows);
  return geometry;
}

std::string encodePicture(const Image8& image, PictureProtocol protocol, const PictureGeometry& geometry,
                          bool trueColour) {
  if (image.width <= 0 || image.height <= 0) return {};
  // RGB, whatever the image holds (grey is repeated, alpha left out).
  std::vector<guint8> rgb(static_cast<size_t>(image.width) * image.height * 3);
  const int channels = image.channels;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      guint8* out = &rgb[(static_cast<size_t>(y) * image.width + x) * 3];
      for (int c = 0; c < 3; ++c) out[c] = image.value(x, y, channels >= 3 ? c : 0);
    }
  }
  const CanvasConfig config(chafa_canvas_config_new());
  chafa_canvas_config_set_geometry(config.get(), geometry.columns, geometry.rows);
  chafa_canvas_config_set_cell_geometry(config.get(), geometry.cellWidth, geometry.cellHeight);
  chafa_canvas_config_set_pixel_mode(config.get(), pixelMode(protocol));
  chafa_canvas_config_set_canvas_mode(config.get(),
                                      trueColour ? CHAFA_CANVAS_MODE_TRUECOLOR : CHAFA_CANVAS_MODE_INDEXED_256);
  const Canvas canvas(chafa_canvas_new(config.get()));
  chafa_canvas_draw_all_pixels(canvas.get(), CHAFA_PIXEL_RGB8, rgb.data(), image.width, image.height,
                               image.width * 3);
  const TermInfo info = termInfo();
  GString* printed = chafa_canvas_print(canvas.get(), info.get());
  std::string text(printed->str, printed->len);
  g_string_free(printed, TRUE);
  return text;
}

TerminalPicture::TerminalPicture(int fd, PictureProtocol protocol, int reservedRows)
    : fd_(fd), protocol_(protocol), reservedRows_(reservedRows), trueColour_(terminalHasTrueColour()) {}

void TerminalPicture::draw(const Image8& image) {
  std::string out;
  if (!geometry_) {
    geometry_ = fitPicture(image.width, image.height, platform::terminalSizeOrDefault(fd_), reservedRows_);
    // Make room: newlines scroll the screen if the picture would not fit below the cursor.
    out += "\r" + std::string(static_cast<size_t>(geometry_->rows), '\n');
  }
  const std::string rows = std::to_string(geometry_->rows);
  out += "\r\033[" + rows + "A";  // to the picture's top-left corner
  out += "\0337";                 // remember it (no scrolling can happen below: the room is made)
  // kitty keeps every placement: remove the one drawn here before (and its data).
  if (protocol_ == PictureProtocol::kitty) out += "\033_Ga=d,d=C,q=2\033\\";
  out += encodePicture(image, protocol_, *geometry_, trueColour_);
  out += "\033[0m\0338\033[" + rows + "B\r";  // back, and down to the line under the picture
  platform::writeAll(fd_, out);
}

}  // namespace hillray::cli
