// hillray: render F.S. Hill's SDL scene scripts, and compare them with POV-Ray.

#include "cli/accuracy/accuracy_command.hpp"
#include "cli/antialiasing_options.hpp"
#include "cli/commands.hpp"
#include "cli/terminal_options.hpp"
#include "cli/watch_command.hpp"

#include <CLI/CLI.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace {

void addSceneInput(CLI::App& command, hillray::cli::SceneInput& input) {
  command.add_option("scene", input.scene, "scene script")->required()->check(CLI::ExistingFile);
  command.add_option("-I,--include-dir", input.includeDirectories,
                     "directory to search for meshes, pixmaps and includes (after the scene's own; "
                     "then HILLRAY_PATH)");
  command.add_option("--teapot-tessellation", input.teapotTessellation,
                     "teapot: quads per side of each of its 32 Bezier patches")
      ->check(CLI::Range(1, 128))
      ->capture_default_str();
  // The rule of which files a scene may read (interpreter/read_policy.hpp, docs/language.md).
  command.add_option("--allow-read", input.readAccess.allowedDirectories,
                     "let the scene read files under DIR too (repeatable). By default a scene reads only "
                     "under its own directory, the -I and HILLRAY_PATH directories and the current directory")
      ->check(CLI::ExistingDirectory);
  command
      .add_option_function<std::string>(
          "--io", [&input](const std::string& mode) { input.readAccess.unrestricted = mode == "unrestricted"; },
          "restricted: a scene reads files only where --allow-read says; unrestricted: anywhere (for scenes you "
          "trust). Nothing a scene says ever writes a file")
      ->check(CLI::IsMember({"restricted", "unrestricted"}))
      ->default_str("restricted");
}

// --aa and the options of its methods, bound straight into the settings; the names, flags and
// help text come from the method table (cli/antialiasing_options.hpp).
void addAntialiasingOptions(CLI::App& command, hillray::AntialiasingSettings& settings) {
  using hillray::AntialiasingOption;
  using namespace hillray::cli;
  command
      .add_option_function<std::string>(
          "--aa",
          [&settings](const std::string& name) {
            settings.method = hillray::parseAntialiasingMethod(name);
          },
          antialiasingMethodHelp())
      ->check(CLI::IsMember(antialiasingMethodNames()))
      ->default_str(std::string(hillray::antialiasingMethod(settings.method).name));
  command
      .add_option(antialiasingFlag(AntialiasingOption::samples), settings.samplesPerAxis,
                  antialiasingOptionHelp(AntialiasingOption::samples))
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  command
      .add_option(antialiasingFlag(AntialiasingOption::threshold), settings.threshold,
                  antialiasingOptionHelp(AntialiasingOption::threshold))
      ->check(CLI::Range(0.0, 3.0));
  command
      .add_option(antialiasingFlag(AntialiasingOption::depth), settings.depth,
                  antialiasingOptionHelp(AntialiasingOption::depth))
      ->check(CLI::Range(1, 9))
      ->capture_default_str();
  command
      .add_option(antialiasingFlag(AntialiasingOption::seed), settings.seed,
                  antialiasingOptionHelp(AntialiasingOption::seed))
      ->capture_default_str();
  command
      .add_option_function<std::string>(
          antialiasingFlag(AntialiasingOption::filter),
          [&settings](const std::string& text) {
            settings.filter = hillray::parseReconstructionFilter(text);
          },
          antialiasingOptionHelp(AntialiasingOption::filter))
      ->check([](const std::string& text) {
        try {
          hillray::parseReconstructionFilter(text);
          return std::string();
        } catch (const std::invalid_argument& error) {
          return std::string(error.what());
        }
      })
      ->default_str(hillray::filterText(settings.filter));
}

