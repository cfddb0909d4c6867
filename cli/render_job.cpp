#include "cli/render_job.hpp"

#include "cli/antialiasing_options.hpp"
#include "cli/exit_status.hpp"
#include "cli/render_display.hpp"
#include "image/image_io.hpp"
#include "image/quantised_frame.hpp"
#include "platform/interrupt.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <new>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <stdexcept>

namespace hillray::cli {

namespace fs = std::filesystem;

namespace {

// A hidden hook for the tests: render this many tiles of a run, raise SIGINT (a real one,
// through the handler), then go on with the rest, which the stop request ends before a tile
// starts: the interrupt lands at a known point however fast or busy the machine is.
constexpr const char* interruptHookVariable = "HILLRAY_TEST_INTERRUPT_AFTER_TILES";

int interruptHookTiles() {
  const char* text = std::getenv(interruptHookVariable);
  if (text == nullptr) return -1;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  return (end != text && *end == '\0' && value >= 0 && value < 1000000) ? static_cast<int>(value) : -1;
}

std::string exactNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string optionsText(const RenderOptions& options, const Tile& region) {
  const AntialiasingSettings& aa = options.antialiasing;
  const AntialiasingMethodInfo& method = antialiasingMethod(aa.method);
  std::ostringstream text;
  text << "--width=" << options.size.width << " --height=" << options.size.height << " --aa=" << method.name;
  if (method.uses(AntialiasingOption::samples)) {
    text << " " << antialiasingFlag(AntialiasingOption::samples) << "=" << aa.samplesPerAxis;
  }
  if (method.uses(AntialiasingOption::threshold)) {
    text << " " << antialiasingFlag(AntialiasingOption::threshold) << "=" << exactNumber(thresholdOf(aa));
  }
  if (method.uses(AntialiasingOption::depth)) {
    text << " " << antialiasingFlag(AntialiasingOption::depth) << "=" << aa.depth;
  }
  if (method.uses(AntialiasingOption::seed)) {
    text << " " << antialiasingFlag(AntialiasingOption::seed) << "=" << aa.seed;
  }
  if (method.uses(AntialiasingOption::filter)) {
    text << " " << antialiasingFlag(AntialiasingOption::filter) << "=" << filterText(aa.filter);
  }
  text << " --no-shadows=" << (options.noShadows ? "yes" : "no");
  text << " --max-depth=" << (options.maxDepth >= 0 ? std::to_string(options.maxDepth) : std::string("scene"));
  text << " --alpha=" << (options.alpha ? "yes" : "no");
  text << " --bit-depth=" << options.bitDepth;
  text << " --teapot-tessellation=" << options.input.teapotTessellation;
  text << " --region=" << regionText(region);
  text << " --crop=" << (options.crop ? "yes" : "no");
  return text.str();
}

std::string absoluteText(const fs::path& path) {
  std::error_code error;
  const fs::path absolute = fs::absolute(path, error);
  return (error ? path : absolute).lexically_normal().string();
}

}  // namespace

RenderSettings renderSettingsFor(const RenderOptions& options) {
  RenderSettings settings;
  settings.width = options.size.width;
  settings.height = options.size.height;
  settings.threads = options.threads;
  settings.antialiasing = options.antialiasing;
  settings.shadows = !options.noShadows;
  if (options.maxDepth >= 0) settings.maxRecursionDepth = options.maxDepth;
  settings.alpha = options.alpha;
  return settings;
}

Tile renderRegion(const RenderOptions& options) {
  if (!options.region) return Tile{0, 0, options.size.width, options.size.height};
  return resolveRegion(*options.region, options.size.width, options.size.height);
}

namespace {

// renderIdentity without the files' fingerprints.
RenderIdentity identityBesidesFiles(const NamedValues& names, const RenderOptions& options, const Tile& region) {
  RenderIdentity identity;
  identity.scene = absoluteText(options.input.scene);
  identity.options = optionsText(options, region);
  // As -DNAME=VALUE, one word each, so that a refused --continue names the one that differs.
  for (const auto& [name, value] : names) identity.options += " -D" + name + "=" + exactNumber(value);
  identity.width = options.size.width;
  identity.height = options.size.height;
  identity.alpha = options.alpha;
  return identity;
}

}  // namespace

RenderIdentity renderIdentity(const Evaluation& evaluation, const NamedValues& names,
                              const RenderOptions& options, const Tile& region) {
  RenderIdentity identity = identityBesidesFiles(names, options, region);
  for (const fs::path& file : evaluation.filesRead) identity.files.push_back(fingerprint(file));
  return identity;
}

bool coversFrame(const Tile& region, const Image& frame) {
  return region.x0 == 0 && region.y0 == 0 && region.x1 == frame.width && region.y1 == frame.height;
}

Image outputImage(const Image& frame, const Tile& region, bool crop) {
  if (coversFrame(region, frame)) return frame;
  const bool alpha = !frame.alpha.empty();
  if (crop) {
    Image part(region.x1 - region.x0, region.y1 - region.y0);
    if (alpha) part.alpha.resize(part.pixels.size());
    for (int y = region.y0; y < region.y1; ++y) {
      for (int x = region.x0; x < region.x1; ++x) {
        part.at(x - region.x0, y - region.y0) = frame.at(x, y);
        if (alpha) {
          part.alpha[static_cast<size_t>(y - region.y0) * part.width + (x - region.x0)] =
              frame.alpha[static_cast<size_t>(y) * frame.width + x];
        }
      }
    }
    return part;
  }
  Image out(frame.width, frame.height);
  if (alpha) out.alpha.assign(out.pixels.size(), 0.0);
  for (int y = region.y0; y < region.y1; ++y) {
    for (int x = region.x0; x < region.x1; ++x) {
      const size_t i = static_cast<size_t>(y) * frame.width + x;
      out.pixels[i] = frame.pixels[i];
      if (alpha) out.alpha[i] = frame.alpha[i];
    }
  }
  return out;
}

void checkRenderOutput(const fs::path& path, const RenderOptions& options) {
  const ImageWriteOptions writeOptions{options.bitDepth, options.alpha};
  try {
    checkImageOutputPath(path, writeOptions);
    if ((options.bitDepthGiven || options.bitDepth == 16) && writesFloatSamples(path)) {
      throw std::runtime_error("--bit-depth applies to formats of integer samples (.png, .ppm, "
                               ".tif): '" + path.extension().string() + "' holds 32-bit floats");
    }
  } catch (const std::runtime_error& error) {
    throw UsageError(error.what());
  }
}

RenderState startingState(const Evaluation& evaluation, const NamedValues& names, const RenderOptions& options,
                          const Tile& region, const TileRenderer& renderer, int wantedTiles) {
  RenderState state = continuedState(evaluation, names, options, region, wantedTiles);
  if (state.image.pixels.empty()) state.image = renderer.blankImage();
  return state;
}

RenderState continuedState(const Evaluation& evaluation, const NamedValues& names, const RenderOptions& options,
                           const Tile& region, int wantedTiles) {
  const bool quiet = options.input.messages.quiet;
  const fs::path statePath = stateFileFor(options.output);
  RenderState state;
  state.identity = renderIdentity(evaluation, names, options, region);
  if (!options.continueRender) return state;
  std::error_code error;
  if (fs::exists(statePath, error)) {
    RenderState stored = readRenderState(statePath);
    const std::string mismatch = identityMismatch(stored.identity, state.identity);
    if (!mismatch.empty()) {
      throw std::runtime_error("cannot continue from '" + statePath.string() + "': " + mismatch +
                               "; render without --continue to start again");
    }
    state.tiles = std::move(stored.tiles);
    state.image = std::move(stored.image);
    if (!quiet) std::cerr << "hillray: continuing " << options.output.string() << ": " << state.tiles.size() << " of "
              << wantedTiles << " tiles already rendered\n";
  } else {
    if (!quiet) std::cerr << "hillray: no " << statePath.string() << " to continue from: rendering the whole image\n";
  }
  return state;
}

std::vector<int> tilesLeft(const std::vector<int>& wanted, const std::vector<int>& finished) {
  const std::set<int> already(finished.begin(), finished.end());
  std::vector<int> remaining;
  for (const int index : wanted) {
    if (already.count(index) == 0) remaining.push_back(index);
  }
  return remaining;
}

namespace {

// The render's file as 8- or 16-bit samples, each tile quantised on its worker as it finishes
// (no frame of doubles is kept): the pixels of `region`, in a frame of the region's size with
// --crop, else of the whole frame's with the rest black (alpha 0), as outputImage makes them.
class QuantisingSink final : public TileSink {
 public:
  QuantisingSink(const RenderOptions& options, const Tile& region)
      : frame_(options.crop ? region.x1 - region.x0 : options.size.width,
               options.crop ? region.y1 - region.y0 : options.size.height, options.crop ? region.x0 : 0,
               options.crop ? region.y0 : 0, options.bitDepth, options.alpha),
        region_(region) {}

