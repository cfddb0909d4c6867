// What each adaptive antialiasing method's accuracy costs in time: examples/showcase.sdl (at
// 160x120 and 640x480) and the held-out golden scene tests/golden/heldout/cubes_and_spheres.sdl
// (at 160x120) rendered with POV-Ray's methods 1 and 2 (hillray's pov1/pov2, sample for sample)
// and with hillray's own adaptive method at several settings, on 2 threads (the CI machine's
// cores). Each benchmark reports its time per render and, as counters, its RMSE
// against a converged reference (jitter 16 x 16 per pixel, in 8-bit steps) and its primary
// rays per pixel, so error per unit of time can be read off directly (docs/antialiasing.md).
#include "grammar/parser.hpp"
#include "image/image_error.hpp"
#include "interpreter/interpreter.hpp"
#include "render/antialiasing.hpp"
#include "render/render_statistics.hpp"
#include "render/renderer.hpp"

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace hillray;

struct LoadedScene {
  ast::Program program;  // outlives the scene, whose provenance points into it
  Evaluation evaluation;
};

const Scene& scene(const std::string& path) {
  static std::map<std::string, LoadedScene> loaded;
  auto found = loaded.find(path);
  if (found == loaded.end()) {
    LoadedScene result;
    result.program = parseFile(std::string(HILLRAY_SOURCE_DIR) + "/" + path);
    result.evaluation = evaluate(result.program);
    found = loaded.emplace(path, std::move(result)).first;
  }
  return found->second.evaluation.scene;
}

RenderSettings sized(int width) {
  RenderSettings settings;
  settings.width = width;
  settings.height = width * 3 / 4;
  settings.threads = 2;
  return settings;
}

const Image& reference(const std::string& path, int width) {
  static std::map<std::pair<std::string, int>, Image> references;
  auto found = references.find({path, width});
  if (found == references.end()) {
    RenderSettings settings = sized(width);
    settings.antialiasing.method = AntialiasingMethod::jitter;
    settings.antialiasing.samplesPerAxis = 16;
    settings.antialiasing.seed = 0x5eed;
    found = references.emplace(std::pair{path, width}, renderScene(scene(path), settings)).first;
  }
  return found->second;
}

void renderWith(benchmark::State& state, const std::string& path, AntialiasingMethod method,
                double threshold, int depth) {
  const int width = static_cast<int>(state.range(0));
  RenderSettings settings = sized(width);
  settings.antialiasing.method = method;
  settings.antialiasing.threshold = threshold;
  settings.antialiasing.depth = depth;
  const Scene& rendered = scene(path);
  const Image& converged = reference(path, width);
  Image image;
  for (auto _ : state) {
    image = renderScene(rendered, settings);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  RenderStatistics statistics;
  settings.statistics = &statistics;
  renderScene(rendered, settings);
  state.counters["rmse"] = measureError(image, converged).all.rmse;
  state.counters["rays_per_pixel"] = static_cast<double>(statistics.rays(RayKind::primary)) /
                                     (double(settings.width) * settings.height);
}

void registerAll() {
  struct Setting {
    const char* name;
    AntialiasingMethod method;
    double threshold;
    int depth;
  };
  const Setting settings[] = {
      {"pov1/a=0.3/r=3", AntialiasingMethod::pov1, 0.3, 3},
      {"pov1/a=0.1/r=3", AntialiasingMethod::pov1, 0.1, 3},
      {"pov1/a=0.1/r=4", AntialiasingMethod::pov1, 0.1, 4},
      {"pov2/a=0.3/r=3", AntialiasingMethod::pov2, 0.3, 3},
      {"pov2/a=0.1/r=3", AntialiasingMethod::pov2, 0.1, 3},
      {"pov2/a=0.1/r=4", AntialiasingMethod::pov2, 0.1, 4},
      {"adaptive/a=0.2", AntialiasingMethod::adaptive, 0.2, 0},
      {"adaptive/a=0.1", AntialiasingMethod::adaptive, 0.1, 0},
      {"adaptive/a=0.05", AntialiasingMethod::adaptive, 0.05, 0},
      {"adaptive/a=0.02", AntialiasingMethod::adaptive, 0.02, 0},
      {"adaptive/a=0.01", AntialiasingMethod::adaptive, 0.01, 0},
  };
  struct BenchScene {
    const char* name;
    const char* path;
    std::vector<int> widths;
  };
  const BenchScene scenes[] = {{"BM_Showcase/", "examples/showcase.sdl", {160, 640}},
                          {"BM_CubesAndSpheres/", "tests/golden/heldout/cubes_and_spheres.sdl", {160}}};
  for (const BenchScene& sc : scenes) {
    for (const Setting& s : settings) {
      const std::string path = sc.path;
      benchmark::internal::Benchmark* bench = benchmark::RegisterBenchmark(
          (std::string(sc.name) + s.name).c_str(),
          [path, s](benchmark::State& state) { renderWith(state, path, s.method, s.threshold, s.depth); });
      for (int width : sc.widths) bench->Arg(width);
      bench->Unit(benchmark::kMillisecond)->UseRealTime();
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  registerAll();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
