#include "cli/watch_command.hpp"

#include "cli/antialiasing_options.hpp"
#include "cli/error_reporting.hpp"
#include "cli/exit_status.hpp"
#include "cli/render_display.hpp"
#include "cli/render_job.hpp"
#include "cli/scene_loading.hpp"
#include "grammar/diagnostic.hpp"
#include "image/image_io.hpp"
#include "platform/file_watcher.hpp"
#include "platform/interrupt.hpp"
#include "platform/terminal.hpp"

#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <optional>
#include <set>

namespace hillray::cli {

namespace fs = std::filesystem;

namespace {

constexpr int previewDivisor = 4;  // the preview's width and height are the image's over this
constexpr int rowsUnderPicture = 3;  // the bar, a message, the prompt

constexpr const char* clearScreen = "\033[H\033[2J";
constexpr const char* resetAndShowCursor = "\033[0m\033[?25h";

// The files an error's message names: its own ("FILE:LINE:COLUMN: error: ..."), if it is a
// file, and each place a missing file was looked for ("note: looked for PATH"), so that the
// file appearing there is seen. Read from the text, because the error's location may point
// into a program already gone.
std::vector<fs::path> filesNamedBy(const std::string& message) {
  std::vector<fs::path> files;
  const std::string firstLine = message.substr(0, message.find('\n'));
  if (const size_t severity = firstLine.find(": error: "); severity != std::string::npos) {
    std::string location = firstLine.substr(0, severity);
    for (int part = 0; part < 2 && location.rfind(':') != std::string::npos; ++part) location.resize(location.rfind(':'));
    std::error_code error;
    if (!location.empty() && fs::is_regular_file(location, error)) files.emplace_back(location);
  }
  constexpr std::string_view lookedFor = "note: looked for ";
  for (size_t at = message.find(lookedFor); at != std::string::npos; at = message.find(lookedFor, at + 1)) {
    const size_t start = at + lookedFor.size();
    files.emplace_back(message.substr(start, message.find('\n', start) - start));
  }
  return files;
}

// Nearest-neighbour enlargement of the preview to the full size: where a live picture starts.
Image enlarged(const Image& small, int width, int height) {
  Image large(width, height);
  for (int y = 0; y < height; ++y) {
    const int sy = std::min(small.height - 1, static_cast<int>(static_cast<long long>(y) * small.height / height));
    for (int x = 0; x < width; ++x) {
      const int sx = std::min(small.width - 1, static_cast<int>(static_cast<long long>(x) * small.width / width));
      large.at(x, y) = small.at(sx, sy);
    }
  }
  return large;
}

class Watch {
 public:
  explicit Watch(const RenderOptions& options)
      : options_(options),
        terminal_(platform::isTerminal(STDERR_FILENO) && !platform::dumbTerminal()),
        protocol_(previewProtocol(options.preview)) {}

  ~Watch() {
    if (terminal_) platform::writeAll(STDERR_FILENO, resetAndShowCursor);
  }

  int run() {
    std::vector<fs::path> watched{options_.input.scene};
    for (;;) {
      watcher_.watch(watched);  // before reading: a save while the scene is read is seen
      if (terminal_) std::cerr << clearScreen << header();
      const bool changedDuringRender = cycle(watched);
      if (interrupt_.requested()) break;
      watcher_.watch(watched);
      if (!changedDuringRender) {
        std::cerr << "hillray: watching " << watcher_.files().size() << " file"
                  << (watcher_.files().size() == 1 ? "" : "s") << " (Ctrl-C to quit)\n";
        if (!waitForChange()) break;
      }
      settle();
      if (interrupt_.requested()) break;
      if (!terminal_) std::cerr << "hillray: a watched file changed: rendering again\n";
    }
    std::cerr << "hillray: watch ended\n";
    return 0;
  }

 private:
  std::string header() const {
    return "hillray watch: " + options_.input.scene.string() + " -> " + options_.output.string() +
           "   (Ctrl-C to quit)\n";
  }

  bool stopRequested() {
    if (interrupt_.requested()) return true;
    if (!changed_ && watcher_.waitForChange(std::chrono::milliseconds(0))) changed_ = true;
    return changed_;
  }