void addSizeOptions(CLI::App& command, hillray::cli::ImageSize& size) {
  command.add_option("--width", size.width, "image width in pixels")
      ->check(CLI::Range(1, 65536))
      ->capture_default_str();
  command.add_option("--height", size.height, "image height in pixels")
      ->check(CLI::Range(1, 65536))
      ->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hillray::cli;
  CLI::App app{"hillray: a ray tracer for F.S. Hill's SDL scene scripts"};
  app.set_version_flag("--version", std::string("hillray ") + HILLRAY_VERSION);
  app.require_subcommand(1);

  RenderOptions render;
  CLI::App* renderApp = app.add_subcommand("render", "render a scene to an image file");
  addSceneInput(*renderApp, render.input);
  renderApp->add_option("-o,--output", render.output, "image file (format from its name: .png, .ppm, .tif, ...)")
      ->required();
  addSizeOptions(*renderApp, render.size);
  addAntialiasingOptions(*renderApp, render.antialiasing);
  renderApp->add_option("--threads", render.threads, "worker threads (0: one per core)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  renderApp->add_flag("--stats", render.statistics,
                      "print render statistics (rays, intersection tests, live effects) to stderr");
  renderApp->add_flag("--no-shadows", render.noShadows, "do not cast shadow feelers (preview)");
  // POV-Ray's max_trace_level (maxRecursionDepth + 1) goes up to 256.
  renderApp->add_option("--max-depth", render.maxDepth,
                        "override the scene's maxRecursionDepth (0: no reflected or refracted rays)")
      ->check(CLI::Range(0, 255));
  renderApp->add_option("--bit-depth", render.bitDepth, "bits per channel of PNG, TIFF, PPM output")
      ->check(CLI::IsMember({8, 16}))
      ->capture_default_str();
  renderApp->add_flag("--alpha", render.alpha,
                      "alpha channel: 1 where a camera ray meets an object, 0 on the background");

  renderApp->add_flag("--distributed", render.distributed,
                      "share the render between the ranks of an MPI job (automatic under mpirun or srun; "
                      "docs/cluster.md)");
  // The terminal workflow: render's --preview, --continue, --region, --crop; watch; view
  // (cli/terminal_options.hpp).
  addRenderTerminalOptions(*renderApp, render);
  RenderOptions watch;
  CLI::App* watchApp = app.add_subcommand("watch", watchSummary);
  addSceneInput(*watchApp, watch.input);
  addSizeOptions(*watchApp, watch.size);
  addAntialiasingOptions(*watchApp, watch.antialiasing);
  addWatchOptions(*watchApp, watch);
  ViewOptions view;
  CLI::App* viewApp = addViewCommand(app, view);

  CheckOptions check;
  CLI::App* checkApp = app.add_subcommand("check", "parse and evaluate a scene, print a summary");
  addSceneInput(*checkApp, check.input);
  checkApp->add_flag("--json", check.json, "print the evaluated scene graph as JSON (docs/scene-json.md)");

  ExportOptions exportPov;
  CLI::App* exportApp = app.add_subcommand("export-pov", "write the scene as POV-Ray 3.7 SDL");
  addSceneInput(*exportApp, exportPov.input);
  exportApp->add_option("-o,--output", exportPov.output, ".pov file")->required();
  addSizeOptions(*exportApp, exportPov.size);

  CompareOptions compare;
  CLI::App* compareApp =
      app.add_subcommand("compare", "render with hillray and POV-Ray, and measure the difference");
  addSceneInput(*compareApp, compare.input);
  addSizeOptions(*compareApp, compare.size);
  compareApp->add_option("--threads", compare.threads, "worker threads (0: one per core)")
      ->check(CLI::Range(0, 1024));
  compareApp->add_option("--diff", compare.differenceImage,
                         "difference image (default: SCENE-STEM-diff.png)");
  compareApp->add_option("--povray-image", compare.povrayImage, "also keep POV-Ray's render here");
  compareApp->add_option("--hillray-image", compare.hillrayImage, "also keep hillray's render here");

  AccuracyOptions accuracy;
  CLI::App* accuracyApp = app.add_subcommand(
      "accuracy", "time each antialiasing method and setting, and measure its error");
  addSceneInput(*accuracyApp, accuracy.input);
  accuracyApp->add_option("-o,--output", accuracy.outputDirectory,
                          "directory for accuracy.md, accuracy.csv and accuracy.png")
      ->required();
  addSizeOptions(*accuracyApp, accuracy.size);
  accuracyApp->add_option("--runs", accuracy.runs, "timing runs per setting (the median counts)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  accuracyApp->add_option("--reference-samples", accuracy.referenceSamples,
                          "reference: samples per axis (n x n per pixel)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  accuracyApp->add_option("--threads", accuracy.threads, "worker threads (0: one per core)")
      ->check(CLI::Range(0, 1024));
  accuracyApp->add_option("--target-rmse", accuracy.targetRmse,
                          "print the fastest setting with at most this RMSE (8-bit steps)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  accuracyApp->add_option("--time-budget", accuracy.timeBudget,
                          "print the most accurate setting within this many seconds")
      ->check(CLI::PositiveNumber);
  accuracyApp->add_flag("--no-povray", accuracy.noPovray, "leave out POV-Ray's +AM1/+AM2 rows");

  CLI11_PARSE(app, argc, argv);

  if (renderApp->parsed()) return renderCommand(render);
  if (watchApp->parsed()) return watchCommand(watch);
  if (viewApp->parsed()) return viewCommand(view);
  if (checkApp->parsed()) return checkCommand(check);
  if (exportApp->parsed()) return exportPovCommand(exportPov);
  if (compareApp->parsed()) return compareCommand(compare);
  if (accuracyApp->parsed()) return accuracyCommand(accuracy);
  return 1;
}
