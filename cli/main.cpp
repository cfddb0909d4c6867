// hillray: render F.S. Hill's SDL scene scripts, and compare them with POV-Ray.

#include "cli/accuracy/accuracy_command.hpp"
#include "cli/antialiasing_options.hpp"
#include "cli/command_choice.hpp"
#include "cli/commands.hpp"
#include "cli/error_reporting.hpp"
#include "cli/exit_status.hpp"
#include "cli/man_page.hpp"
#include "cli/options_file.hpp"
#include "cli/terminal_options.hpp"
#include "cli/watch_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace {

// The groups of options several commands share: --help shows each under its heading, and the
// man page (man_page.hpp) lists each once, in OPTIONS.
constexpr const char* kSceneInputGroup = "Scene input";
constexpr const char* kImageSizeGroup = "Image size";
constexpr const char* kAntialiasingGroup = "Antialiasing";

// While it lives, the options added to `command` go in `group`; then in CLI11's own again.
class OptionGroup {
 public:
  OptionGroup(CLI::App& command, const char* group) : command_(command) {
    command_.option_defaults()->group(group);
  }
  ~OptionGroup() { command_.option_defaults()->group("Options"); }
  OptionGroup(const OptionGroup&) = delete;
  OptionGroup& operator=(const OptionGroup&) = delete;

 private:
  CLI::App& command_;
};