  void take(int, const ImageWindow& colours, std::span<const double> alpha) override {
    const int x0 = std::max(colours.x0(), region_.x0), x1 = std::min(colours.x1(), region_.x1);
    const int y0 = std::max(colours.y0(), region_.y0), y1 = std::min(colours.y1(), region_.y1);
    if (x0 >= x1 || y0 >= y1) return;
    if (x0 == colours.x0() && x1 == colours.x1() && y0 == colours.y0() && y1 == colours.y1()) {
      frame_.store(colours, alpha);
      return;
    }
    // A tile the region's edge cuts: its part in the region, and that part's alpha.
    std::vector<double> partAlpha;
    const int width = colours.x1() - colours.x0();
    for (int y = y0; !alpha.empty() && y < y1; ++y) {
      const auto row = alpha.subspan(static_cast<size_t>(y - colours.y0()) * width + (x0 - colours.x0()),
                                     static_cast<size_t>(x1 - x0));
      partAlpha.insert(partAlpha.end(), row.begin(), row.end());
    }
    frame_.store(colours.part(x0, y0, x1, y1), partAlpha);
  }

  const QuantisedFrame& frame() const { return frame_; }

 private:
  QuantisedFrame frame_;
  Tile region_;
};

// The finished tiles' pixels as a state file keeps them, from the quantised frame: in the
// region, values that quantise back to the frame's samples (QuantisedFrame::linearColour), so
// that `--continue` writes the bytes an uninterrupted render writes; outside it (pixels the
// file never holds) black.
Image stateImage(const QuantisedFrame& frame, const Tile& region, const TileRenderer& renderer,
                 const std::vector<int>& finished, bool alpha) {
  Image image = renderer.blankImage();
  for (const int index : finished) {
    const Tile& tile = renderer.tiles()[static_cast<size_t>(index)];
    for (int y = std::max(tile.y0, region.y0); y < std::min(tile.y1, region.y1); ++y) {
      for (int x = std::max(tile.x0, region.x0); x < std::min(tile.x1, region.x1); ++x) {
        image.at(x, y) = frame.linearColour(x, y);
        if (alpha) image.alpha[static_cast<size_t>(y) * image.width + x] = frame.linearAlpha(x, y);
      }
    }
  }
  return image;
}

int renderInTiles(const Evaluation& evaluation, const NamedValues& names, const RenderOptions& options) {
  const ImageWriteOptions writeOptions{options.bitDepth, options.alpha};
  const bool quiet = options.input.messages.quiet;
  const Tile region = renderRegion(options);
  const fs::path statePath = stateFileFor(options.output);
  TileRenderer renderer(evaluation.scene, renderSettingsFor(options));
  const std::vector<int> wanted = tilesMeeting(renderer.tiles(), region);

  // The files' fingerprints read every byte of every file the scene read (a twentieth of the
  // CPU time of a scene of a 37 MB mesh): made now only with --continue, to compare with the
  // stored state's. Otherwise only a state file needs them, and they are made when one is
  // written, of files whose stamps show them unchanged since now.
  RenderState state;
  std::vector<FileStamp> stamps;
  if (options.continueRender) {
    state = continuedState(evaluation, names, options, region, static_cast<int>(wanted.size()));
  } else {
    state.identity = identityBesidesFiles(names, options, region);
    for (const fs::path& file : evaluation.filesRead) stamps.push_back(fileStamp(file));
  }
  const std::vector<int> remaining = tilesLeft(wanted, state.tiles);
  const int total = static_cast<int>(wanted.size());
  const int doneAtStart = total - static_cast<int>(remaining.size());

  const platform::InterruptScope interrupt;
  DisplayOptions displayOptions;
  displayOptions.protocol = previewProtocol(options.preview);
  displayOptions.live = options.preview.live;
  displayOptions.doneAtStart = doneAtStart;
  displayOptions.quiet = quiet;
  // The frame of doubles (24 bytes a pixel, first touched at a few ms of CPU per MB) is kept
  // only where something reads it: a continued render's stored tiles, a picture drawn in the
  // terminal, a file of floating-point samples. Otherwise each tile is quantised into the
  // file's samples as it finishes.
  std::optional<QuantisingSink> quantising;
  if (state.image.pixels.empty() && !displayOptions.protocol && !writesFloatSamples(options.output)) {
    quantising.emplace(options, region);
  } else if (state.image.pixels.empty()) {
    state.image = renderer.blankImage();
  }
  RenderDisplay display("rendering", displayOptions);
  const int hookTiles = interruptHookTiles();
  int doneThisRun = 0;
  bool stopping = false;
  TileSetControl control;
  // Without a frame state.image is empty: the display draws no picture then, and reads no pixel.
  control.onTileDone = [&](int index) {
    state.tiles.push_back(index);
    ++doneThisRun;
    display.tileDone(state.image, renderer.tiles()[static_cast<size_t>(index)], doneAtStart + doneThisRun, total,
                     renderer.raysTraced());
  };
  control.shouldStop = [&] {
    if (interrupt.requested() && !stopping) {
      stopping = true;
      display.stopping();
    }
    return stopping;
  };
  const auto renderSome = [&](std::span<const int> tiles) {
    if (quantising) renderer.renderTiles(tiles, *quantising, control);
    else renderer.renderTiles(tiles, state.image, control);
  };
  const auto start = std::chrono::steady_clock::now();
  display.begin(state.image);
  if (hookTiles >= 0 && hookTiles < static_cast<int>(remaining.size())) {
    const std::span<const int> tiles(remaining);
    renderSome(tiles.first(static_cast<size_t>(hookTiles)));
    std::raise(SIGINT);
    renderSome(tiles.subspan(static_cast<size_t>(hookTiles)));
  } else {
    renderSome(remaining);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const bool complete = static_cast<int>(state.tiles.size()) >= total;

  if (!complete && state.tiles.empty()) {
    display.finish(nullptr);
    std::cerr << "hillray: interrupted before any tile was finished: nothing written\n";
    display.restore();
    return interruptedExitStatus;
  }
  // The whole frame is written as it is: no copy of it (7 MB at 640x480, a tenth of an empty
  // scene's CPU time in the copy and its page faults).
  std::optional<Image> part;
  if (!quantising && !coversFrame(region, state.image)) part = outputImage(state.image, region, options.crop);
  const Image& image = part ? *part : state.image;
  const int writtenWidth = quantising ? quantising->frame().width() : image.width;
  const int writtenHeight = quantising ? quantising->frame().height() : image.height;
  // The files before the terminal's picture: a picture that cannot be drawn (its module
  // missing, docs/terminal.md) must not cost the render.
  try {
    if (!complete && quantising) {
      state.image = stateImage(quantising->frame(), region, renderer, state.tiles, options.alpha);
    }
    if (!complete) {
      if (!options.continueRender) state.identity.files = fingerprintsIfUnchanged(stamps);
      writeRenderState(statePath, state);
    }
    if (quantising) writeImage(options.output, quantising->frame(), writeOptions);
    else writeImage(options.output, image, writeOptions);
  } catch (...) {
    display.finish(nullptr);  // the bar's line ended before the error is said
    throw;
  }
  if (complete) {
    std::error_code ignored;
    fs::remove(statePath, ignored);  // it described an image that is now finished
  }
  // Without a frame no picture is drawn: the display is given none.
  display.finish(quantising ? nullptr : &image);
  if (options.statistics) std::cerr << formatStatistics(renderer.statistics());
  if (!complete) {
    std::cerr << "hillray: interrupted: " << state.tiles.size() << " of " << total << " tiles kept in "
              << options.output.string() << " and " << statePath.string()
              << "; the same command with --continue finishes the image\n";
    display.restore();
    return interruptedExitStatus;
  }
  if (!quiet) {
    std::cerr << "hillray: wrote " << options.output.string() << " (" << writtenWidth << "x" << writtenHeight << ", "
              << seconds << " s)\n";
  }
  display.restore();
  return 0;
}

}  // namespace

int renderToFile(const Evaluation& evaluation, const NamedValues& names, const RenderOptions& options) {
  try {
    return renderInTiles(evaluation, names, options);
  } catch (const std::bad_alloc&) {
    throw std::runtime_error("out of memory rendering the " + std::to_string(options.size.width) + "x" +
                             std::to_string(options.size.height) +
                             " image (building its acceleration structures, the image, or writing it)");
  }
}

FrameRange checkedFrameRange(const RenderOptions& options, const fs::path& output) {
  const FrameRange range = parseFrameRange(options.frames);
  for (const auto& [name, value] : commandLineNames(options.input.definitions)) {
    if (name == "clock") {
      throw UsageError("-D clock and --frames both set `clock`: --frames sets it for each frame");
    }
  }
  checkRenderOutput(frameOutputPath(output, range.first, range), options);
  return range;
}

std::vector<int> finishedFrames(const RenderOptions& options, const fs::path& output, const FrameRange& range) {
  std::vector<int> finished;
  for (int frame = range.first; options.continueRender && frame <= range.last; ++frame) {
    const fs::path image = frameOutputPath(output, frame, range);
    std::error_code error;
    if (fs::exists(image, error) && !fs::exists(stateFileFor(image), error)) finished.push_back(frame);
  }
  if (!finished.empty() && !options.input.messages.quiet) {
    std::cerr << "hillray: " << output.string() << ": " << skippedFramesMessage(finished) << "\n";
  }
  return finished;
}

int renderFrames(const RenderOptions& options, const fs::path& output, const FrameRange& range) {
  const std::vector<int> finished = finishedFrames(options, output, range);
  FrameScenes scenes(options.input);
  RenderOptions job = options;  // with each frame's own output name
  for (int frame = range.first; frame <= range.last; ++frame) {
    if (std::binary_search(finished.begin(), finished.end(), frame)) continue;
    job.output = frameOutputPath(output, frame, range);
    const NamedValues frameNames{{"clock", clockAt(range, frame)}};
    const Evaluation evaluation = scenes.evaluate(frameNames);
    const int status = renderToFile(evaluation, scenes.names(frameNames), job);
    if (status != int(exitSuccess)) return status;  // interrupted: no later frame is started
  }
  return int(exitSuccess);
}

}  // namespace hillray::cli
