#include "cli/commands.hpp"

#include "cli/scene_loading.hpp"

#include "cli/accuracy/target_render.hpp"
#include "cli/antialiasing_options.hpp"
#include "cli/diagnostics_json.hpp"
#include "cli/error_reporting.hpp"
#include "cli/exit_status.hpp"
#include "cli/frames.hpp"
#include "cli/progress_bar.hpp"
#include "cli/render_job.hpp"
#include "cli/scene_json.hpp"
#include "grammar/parser.hpp"
#include "image/image_compare.hpp"
#include "image/image_difference_maps.hpp"
#include "image/image_io.hpp"
#include "interpreter/file_search.hpp"
#include "interpreter/interpreter.hpp"
#include "platform/atomic_file.hpp"
#include "platform/temporary_directory.hpp"
#include "povray/pov_export.hpp"
#include "povray/povray_antialiasing.hpp"
#include "povray/povray_runner.hpp"
#include "render/default_camera.hpp"
#include "render/renderer.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <new>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace hillray::cli {
namespace {

std::string formatVector(const Vec3& v) {
  std::ostringstream out;
  out << v.x << " " << v.y << " " << v.z;
  return out.str();
}

Image renderWithProgress(const Scene& scene, RenderSettings settings, const MessageOptions& messages) {
  if (messages.quiet) return renderScene(scene, settings);
  ProgressBar progress("rendering");
  settings.onProgress = [&progress](int done, int total) { progress.update(done, total); };
  try {
    return renderScene(scene, settings);
  } catch (const std::bad_alloc&) {
    throw std::runtime_error("out of memory rendering the " + std::to_string(settings.width) + "x" +
                             std::to_string(settings.height) + " image (building its acceleration "
                             "structures, or the image itself)");
  }
}

// -o's default: the scene's name with .png, in the current directory (as POV-Ray writes its
// image in the current directory).
std::filesystem::path defaultOutput(const SceneInput& input) {
  return input.scene.stem().string() + ".png";
}

// The scene of each frame: the program parsed once, evaluated with the command line's names
// and the frame's; a warning is printed once, by the first frame that gives it.
class FrameScenes {
 public:
  explicit FrameScenes(const SceneInput& input)
      : input_(input), names_(commandLineNames(input.definitions)), program_(parseSceneFile(input.scene)) {}

  // The names bound before the scene runs: the command line's and the frame's.
  NamedValues names(const NamedValues& frameNames) const { return mergedNames(names_, frameNames); }

  Evaluation evaluate(const NamedValues& frameNames) {
    Evaluation evaluation = evaluateScene(program_, input_, names(frameNames));
    std::vector<Diagnostic> fresh;
    for (const Diagnostic& warning : evaluation.warnings) {
      if (reported_.insert(formatDiagnostic(warning)).second) fresh.push_back(warning);
    }
    reportWarnings(fresh, input_.messages);
    return evaluation;
  }

 private:
  const SceneInput& input_;
  NamedValues names_;
  ast::Program program_;
  std::set<std::string> reported_;
};

}  // namespace

int renderCommand(const RenderOptions& options) {
  return reportingErrors(options.input.messages, [&] {
    checkAntialiasingOptionsApply(options.antialiasing.method, options.antialiasingGiven);
    const std::filesystem::path output =
        options.output.empty() ? defaultOutput(options.input) : options.output;
    RenderOptions job = options;  // with each image's own output name
    if (options.targetRmse || options.timeBudget) {
      if (!options.frames.empty()) throw UsageError("--target-rmse and --time-budget render one image, not --frames");
      job.output = withoutFramePattern(output);
      return renderToGoal(job);
    }
    if (options.frames.empty()) {
      if (hasFrameNumber(output)) {
        throw UsageError("-o " + output.string() + " has a frame number but no --frames is given");
      }
      job.output = withoutFramePattern(output);
      checkRenderOutput(job.output, options);
      FrameScenes scenes(options.input);
      const Evaluation evaluation = scenes.evaluate({});
      return renderToFile(evaluation, scenes.names({}), job);
    }
    // --frames A:B: the scene evaluated again for each frame, with its clock.
    const FrameRange range = parseFrameRange(options.frames);
    for (const auto& [name, value] : commandLineNames(options.input.definitions)) {
      if (name == "clock") {
        throw UsageError("-D clock and --frames both set `clock`: --frames sets it for each frame");
      }
    }
    checkRenderOutput(frameOutputPath(output, range.first, range), options);
    // --continue: a frame written whole (its image, no state file) is done, and they are all
    // named in one line; the interrupted frame is continued, the frames after it rendered.
    std::vector<int> finished;
    for (int frame = range.first; options.continueRender && frame <= range.last; ++frame) {
      const std::filesystem::path image = frameOutputPath(output, frame, range);
      std::error_code error;
      if (std::filesystem::exists(image, error) && !std::filesystem::exists(stateFileFor(image), error)) {
        finished.push_back(frame);
      }
    }
    if (!finished.empty() && !options.input.messages.quiet) {
      std::cerr << "hillray: " << output.string() << ": " << skippedFramesMessage(finished) << "\n";
    }
    FrameScenes scenes(options.input);
    auto nextFinished = finished.begin();
    for (int frame = range.first; frame <= range.last; ++frame) {
      if (nextFinished != finished.end() && *nextFinished == frame) {
        ++nextFinished;
        continue;
      }
      job.output = frameOutputPath(output, frame, range);
      const NamedValues frameNames{{"clock", clockAt(range, frame)}};
      const Evaluation evaluation = scenes.evaluate(frameNames);
      const int status = renderToFile(evaluation, scenes.names(frameNames), job);
      if (status != int(exitSuccess)) return status;  // interrupted: no later frame is started
    }
    return int(exitSuccess);
  });
}

