#pragma once
// Pictures in the terminal, drawn with libchafa: the graphics protocols of kitty, of sixel
// terminals (xterm -ti vt340, foot, mlterm, WezTerm, ...) and of iTerm2, or coloured Unicode
// block symbols, which every colour terminal shows. `--preview` chooses (docs/terminal.md).

#include "image/image.hpp"
#include "platform/terminal.hpp"

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace hillray::cli {

enum class PictureProtocol { kitty, sixel, iterm, symbols };

std::string_view protocolName(PictureProtocol protocol);

// What --preview asks for: a protocol, or `auto` (what the terminal speaks), or none; and
// whether to draw the image as its tiles finish (`live`).
struct PreviewChoice {
  enum class Format { automatic, kitty, sixel, iterm, symbols, none };
  Format format = Format::automatic;
  bool live = false;
};

// "auto", "kitty", "sixel", "iterm", "symbols", "none", "live" (live with auto), or
// "live,FORMAT". Throws std::invalid_argument with a message naming the accepted words.
PreviewChoice parsePreviewChoice(std::string_view text);
std::string previewChoiceHelp();

// The protocol the environment names: kitty for KITTY_WINDOW_ID or TERM xterm-kitty or
// xterm-ghostty; iterm for TERM_PROGRAM iTerm.app or WezTerm, or LC_TERMINAL iTerm2; sixel for
// TERM foot*, mlterm*, contour* or yaft*, or TERM_PROGRAM mintty; symbols inside tmux or screen
// (which do not pass pictures through); nothing for TERM dumb or unset. Empty when it does
// not say. A
// variable set to the empty string counts as unset.
struct EnvironmentVerdict {
  std::optional<PictureProtocol> protocol;
  bool dumb = false;  // TERM dumb or unset: no escape sequences at all
};
EnvironmentVerdict protocolFromEnvironment(const std::function<const char*(const char*)>& variable);

// A primary Device Attributes reply ("ESC [ ? 62 ; 4 ; 22 c") lists attribute 4: sixel graphics.
bool deviceAttributesSaySixel(std::string_view reply);

// How long the terminal has to answer the Device Attributes query.
inline constexpr std::chrono::milliseconds deviceAttributesTimeout{150};

// The protocol to draw with on terminal `fd`, or nothing. For `auto`: nothing when `fd` is not
// a terminal (unless `symbolsWhenNotTerminal`: `hillray view` into a pipe or a file), else the
// environment's verdict, else the terminal's answer to a Device Attributes query (sixel or
// symbols). An explicit format is honoured as asked.
std::optional<PictureProtocol> choosePictureProtocol(PreviewChoice::Format format, int fd,
                                                     bool symbolsWhenNotTerminal = false);

// Opens libchafa (its module) now rather than at the first picture; throws the module's clear
// error if it cannot be opened. A render that will draw a picture asks first, so that a missing
// module stops it before it starts, not after its work.
void openTerminalPictures();

// Whether to send 24-bit colour: COLORTERM truecolor or 24bit, or a terminal known for it.
bool terminalHasTrueColour();

// The cells a picture takes on the terminal, and the pixels of one cell.
struct PictureGeometry {
  int columns = 1;
  int rows = 1;
  int cellWidth = 10;
  int cellHeight = 20;
};

// The largest picture of the image's proportions that fits the terminal less `reservedRows`
// rows (for the prompt, the progress bar, messages); cell pixels from the terminal's own
// pixel size where it reports one, else 10 x 20.
PictureGeometry fitPicture(int imageWidth, int imageHeight, const platform::TerminalSize& terminal,
                           int reservedRows);

// The escape sequences (and, for symbols, the characters) that draw `image` in `geometry`;
// symbols end without a newline. Alpha, if the image has it, is ignored.
std::string encodePicture(const Image8& image, PictureProtocol protocol, const PictureGeometry& geometry,
                          bool trueColour);

// A picture drawn on the terminal and redrawn in the same place as it changes: the first draw
// makes room below the cursor (scrolling if needed), and each draw leaves the cursor at the
// start of the line under the picture.
class TerminalPicture {
 public:
  TerminalPicture(int fd, PictureProtocol protocol, int reservedRows);

  void draw(const Image8& image);
  int rows() const { return geometry_ ? geometry_->rows : 0; }

 private:
  int fd_;
  PictureProtocol protocol_;
  int reservedRows_;
  bool trueColour_;
  std::optional<PictureGeometry> geometry_;  // fixed at the first draw
};

}  // namespace hillray::cli
