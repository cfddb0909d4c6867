#include "cli/render_display.hpp"

#include "platform/terminal.hpp"

#include <algorithm>

namespace hillray::cli {
namespace {

// A live picture is redrawn at most this often, and never more than a fifth of the time
// goes to drawing it (a large sixel picture takes a while to encode and to send).
constexpr std::chrono::milliseconds livePictureInterval{250};
constexpr int livePictureCostFactor = 5;
// Rows kept under a picture: the bar's line and one for messages, or two for messages.
constexpr int rowsUnderPicture = 2;

constexpr const char* hideCursor = "\033[?25l";
constexpr const char* resetAndShowCursor = "\033[0m\033[?25h";

}  // namespace

std::optional<PictureProtocol> previewProtocol(const PreviewChoice& choice, int fd) {
  if (!platform::isTerminal(fd)) return std::nullopt;  // escape sequences only ever go to a terminal
  return choosePictureProtocol(choice.format, fd);
}

RenderDisplay::RenderDisplay(std::string label, const DisplayOptions& options)
    : fd_(options.fd),
      terminal_(platform::isTerminal(options.fd)),
      live_(options.live),
      quiet_(options.quiet),
      protocol_(terminal_ && !platform::dumbTerminal() ? options.protocol : std::nullopt),
      bar_(std::move(label), ProgressBar::Options{options.fd, std::chrono::milliseconds(5000), options.doneAtStart}),
      picture_(options.picture) {
  if (protocol_) openTerminalPictures();  // before the terminal is touched: it may throw
  if (terminal_ && !platform::dumbTerminal()) {
    platform::writeAll(fd_, hideCursor);
    cursorHidden_ = true;
  }
}

RenderDisplay::~RenderDisplay() { restore(); }

void RenderDisplay::drawPicture(const Image& image) {
  if (picture_ == nullptr) picture_ = &ownPicture_.emplace(fd_, *protocol_, rowsUnderPicture);
  const auto start = std::chrono::steady_clock::now();
  picture_->draw(quantise(image));
  lastPicture_ = std::chrono::steady_clock::now();
  pictureCost_ = lastPicture_ - start;
}

void RenderDisplay::begin(const Image& image) {
  if (protocol_ && (live_ || picture_ != nullptr)) shown_ = image;
}

void RenderDisplay::tileDone(const Image& image, const Tile& tile, int done, int total, std::uint64_t rays) {
  if (live_ && protocol_ && shown_.width == image.width && shown_.height == image.height) {
    for (int y = tile.y0; y < tile.y1; ++y) {
      for (int x = tile.x0; x < tile.x1; ++x) shown_.at(x, y) = image.at(x, y);
    }
    const auto now = std::chrono::steady_clock::now();
    const auto interval = std::max<std::chrono::steady_clock::duration>(livePictureInterval,
                                                                        pictureCost_ * livePictureCostFactor);
    if (!picture_ || now - lastPicture_ >= interval) {
      drawPicture(shown_);
      if (!quiet_) bar_.redraw();
    }
  }
  if (!quiet_) bar_.update(done, total, rays);
}

void RenderDisplay::stopping() {
  if (!quiet_) bar_.setNote("stopping: finishing the tiles under way");
}

void RenderDisplay::finish(const Image* image) {
  if (protocol_ && picture_ != nullptr && (live_ || ownPicture_ == std::nullopt)) {
    // In place above the bar: the live picture a last time, or the picture given.
    drawPicture(live_ || image == nullptr ? shown_ : *image);
    if (!quiet_) bar_.redraw();
  }
  bar_.finish();
  if (!live_ && protocol_ && picture_ == nullptr && image != nullptr) drawPicture(*image);
}

void RenderDisplay::restore() {
  if (restored_) return;
  restored_ = true;
  bar_.finish();
  if (cursorHidden_) platform::writeAll(fd_, resetAndShowCursor);
}

}  // namespace hillray::cli