namespace {

// check --diagnostics json: every error and warning, as JSON on stdout; exit status 1 if there
// is an error (a warning, under --warnings-as-errors).
int checkDiagnosticsJson(const CheckOptions& options) {
  std::vector<Diagnostic> diagnostics;
  const auto print = [&] {
    std::cout << diagnosticsToJson(diagnostics);
    for (const Diagnostic& diagnostic : diagnostics) {
      if (diagnostic.severity == Severity::error) return int(exitSceneError);
    }
    return int(exitSuccess);
  };
  const NamedValues names = commandLineNames(options.input.definitions);  // a UsageError escapes
  try {
    const ast::Program program = parseSceneFile(options.input.scene);
    const Evaluation evaluation = evaluateScene(program, options.input, names);
    diagnostics = options.input.messages.warningsAsErrors ? warningsAsErrors(evaluation.warnings)
                                                          : evaluation.warnings;
    return print();  // while the program and evaluation hold the files
  } catch (const SourceError& error) {
    diagnostics = error.diagnostics();
    return print();  // while the error holds the file
  } catch (const std::exception& error) {
    diagnostics = {Diagnostic{Severity::error, {}, error.what(), {}}};
    return print();
  }
}

}  // namespace

int checkCommand(const CheckOptions& options) {
  return reportingErrors(options.input.messages, [&] {
    if (options.diagnosticsJson) return checkDiagnosticsJson(options);
    const LoadedScene loaded = loadScene(options.input);
    const Scene& scene = loaded.evaluation.scene;
    if (options.json) {
      std::cout << sceneToJson(scene, cameraFor(scene));
      return int(exitSuccess);
    }
    std::cout << "scene: " << options.input.scene.string() << "\n";
    std::cout << "objects: " << scene.objects.size() << "\n";
    for (const auto& [kind, count] : scene.objectCountsByKind()) {
      std::cout << "  " << kind << ": " << count << "\n";
    }
    std::cout << "lights: " << scene.lights.size() << "\n";
    const CameraSpec camera = cameraFor(scene);
    std::cout << "camera: eye " << formatVector(camera.eye) << "  look " << formatVector(camera.look)
              << "  up " << formatVector(camera.up) << "  viewAngle " << camera.viewAngleDegrees
              << (scene.camera ? "" : "  (default framing)") << "\n";
    std::cout << "background: " << formatVector(scene.settings.background) << "\n";
    std::cout << "globalAmbient: " << formatVector(scene.settings.globalAmbient) << "\n";
    std::cout << "warnings: " << loaded.evaluation.warnings.size() << "\n";
    return int(exitSuccess);
  });
}

int exportPovCommand(const ExportOptions& options) {
  return reportingErrors(options.input.messages, [&] {
    const LoadedScene loaded = loadScene(options.input);
    const Scene& scene = loaded.evaluation.scene;
    std::vector<std::string> inexact;
    platform::writeTextFileAtomically(
        options.output,
        exportPov(scene, cameraFor(scene), options.size.width, options.size.height, inexact));
    for (const std::string& what : inexact) std::cerr << "warning: POV-Ray cannot show " << what << "\n";
    return int(exitSuccess);
  });
}

