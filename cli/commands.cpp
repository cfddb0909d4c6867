#include "cli/commands.hpp"

#include "cli/scene_loading.hpp"

#include "cli/distributed_render.hpp"
#include "cli/progress_bar.hpp"
#include "cli/render_job.hpp"
#include "cli/scene_json.hpp"
#include "grammar/parser.hpp"
#include "image/image_compare.hpp"
#include "image/image_io.hpp"
#include "interpreter/file_search.hpp"
#include "interpreter/interpreter.hpp"
#include "platform/atomic_file.hpp"
#include "platform/temporary_directory.hpp"
#include "povray/pov_export.hpp"
#include "povray/povray_runner.hpp"
#include "render/default_camera.hpp"
#include "render/renderer.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace hillray::cli {
namespace {


// Runs a command body, turning the errors a user can cause into messages and exit status 1.
template <typename Body>
int reportingErrors(Body&& body) {
  try {
    return body();
  } catch (const SourceError& error) {
    std::cerr << error.what();  // the formatted diagnostic (its source may be gone by now)
  } catch (const std::exception& error) {
    std::cerr << "hillray: error: " << error.what() << "\n";
  }
  return 1;
}

std::string formatVector(const Vec3& v) {
  std::ostringstream out;
  out << v.x << " " << v.y << " " << v.z;
  return out.str();
}

Image renderWithProgress(const Scene& scene, RenderSettings settings) {
  ProgressBar progress("rendering");
  settings.onProgress = [&progress](int done, int total) { progress.update(done, total); };
  return renderScene(scene, settings);
}


}  // namespace

int renderCommand(const RenderOptions& options) {
  return reportingErrors([&] {
    if (distributedLaunch(options)) return distributedRender(options);
    checkImageOutputPath(options.output, ImageWriteOptions{options.bitDepth, options.alpha});
    const LoadedScene loaded = loadScene(options.input);
    return renderToFile(loaded, options);
  });
}

int checkCommand(const CheckOptions& options) {
  return reportingErrors([&] {
    const LoadedScene loaded = loadScene(options.input);
    const Scene& scene = loaded.evaluation.scene;
    if (options.json) {
      std::cout << sceneToJson(scene, cameraFor(scene));
      return 0;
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
    return 0;
  });
}

int exportPovCommand(const ExportOptions& options) {
  return reportingErrors([&] {
    const LoadedScene loaded = loadScene(options.input);
    const Scene& scene = loaded.evaluation.scene;
    std::vector<std::string> inexact;
    platform::writeTextFileAtomically(
        options.output,
        exportPov(scene, cameraFor(scene), options.size.width, options.size.height, inexact));
    for (const std::string& what : inexact) std::cerr << "warning: POV-Ray cannot show " << what << "\n";
    return 0;
  });
}

int compareCommand(const CompareOptions& options) {
  return reportingErrors([&] {
    if (!povrayAvailable()) throw std::runtime_error("`povray` is not installed (scripts/install-deps)");
    std::filesystem::path differencePath = options.differenceImage;
    if (differencePath.empty()) differencePath = options.input.scene.stem().string() + "-diff.png";
    for (const auto& path : {differencePath, options.povrayImage, options.hillrayImage}) {
      if (!path.empty()) checkImageOutputPath(path);
    }
    const LoadedScene loaded = loadScene(options.input);
    const Scene& scene = loaded.evaluation.scene;
    const ImageSize& size = options.size;

    RenderSettings settings;
    settings.width = size.width;
    settings.height = size.height;
    settings.threads = options.threads;
    const Image8 ours = quantise(renderWithProgress(scene, settings));

    const platform::TemporaryDirectory work("hillray-compare-");
    const std::filesystem::path povFile = work.path() / "scene.pov";
    std::vector<std::string> inexact;
    platform::writeTextFileAtomically(
        povFile, exportPov(scene, cameraFor(scene), size.width, size.height, inexact));
    for (const std::string& what : inexact) {
      std::cerr << "warning: POV-Ray cannot show " << what << " (the images differ there)\n";
    }
    const Image8 theirs =
        renderWithPovray(povFile, size.width, size.height, work.path() / "povray.png");

    const ImageDifference difference = compareImages(ours, theirs);
    writeImage8(differencePath, difference.differenceImage);
    if (!options.povrayImage.empty()) writeImage8(options.povrayImage, theirs);
    if (!options.hillrayImage.empty()) writeImage8(options.hillrayImage, ours);

    std::printf("size: %dx%d\n", size.width, size.height);
    std::printf("exact match: %.4f %% (%lld of %lld channel values)\n", difference.exactMatchPercent,
                difference.equalValues, difference.values);
    std::printf("max difference: %d\n", difference.maxDifference);
    std::printf("RMSE: %.6f\n", difference.rmse);
    std::printf("PSNR: %.2f dB\n", difference.psnr);
    std::printf("difference image: %s\n", differencePath.string().c_str());
    return 0;
  });
}

}  // namespace hillray::cli
