#include "cli/terminal_options.hpp"

#include <stdexcept>
#include <string>

namespace hillray::cli {
namespace {

template <typename Parse>
std::string errorOf(Parse parse, const std::string& text) {
  try {
    parse(text);
    return {};
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
}

void addPreviewOption(CLI::App& command, RenderOptions& options) {
  command
      .add_option_function<std::string>(
          "--preview", [&options](const std::string& text) { options.preview = parsePreviewChoice(text); },
          previewChoiceHelp())
      ->check([](const std::string& text) { return errorOf(parsePreviewChoice, text); })
      ->default_str("auto");
}

CLI::Option* addRegionOptions(CLI::App& command, RenderOptions& options) {
  CLI::Option* region =
      command
          .add_option_function<std::string>(
              "--region", [&options](const std::string& text) { options.region = parseRegion(text); },
              "render only x0:y0:x1:y1 of the frame: pixels from 0, the ends exclusive, or fractions "
              "of the frame with a decimal point (0.5:0:1.0:1.0, as POV-Ray's +SC +EC +SR +ER); the "
              "rest of the image is black (transparent with --alpha)")
          ->check([](const std::string& text) { return errorOf(parseRegion, text); });
  command.add_flag("--crop", options.crop, "write only the --region's pixels, not the whole frame")
      ->needs(region);
  return region;
}

}  // namespace

void addRenderTerminalOptions(CLI::App& render, RenderOptions& options) {
  addPreviewOption(render, options);
  render.add_flag("--continue", options.continueRender,
                  "finish an interrupted render from OUT.hillray-state (the same command line plus "
                  "--continue; a changed scene or option is refused)");
  addRegionOptions(render, options);
}

void addWatchOptions(CLI::App& watch, RenderOptions& options) {
  watch.add_option("-o,--output", options.output,
                   "image file, replaced after each good render (default: the scene's name with .png, "
                   "in the current directory)");
  watch.add_option("--threads", options.threads, "worker threads (0: one per core)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  watch.add_flag("--stats", options.statistics, "print render statistics after each render");
  watch.add_flag("--no-shadows", options.noShadows, "do not cast shadow feelers (preview)");
  watch.add_option("--max-depth", options.maxDepth,
                   "override the scene's maxRecursionDepth (0: no reflected or refracted rays)")
      ->check(CLI::Range(0, 255));
  watch.add_option("--bit-depth", options.bitDepth, "bits per channel of PNG, TIFF, PPM output")
      ->check(CLI::IsMember({8, 16}))
      ->capture_default_str();
  watch.add_flag("--alpha", options.alpha, "alpha channel: 1 where a camera ray meets an object, 0 on the background");
  addPreviewOption(watch, options);
  addRegionOptions(watch, options);
}

CLI::App* addViewCommand(CLI::App& app, ViewOptions& options) {
  CLI::App* view = app.add_subcommand("view", "show image files in the terminal");
  view->add_option("images", options.images, "image files (PNG, PPM, TIFF, OpenEXR, JPEG, ...)")
      ->required()
      ->check(CLI::ExistingFile);
  view->add_option_function<std::string>(
          "--preview",
          [&options](const std::string& text) {
            const PreviewChoice choice = parsePreviewChoice(text);
            if (choice.live || choice.format == PreviewChoice::Format::none) {
              throw CLI::ValidationError("--preview", "view takes auto, kitty, sixel, iterm or symbols");
            }
            options.format = choice.format;
          },
          "how to draw: auto (what the terminal speaks; symbols when stdout is not a terminal), "
          "kitty, sixel, iterm, symbols")
      ->check(CLI::IsMember({"auto", "kitty", "sixel", "iterm", "symbols"}))
      ->default_str("auto");
  return view;
}

}  // namespace hillray::cli