namespace {

void printWorstPixels(const std::vector<PixelDifference>& worst) {
  if (worst.empty()) return;
  std::printf("worst pixels (x y from the top left: hillray, POV-Ray, largest channel difference):\n");
  for (const PixelDifference& pixel : worst) {
    std::printf("  %4d %4d   %3d %3d %3d   %3d %3d %3d   %3d\n", pixel.x, pixel.y, pixel.a[0],
                pixel.a[1], pixel.a[2], pixel.b[0], pixel.b[1], pixel.b[2], pixel.difference);
  }
}

}  // namespace

int compareCommand(const CompareOptions& options) {
  return reportingErrors(options.input.messages, [&] {
    checkAntialiasingOptionsApply(options.antialiasing.method, options.antialiasingGiven);
    const std::optional<std::vector<std::string>> povrayOptions =
        povrayAntialiasingOptions(options.antialiasing);
    if (!povrayOptions) {
      throw UsageError("compare --aa " +
                       std::string(antialiasingMethod(options.antialiasing.method).name) +
                       ": POV-Ray has no such method (compare takes none, pov1 or pov2)");
    }
    if (!povrayAvailable()) throw std::runtime_error("`povray` is not installed (scripts/install-deps)");
    std::filesystem::path differencePath = options.differenceImage;
    if (differencePath.empty()) differencePath = options.input.scene.stem().string() + "-diff.png";
    for (const auto& path : {differencePath, options.heatMap, options.sideBySide,
                             options.povrayImage, options.hillrayImage}) {
      if (!path.empty()) checkRenderOutput(path, RenderOptions{});  // 8 bits, no alpha
    }
    const LoadedScene loaded = loadScene(options.input);
    const Scene& scene = loaded.evaluation.scene;
    const ImageSize& size = options.size;

    RenderSettings settings;
    settings.width = size.width;
    settings.height = size.height;
    settings.threads = options.threads;
    settings.antialiasing = options.antialiasing;
    const Image8 ours = quantise(renderWithProgress(scene, settings, options.input.messages));

    const platform::TemporaryDirectory work("hillray-compare-");
    const std::filesystem::path povFile = work.path() / "scene.pov";
    std::vector<std::string> inexact;
    platform::writeTextFileAtomically(
        povFile, exportPov(scene, cameraFor(scene), size.width, size.height, inexact));
    for (const std::string& what : inexact) {
      std::cerr << "warning: POV-Ray cannot show " << what << " (the images differ there)\n";
    }
    const Image8 theirs = renderWithPovray(povFile, size.width, size.height,
                                           work.path() / "povray.png", *povrayOptions);

    const ImageDifference difference = compareImages(ours, theirs);
    writeImage8(differencePath, difference.differenceImage);
    if (!options.heatMap.empty()) writeImage8(options.heatMap, heatMap(ours, theirs));
    if (!options.sideBySide.empty()) {
      const Image8 panels[] = {ours, theirs, heatMap(ours, theirs)};
      writeImage8(options.sideBySide, sideBySide(panels));
    }
    if (!options.povrayImage.empty()) writeImage8(options.povrayImage, theirs);
    if (!options.hillrayImage.empty()) writeImage8(options.hillrayImage, ours);

    std::printf("size: %dx%d\n", size.width, size.height);
    std::printf("exact match: %.4f %% (%lld of %lld channel values)\n", difference.exactMatchPercent,
                difference.equalValues, difference.values);
    std::printf("max difference: %d\n", difference.maxDifference);
    std::printf("RMSE: %.6f\n", difference.rmse);
    std::printf("PSNR: %.2f dB\n", difference.psnr);
    printWorstPixels(worstPixels(ours, theirs, static_cast<std::size_t>(options.worstPixels)));
    std::printf("difference image: %s\n", differencePath.string().c_str());
    if (!options.heatMap.empty()) std::printf("heat map: %s\n", options.heatMap.string().c_str());
    if (!options.sideBySide.empty()) {
      std::printf("side by side: %s\n", options.sideBySide.string().c_str());
    }
    std::fflush(stdout);
    if (options.minMatch && difference.exactMatchPercent < *options.minMatch) {
      std::fprintf(stderr, "hillray: compare: exact match %.4f %% is below --min-match %g %%\n",
                   difference.exactMatchPercent, *options.minMatch);
      return int(exitBelowMinMatch);
    }
    return int(exitSuccess);
  });
}

}  // namespace hillray::cli
