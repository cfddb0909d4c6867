// What each adaptive antialiasing method's accuracy costs in time: examples/showcase.sdl
// rendered with POV-Ray's methods 1 and 2 (hillray's pov1/pov2, sample for sample) and with
// hillray's own adaptive method, at several settings and two sizes, on 2 threads (the CI
// machine's cores). Each benchmark reports its time per render and, as counters, its RMSE
// against a converged reference (jitter 16 x 16 per pixel, in 8-bit steps) and its primary
// rays per pixel, so error per unit of time can be read off directly (docs/antialiasing.md).
#include "grammar/parser.hpp"
#include "interpreter/interpreter.hpp"
#include "render/antialiasing.hpp"
#include "render/image_error.hpp"
#include "render/render_statistics.hpp"
#include "render/renderer.hpp"

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <utility>

namespace {

using namespace hillray;

struct LoadedShowcase {
  ast::Program program;  // outlives the scene, whose provenance points into it
  Evaluation evaluation;
};

const Scene& showcase() {
  static const LoadedShowcase loaded = [] {
    LoadedShowcase result;
    result.program = parseFile(HILLRAY_SOURCE_DIR "/examples/showcase.sdl");
    result.evaluation = evaluate(result.program);
    return result;
  }();
  return loaded.evaluation.scene;
}

RenderSettings sized(int width) {
  RenderSettings settings;
  settings.width = width;
  settings.height = width * 3 / 4;
  settings.threads = 2;
  return settings;
}

const Image& reference(int width) {
  static std::map<int, Image> references;
  auto found = references.find(width);
  if (found == references.end()) {
    RenderSettings settings = sized(width);
    settings.antialiasing.method = AntialiasingMethod::jitter;
    settings.antialiasing.samplesPerAxis = 16;
    settings.antialiasing.seed = 0x5eed;
    found = references.emplace(width, renderScene(showcase(), settings)).first;
  }
  return found->second;
}

void renderWith(benchmark::State& state, AntialiasingMethod method, double threshold, int depth) {
  const int width = static_cast<int>(state.range(0));
  RenderSettings settings = sized(width);
  settings.antialiasing.method = method;
  settings.antialiasing.threshold = threshold;
  settings.antialiasing.depth = depth;
  const Image& converged = reference(width);
  Image image;
  for (auto _ : state) {
    image = renderScene(showcase(), settings);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  RenderStatistics statistics;
  settings.statistics = &statistics;
  renderScene(showcase(), settings);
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
  };
  for (const Setting& s : settings) {
    benchmark::RegisterBenchmark((std::string("BM_Showcase/") + s.name).c_str(),
                                 [s](benchmark::State& state) { renderWith(state, s.method, s.threshold, s.depth); })
        ->Arg(160)
        ->Arg(640)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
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