// What every command that reads a scene takes: the scene, where its files are, the names the
// command line binds, and how messages are shown.
void addSceneInput(CLI::App& command, hillray::cli::SceneInput& input) {
  command.add_option("scene", input.scene, "scene script")->required()->check(CLI::ExistingFile);
  const OptionGroup group(command, kSceneInputGroup);
  command.add_option("-I,--include-dir", input.includeDirectories,
                     "directory to search for meshes, pixmaps and includes (after the scene's own; "
                     "then HILLRAY_PATH)")
      ->allow_extra_args(false);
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
  command.add_option("-D,--define", input.definitions,
                     "NAME=VALUE: bind NAME before the scene runs (VALUE: an expression); a "
                     "top-level `let NAME` in the scene keeps this value")
      ->allow_extra_args(false);
  command
      .add_option_function<std::string>(
          "--color",
          [&input](const std::string& choice) {
            using hillray::cli::ColourChoice;
            input.messages.colour = choice == "always"  ? ColourChoice::always
                                    : choice == "never" ? ColourChoice::never
                                                        : ColourChoice::automatic;
          },
          "colour diagnostics: auto (on a terminal, unless NO_COLOR is set), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->default_str("auto");
  command.add_flag("-q,--quiet", input.messages.quiet,
                   "no progress bar and no \"wrote\" lines (errors and warnings are still printed)");
  command.add_flag("--warnings-as-errors", input.messages.warningsAsErrors,
                   "fail (exit status 1) on any warning");
}

// The antialiasing options a command has, to list those given once the command line is parsed
// (an option given that the method does not use is refused: checkAntialiasingOptionsApply).
struct AntialiasingOptionFlags {
  std::vector<std::pair<CLI::Option*, hillray::AntialiasingOption>> options;
  std::vector<hillray::AntialiasingOption> given() const {
    std::vector<hillray::AntialiasingOption> list;
    for (const auto& [flag, option] : options) {
      if (flag->count() > 0) list.push_back(option);
    }
    return list;
  }
};

// --aa and the options of its methods, bound straight into the settings; the names, flags and
// help text come from the method table (cli/antialiasing_options.hpp).
AntialiasingOptionFlags addAntialiasingOptions(CLI::App& command,
                                               hillray::AntialiasingSettings& settings) {
  using hillray::AntialiasingOption;
  using namespace hillray::cli;
  const OptionGroup group(command, kAntialiasingGroup);
  AntialiasingOptionFlags flags;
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
      // CLI::Range lets NaN through (every comparison with it is false): a finite check first.
      ->check(CLI::Validator(
          [](const std::string& text) {
            double value = 0.0;
            return CLI::detail::lexical_cast(text, value) && std::isfinite(value)
                       ? std::string()
                       : "the threshold must be a finite number, not " + text;
          },
          "FINITE"))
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
  for (std::size_t i = 0; i < std::size_t(AntialiasingOption::count); ++i) {
    const auto option = AntialiasingOption(i);
    flags.options.emplace_back(command.get_option(antialiasingFlag(option)), option);
  }
  return flags;
}

void addSizeOptions(CLI::App& command, hillray::cli::ImageSize& size) {
  const OptionGroup group(command, kImageSizeGroup);
  command.add_option("--width", size.width, "image width in pixels")
      ->check(CLI::Range(1, 65536))
      ->capture_default_str();
  command.add_option("--height", size.height, "image height in pixels")
      ->check(CLI::Range(1, 65536))
      ->capture_default_str();
  // Refused before any pixel is allocated, like a width out of range (the same exit status).
  command.parse_complete_callback([&size] {
    const long long pixels = static_cast<long long>(size.width) * size.height;
    if (pixels > hillray::cli::maxImagePixels) {
      throw CLI::ValidationError("--width, --height",
                                 std::to_string(size.width) + "x" + std::to_string(size.height) + " is " +
                                     std::to_string(pixels) + " pixels; hillray makes images of at most " +
                                     std::to_string(hillray::cli::maxImagePixels) + " pixels (8192x8192)");
    }
  });
}

// The arguments after the program's name, options files expanded; nothing after a usage error,
// which is printed.
std::optional<std::vector<std::string>> expandedArguments(int argc, char** argv) {
  try {
    return hillray::cli::expandOptionsFiles(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const hillray::cli::UsageError& error) {
    hillray::cli::printError(error.what(), {});
    return std::nullopt;
  }
}

// Parses the (expanded) command line; nothing when the command is to run, else the exit
// status: 0 for --help and --version, 2 for a usage error (CLI11's own codes, 105 for a missing
// file, 106 for a missing option, 109 for an unknown one..., are all usage errors).
std::optional<int> parseCommandLine(CLI::App& app, char* programName,
                                    std::vector<std::string>& arguments) {
  std::vector<char*> pointers{programName};
  for (std::string& argument : arguments) pointers.push_back(argument.data());
  try {
    app.parse(static_cast<int>(pointers.size()), pointers.data());
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == 0) {  // --help, --help-all, --version: printed by CLI11
      app.exit(error);
      return hillray::cli::exitSuccess;
    }
    // As every other usage error is printed: "hillray: error: ...".
    hillray::cli::printError(error.what(), {});
    std::cerr << "Run with --help or --help-all for more information.\n";
    return hillray::cli::exitUsageError;
  }
  return std::nullopt;
}

// --target-rmse, --time-budget and --verify: settings chosen by a pilot (docs/accuracy.md).
void addGoalOptions(CLI::App& command, hillray::cli::RenderOptions& options) {
  CLI::Option* target = command.add_option(
      "--target-rmse", options.targetRmse,
      "choose the settings (antialiasing, depth, cut-off, thresholds, tessellation) by a pilot: "
      "the cheapest predicted within this RMSE (8-bit steps) of the converged image");
  target->check(CLI::PositiveNumber);
  command
      .add_option("--time-budget", options.timeBudget,
                  "choose the settings by a pilot: the most accurate predicted within this many "
                  "CPU seconds (all threads)")
      ->check(CLI::PositiveNumber)
      ->excludes(target);
  command.add_flag("--verify", options.verify,
                   "with --target-rmse or --time-budget: also render the converged reference and "
                   "print the error achieved");
}

// --dial (the dials to sweep) and, for the tracer dials' renders, --aa and its options.
void addDialOptions(CLI::App& command, hillray::cli::AccuracyOptions& options) {
  using namespace hillray::cli::accuracy;
  std::vector<std::string> names{"all"};
  for (const DialInfo& dial : dials()) names.emplace_back(dial.name);
  command
      .add_option_function<std::vector<std::string>>(
          "--dial",
          [&options](const std::vector<std::string>& given) {
            options.dials.clear();
            for (const std::string& name : given) {
              if (name == "all") {
                for (const DialInfo& dial : dials()) options.dials.push_back(dial.dial);
              } else {
                options.dials.push_back(*parseDial(name));
              }
            }
          },
          "the dials to sweep (comma-separated, or all): " + dialNames())
      ->delimiter(',')
      ->check(CLI::IsMember(names))
      ->default_str("aa");
  addAntialiasingOptions(command, options.antialiasing);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hillray::cli;
  CLI::App app{"hillray: a ray tracer for F.S. Hill's SDL scene scripts"};
  app.set_version_flag("--version", std::string("hillray ") + HILLRAY_VERSION);
  app.set_help_all_flag("--help-all", "print the help of every command and exit");
  app.require_subcommand(1);
  app.footer(
      "An argument @FILE is replaced by the options FILE holds, one per line (# starts a comment "
      "line).\n"
      "Exit status: 0 success; 1 an error in the scene or while rendering or writing; 2 a usage "
      "error; 3 compare --min-match not met; 130 stopped by Ctrl-C (render --continue finishes "
      "it).\n"
      "Each command's options: hillray COMMAND --help.");

  // For the build: the man page's generated sections (man_page.hpp), of every command.
  const bool manSections = argc == 2 && std::string(argv[1]) == manSectionsFlag;
  std::optional<std::vector<std::string>> arguments;
  if (!manSections) {
    arguments = expandedArguments(argc, argv);
    if (!arguments) return exitUsageError;
  }
  // Only the command the line names is built, or every command (cli/command_choice.hpp); the
  // man page's sections list every command.
  const std::vector<std::string_view> built =
      commandsToBuild(arguments ? *arguments : std::vector<std::string>());
  const auto wanted = [&built](std::string_view command) {
    return std::find(built.begin(), built.end(), command) != built.end();
  };

  RenderOptions render;
  CLI::App* renderApp = nullptr;
  AntialiasingOptionFlags renderAntialiasing;
  CLI::Option* bitDepth = nullptr;
  if (wanted("render")) {
    renderApp = app.add_subcommand("render", "render a scene to an image file");
    addSceneInput(*renderApp, render.input);
    renderApp->add_option("-o,--output", render.output,
                          "image file (format from its name: .png, .ppm, .tif, ...; default: the "
                          "scene's name with .png, in the current directory); with --frames, a %d "
                          "or %04d in it is the frame number");
    renderApp->add_option("--frames", render.frames,
                          "A:B: render frames A to B, with `clock` from 0 at A to 1 at B (the frame "
                          "number goes before -o's extension, or at its %d)");
    addSizeOptions(*renderApp, render.size);
    renderAntialiasing = addAntialiasingOptions(*renderApp, render.antialiasing);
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
    bitDepth =
        renderApp->add_option("--bit-depth", render.bitDepth, "bits per channel of PNG, TIFF, PPM output")
            ->check(CLI::IsMember({8, 16}))
            ->capture_default_str();
    renderApp->add_flag("--alpha", render.alpha,
                        "alpha channel: 1 where a camera ray meets an object, 0 on the background");
    addGoalOptions(*renderApp, render);

    renderApp->add_flag("--distributed", render.distributed,
                        "share the render between the ranks of an MPI job (automatic under mpirun or srun; "
                        "docs/cluster.md)");
    // The terminal workflow: render's --preview, --continue, --region, --crop; watch; view
    // (cli/terminal_options.hpp).
    addRenderTerminalOptions(*renderApp, render);
  }
  RenderOptions watch;
  CLI::App* watchApp = nullptr;
  AntialiasingOptionFlags watchAntialiasing;
  if (wanted("watch")) {
    watchApp = app.add_subcommand("watch", watchSummary);
    addSceneInput(*watchApp, watch.input);
    addSizeOptions(*watchApp, watch.size);
    watchAntialiasing = addAntialiasingOptions(*watchApp, watch.antialiasing);
    addWatchOptions(*watchApp, watch);
  }
  ViewOptions view;
  CLI::App* viewApp = wanted("view") ? addViewCommand(app, view) : nullptr;

  CheckOptions check;
  CLI::App* checkApp = nullptr;
  if (wanted("check")) {
    checkApp = app.add_subcommand("check", "parse and evaluate a scene, print a summary");
    addSceneInput(*checkApp, check.input);
    CLI::Option* checkJson = checkApp->add_flag(
        "--json", check.json, "print the evaluated scene graph as JSON (docs/scene-json.md)");
    checkApp
        ->add_option_function<std::string>(
            "--diagnostics", [&check](const std::string& format) { check.diagnosticsJson = format == "json"; },
            "text: errors and warnings on stderr (the default); json: as JSON on stdout "
            "(docs/diagnostics-json.md)")
        ->check(CLI::IsMember({"text", "json"}))
        ->excludes(checkJson);
  }

  ExportOptions exportPov;
  CLI::App* exportApp = nullptr;
  if (wanted("export-pov")) {
    exportApp = app.add_subcommand("export-pov", "write the scene as POV-Ray 3.7 SDL");
    addSceneInput(*exportApp, exportPov.input);
    exportApp->add_option("-o,--output", exportPov.output, ".pov file")->required();
    addSizeOptions(*exportApp, exportPov.size);
  }

  CompareOptions compare;
  CLI::App* compareApp = nullptr;
  AntialiasingOptionFlags compareAntialiasing;
  if (wanted("compare")) {
    compareApp =
        app.add_subcommand("compare", "render with hillray and POV-Ray, and measure the difference");
    addSceneInput(*compareApp, compare.input);
    addSizeOptions(*compareApp, compare.size);
    compareAntialiasing = addAntialiasingOptions(*compareApp, compare.antialiasing);
    compareApp->add_option("--threads", compare.threads, "worker threads (0: one per core)")
        ->check(CLI::Range(0, 1024));
    compareApp->add_option("--diff", compare.differenceImage,
                           "difference image, |a - b| x 16 (default: SCENE-STEM-diff.png)");
    compareApp->add_option("--heat-map", compare.heatMap,
                           "false-colour image of the differences, scaled to the largest");
    compareApp->add_option("--side-by-side", compare.sideBySide,
                           "hillray's render, POV-Ray's and the heat map in one image");
    compareApp->add_option("--worst", compare.worstPixels, "print the N pixels that differ most")
        ->check(CLI::Range(0, 1000000))
        ->capture_default_str();
    compareApp->add_option("--min-match", compare.minMatch,
                           "exit status 3 if fewer than P % of the channel values are equal")
        ->check(CLI::Range(0.0, 100.0));
    compareApp->add_option("--povray-image", compare.povrayImage, "also keep POV-Ray's render here");
    compareApp->add_option("--hillray-image", compare.hillrayImage, "also keep hillray's render here");
  }

  AccuracyOptions accuracy;
  CLI::App* accuracyApp = nullptr;
  if (wanted("accuracy")) {
    accuracyApp = app.add_subcommand(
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
    accuracyApp->add_flag("--distributed", accuracy.distributed,
                          "share the renders between the ranks of an MPI job (automatic under mpirun or srun; "
                          "docs/cluster.md)");
    addDialOptions(*accuracyApp, accuracy);
  }

  if (manSections) {
    std::cout << manPageSections(app);
    return exitSuccess;
  }
  if (const std::optional<int> status = parseCommandLine(app, argv[0], *arguments)) return *status;
  const auto parsed = [](const CLI::App* command) { return command != nullptr && command->parsed(); };
  if (parsed(renderApp)) {
    render.antialiasingGiven = renderAntialiasing.given();
    render.bitDepthGiven = bitDepth->count() > 0;
    return renderCommand(render);
  }
  if (parsed(watchApp)) {
    watch.antialiasingGiven = watchAntialiasing.given();
    watch.bitDepthGiven = watchApp->get_option("--bit-depth")->count() > 0;
    return watchCommand(watch);
  }
  if (parsed(viewApp)) return viewCommand(view);
  if (parsed(checkApp)) return checkCommand(check);
  if (parsed(exportApp)) return exportPovCommand(exportPov);
  if (parsed(compareApp)) {
    compare.antialiasingGiven = compareAntialiasing.given();
    return compareCommand(compare);
  }
  if (parsed(accuracyApp)) return accuracyCommand(accuracy);
  return exitUsageError;
}
