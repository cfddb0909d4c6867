#pragma once
// What a render shows on stderr while it runs: the progress bar (cli/progress_bar.hpp) and,
// when --preview asks and stderr is a terminal, the picture: drawn once at the end, or redrawn
// above the bar as tiles finish (`live`). On a terminal the cursor is hidden while the bar is
// drawn; restore() shows it again and resets the colours, and is the last thing written (the
// destructor calls it too, so an exception on the way out restores the terminal as well).

#include "cli/progress_bar.hpp"
#include "cli/terminal_pictures.hpp"
#include "image/image.hpp"
#include "render/antialiasing/antialiaser.hpp"

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

namespace hillray::cli {

// The protocol --preview asks for on terminal `fd`: none when `fd` is not a terminal.
std::optional<PictureProtocol> previewProtocol(const PreviewChoice& choice, int fd = STDERR_FILENO);

struct DisplayOptions {
  std::optional<PictureProtocol> protocol;  // pictures are drawn with it; none: no picture
  bool live = false;                        // redrawn as tiles finish, above the bar
  // Draw into this picture, already on the screen just above the cursor, in place (watch's
  // preview picture); else a picture of the display's own.
  TerminalPicture* picture = nullptr;
  int doneAtStart = 0;  // tiles already finished (a continued render)
  bool quiet = false;   // -q: no progress bar (the picture is still drawn if asked for)
  int fd = STDERR_FILENO;
};

class RenderDisplay {
 public:
  RenderDisplay(std::string label, const DisplayOptions& options);
  ~RenderDisplay();
  RenderDisplay(const RenderDisplay&) = delete;
  RenderDisplay& operator=(const RenderDisplay&) = delete;

  // Before the tiles are handed out: the image as it starts (black, or a continued render's).
  void begin(const Image& image);
  // Tile `tile` of `image` is finished (other tiles of `image` may be being written: only this
  // one is read). Redraws are throttled.
  void tileDone(const Image& image, const Tile& tile, int done, int total, std::uint64_t rays);
  // The render was asked to stop: says so on the bar.
  void stopping();
  // The render ended: the bar's line is finished; the picture of `image` (the image as
  // written) is drawn if pictures are shown at the end, or the live picture a last time.
  // `image` may be null (nothing was made).
  void finish(const Image* image);
  // The cursor shown, colours reset; once.
  void restore();

  bool onTerminal() const { return terminal_; }
  // The protocol pictures are drawn with, if any.
  std::optional<PictureProtocol> protocol() const { return protocol_; }

 private:
  void drawPicture(const Image& image);

  int fd_;
  bool terminal_;
  bool live_;
  bool quiet_;
  std::optional<PictureProtocol> protocol_;
  ProgressBar bar_;
  std::optional<TerminalPicture> ownPicture_;
  TerminalPicture* picture_ = nullptr;  // the one drawn into, once there is one
  Image shown_;  // a live picture's image: the finished tiles, copied as they finish
  bool cursorHidden_ = false;
  bool restored_ = false;
  std::chrono::steady_clock::time_point lastPicture_{};
  std::chrono::steady_clock::duration pictureCost_{};
};

}  // namespace hillray::cli