  // One evaluation and render; true if a watched file changed meanwhile (render abandoned).
  bool cycle(std::vector<fs::path>& watched) {
    changed_ = false;
    std::optional<LoadedScene> loaded;
    try {
      loaded.emplace(loadScene(options_.input));
    } catch (const AlreadyReported&) {  // --warnings-as-errors: the warnings printed as errors
      showFailure("");
      return false;
    } catch (const std::exception& error) {
      showFailure(error.what());
      for (const fs::path& file : filesNamedBy(error.what())) {
        if (std::find(watched.begin(), watched.end(), file) == watched.end()) watched.push_back(file);
      }
      return false;
    }
    watched = loaded->evaluation.filesRead;
    if (watched.empty()) watched.push_back(options_.input.scene);
    watcher_.watch(watched);

    try {
      std::optional<TerminalPicture> picture;
      Image start;
      if (protocol_) {
        const std::optional<Image> preview = renderPreview(loaded->evaluation.scene);
        if (!preview) return changed_;
        picture.emplace(STDERR_FILENO, *protocol_, rowsUnderPicture);
        picture->draw(quantise(*preview));
        start = enlarged(*preview, options_.size.width, options_.size.height);
      }
      const std::optional<Image> image = renderFull(loaded->evaluation.scene, picture ? &*picture : nullptr, start);
      if (!image) return changed_;
      writeImage(options_.output, *image, ImageWriteOptions{options_.bitDepth, options_.alpha});
      lastGood_ = quantise(*image);
      if (!options_.input.messages.quiet) {
        std::cerr << "hillray: wrote " << options_.output.string() << " (" << image->width << "x"
                  << image->height << ")\n";
      }
    } catch (const std::exception& error) {
      showFailure(error.what());
    }
    return changed_;
  }

  std::optional<Image> renderPreview(const Scene& scene) {
    RenderSettings settings = renderSettingsFor(options_);
    settings.width = std::max(1, options_.size.width / previewDivisor);
    settings.height = std::max(1, options_.size.height / previewDivisor);
    settings.antialiasing = AntialiasingSettings{};
    settings.alpha = false;
    TileRenderer renderer(scene, settings);
    Image image = renderer.blankImage();
    std::vector<int> all(renderer.tiles().size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    TileSetControl control;
    control.shouldStop = [this] { return stopRequested(); };
    if (renderer.renderTiles(all, image, control).size() != all.size()) return std::nullopt;
    return image;
  }

  std::optional<Image> renderFull(const Scene& scene, TerminalPicture* picture, const Image& start) {
    TileRenderer renderer(scene, renderSettingsFor(options_));
    const Tile region = renderRegion(options_);
    const std::vector<int> wanted = tilesMeeting(renderer.tiles(), region);
    Image image = renderer.blankImage();
    DisplayOptions displayOptions;
    displayOptions.protocol = protocol_;
    displayOptions.live = options_.preview.live;
    displayOptions.picture = picture;
    displayOptions.quiet = options_.input.messages.quiet;
    RenderDisplay display("rendering", displayOptions);
    display.begin(start.width == image.width && start.height == image.height ? start : image);
    int done = 0;
    TileSetControl control;
    control.onTileDone = [&](int index) {
      display.tileDone(image, renderer.tiles()[static_cast<size_t>(index)], ++done,
                       static_cast<int>(wanted.size()), renderer.raysTraced());
    };
    control.shouldStop = [this] { return stopRequested(); };
    const bool complete = renderer.renderTiles(wanted, image, control).size() == wanted.size();
    if (!complete) {
      display.finish(nullptr);
      return std::nullopt;
    }
    Image output = outputImage(image, region, options_.crop);
    const Image shown = options_.crop ? outputImage(image, region, false) : output;  // the frame, as drawn
    display.finish(&shown);
    if (options_.statistics) std::cerr << formatStatistics(renderer.statistics());
    return output;
  }

  // The error, under the last good picture (on a terminal); OUT is not touched.
  void showFailure(const std::string& message) {
    if (terminal_ && protocol_ && lastGood_) {
      TerminalPicture picture(STDERR_FILENO, *protocol_, rowsUnderPicture + 6);
      picture.draw(*lastGood_);
    }
    std::cerr << message;
    if (!message.empty() && message.back() != '\n') std::cerr << "\n";
    std::cerr << "hillray: " << options_.output.string() << " is left as it was (the last good image)\n";
  }

  // Blocks until a watched file changes (true) or Ctrl-C (false).
  bool waitForChange() {
    while (!interrupt_.requested()) {
      if (watcher_.waitForChange(std::chrono::milliseconds(200))) return true;
    }
    return false;
  }

  // Waits until the watched files have been quiet for watchSettleTime.
  void settle() {
    while (!interrupt_.requested() && watcher_.waitForChange(watchSettleTime)) {
    }
  }

  const RenderOptions& options_;
  const bool terminal_;
  const std::optional<PictureProtocol> protocol_;
  const platform::InterruptScope interrupt_;
  platform::FileWatcher watcher_;
  std::optional<Image8> lastGood_;
  bool changed_ = false;
};

}  // namespace

int watchCommand(const RenderOptions& options) {
  return reportingErrors(options.input.messages, [&] {
    checkAntialiasingOptionsApply(options.antialiasing.method, options.antialiasingGiven);
    RenderOptions resolved = options;
    if (resolved.output.empty()) resolved.output = options.input.scene.stem().string() + ".png";
    checkRenderOutput(resolved.output, resolved);
    Watch watch(resolved);
    return watch.run();
  });
}

}  // namespace hillray::cli
