#include "cli/terminal_pictures.hpp"

#include "cli/chafa_module.hpp"
#include "platform/module_loader.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#ifndef HILLRAY_CHAFA_MODULE_PATH
#error "HILLRAY_CHAFA_MODULE_PATH (the module's build location) must be defined"
#endif
#ifndef HILLRAY_MODULE_INSTALL_DIRECTORY
#error "HILLRAY_MODULE_INSTALL_DIRECTORY (the installed modules' directory, relative to the executable's) must be defined"
#endif

namespace hillray::cli {
namespace {

// libchafa, glib and pcre2 are loaded with the module, the first time a picture is fitted or
// drawn (chafa_module.hpp).
constinit platform::LazyModule<HillrayChafa> chafaModule(
    {"libchafa", "hillray uses to draw pictures in the terminal", "HILLRAY_CHAFA_MODULE",
     HILLRAY_CHAFA_MODULE_PATH, HILLRAY_MODULE_INSTALL_DIRECTORY, HILLRAY_CHAFA_MODULE_ENTRY},
    HILLRAY_CHAFA_MODULE_ABI);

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

int protocolCode(PictureProtocol protocol) {
  switch (protocol) {
    case PictureProtocol::kitty: return HILLRAY_CHAFA_KITTY;
    case PictureProtocol::sixel: return HILLRAY_CHAFA_SIXEL;
    case PictureProtocol::iterm: return HILLRAY_CHAFA_ITERM;
    case PictureProtocol::symbols: return HILLRAY_CHAFA_SYMBOLS;
  }
  return HILLRAY_CHAFA_SYMBOLS;
}

// HillrayChafaAppend into a std::string; never throws into the module.
int appendText(void* context, const char* text, size_t length) {
  try {
    static_cast<std::string*>(context)->append(text, length);
    return 0;
  } catch (...) {
    return 1;
  }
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

void openTerminalPictures() { static_cast<void>(chafaModule.table()); }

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
  chafaModule.table().fitCanvas(std::max(1, imageWidth), std::max(1, imageHeight), &columns, &rows, fontRatio);
  geometry.columns = std::max(1, columns);
  geometry.rows = std::max(1, rows);
  return geometry;
}

std::string encodePicture(const Image8& image, PictureProtocol protocol, const PictureGeometry& geometry,
                          bool trueColour) {
  if (image.width <= 0 || image.height <= 0) return {};
  // RGB, whatever the image holds (grey is repeated, alpha left out).
  std::vector<unsigned char> rgb(static_cast<size_t>(image.width) * image.height * 3);
  const int channels = image.channels;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      unsigned char* out = &rgb[(static_cast<size_t>(y) * image.width + x) * 3];
      for (int c = 0; c < 3; ++c) out[c] = image.value(x, y, channels >= 3 ? c : 0);
    }
  }
  const HillrayChafa& chafa = chafaModule.table();
  std::string text;
  if (chafa.print(rgb.data(), image.width, image.height, geometry.columns, geometry.rows, geometry.cellWidth,
                  geometry.cellHeight, protocolCode(protocol), trueColour ? 1 : 0, appendText, &text) != 0) {
    throw std::runtime_error(std::string("cannot draw the picture: ") + chafa.lastError());
  }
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
