#include "render/renderer.hpp"

#include "render/camera.hpp"
#include "render/default_camera.hpp"
#include "render/intersection.hpp"
#include "render/whitted.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

namespace hillray {
namespace {

std::vector<Tile> tilesOf(int width, int height) {
  std::vector<Tile> tiles;
  for (int y = 0; y < height; y += tileSize) {
    for (int x = 0; x < width; x += tileSize) {
      tiles.push_back({x, y, std::min(x + tileSize, width), std::min(y + tileSize, height)});
    }
  }
  return tiles;
}

int threadCount(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

struct TraceContext {
  const Scene& scene;
  const SceneIntersector& intersector;
  const PerspectiveCamera& camera;
  int maxRecursionDepth;
  InteriorStack cameraInteriors;  // what the camera's eye is inside
};

// The camera-ray tracer for one set of effects; the dispatch table below holds one per set,
// so the effects are chosen once per render, never per ray.
template <unsigned EffectBits>
SampleTracer makeSampleTracer(const TraceContext& context) {
  return [tracer = WhittedTracer<Effects{EffectBits}>(context.scene, context.intersector,
                                                      context.maxRecursionDepth,
                                                      context.cameraInteriors),
          &camera = context.camera](double x, double y) {
    return tracer.radiance(camera.generateRay(x, y));
  };
}

using SampleTracerFactory = SampleTracer (*)(const TraceContext&);

template <unsigned... EffectBits>
constexpr std::array<SampleTracerFactory, sizeof...(EffectBits)> sampleTracerTable(
    std::integer_sequence<unsigned, EffectBits...>) {
  return {&makeSampleTracer<EffectBits>...};
}

constexpr auto sampleTracers =
    sampleTracerTable(std::make_integer_sequence<unsigned, Effects::combinations>{});

// Coverage for --alpha: 1 where the camera ray meets an object.
SampleTracer makeCoverageTracer(const TraceContext& context) {
  return [&intersector = context.intersector, &camera = context.camera](double x, double y) {
    SurfaceInteraction hit;
    return Color(intersector.intersect(camera.generateRay(x, y), infinity, hit) ? 1.0 : 0.0);
  };
}

}  // namespace

Image renderScene(const Scene& scene, const RenderSettings& settings) {
  if (settings.width <= 0 || settings.height <= 0) {
    throw std::invalid_argument("image width and height must be positive");
  }
  const PerspectiveCamera camera(cameraFor(scene), settings.width, settings.height);
  const SceneIntersector intersector(scene);
  const int maxDepth = settings.maxRecursionDepth.value_or(scene.settings.maxRecursionDepth);
  const Effects effects =
      settings.allEffectsPath ? allEffects : liveEffects(scene, settings.shadows, maxDepth);
  // With shadows off, even the all-effects path must not cast feelers.
  const Effects traced{settings.shadows ? effects.bits : effects.bits & ~unsigned(Effects::shadows)};
  const TraceContext context{scene, intersector, camera, maxDepth,
                             effects.has(Effects::refraction) ? interiorsAround(scene, camera.eye())
                                                              : InteriorStack{}};
  const SampleTracer trace = sampleTracers[traced.bits](context);
  const SampleTracer coverage = makeCoverageTracer(context);
  const std::unique_ptr<Antialiaser> antialiaser = makeAntialiaser(settings.antialiasing);
  const auto start = std::chrono::steady_clock::now();

  Image image(settings.width, settings.height);
  Image coverageImage;
  if (settings.alpha) coverageImage = Image(settings.width, settings.height);
  ThreadCounters totals;
  const std::vector<Tile> tiles = tilesOf(settings.width, settings.height);
  const int total = static_cast<int>(tiles.size());
  std::atomic<int> nextTile{0};
  std::atomic<int> tilesDone{0};
  std::mutex mutex;
  std::condition_variable tileFinished;

  auto work = [&] {
    threadCounters() = ThreadCounters{};
    for (int index = nextTile++; index < total; index = nextTile++) {
      antialiaser->renderTile(tiles[index], trace, image);
      if (settings.alpha) {
        const ThreadCounters counted = threadCounters();  // the coverage pass is not counted
        antialiaser->renderTile(tiles[index], coverage, coverageImage);
        threadCounters() = counted;
      }
      if (++tilesDone == total) {
        const std::lock_guard lock(mutex);  // so the notification cannot slip past the wait
        tileFinished.notify_one();
      }
    }
    const std::lock_guard lock(mutex);
    totals.merge(threadCounters());
  };

  const int workers = std::min(threadCount(settings.threads), std::max(total, 1));
  std::vector<std::jthread> threads;
  threads.reserve(workers);
  for (int i = 0; i < workers; ++i) threads.emplace_back(work);

  if (settings.onProgress) {
    using namespace std::chrono_literals;
    std::unique_lock lock(mutex);
    int reported = -1;
    // Reports ten times a second at most, and once at the end.
    while (reported < total) {
      tileFinished.wait_for(lock, 100ms, [&] { return tilesDone.load() == total; });
      const int done = tilesDone.load();
      if (done != reported) {
        reported = done;
        settings.onProgress(done, total);
      }
    }
  }
  threads.clear();  // joins

  if (settings.alpha) {
    image.alpha.resize(coverageImage.pixels.size());
    for (size_t i = 0; i < coverageImage.pixels.size(); ++i) image.alpha[i] = coverageImage.pixels[i].r;
  }
  if (settings.statistics != nullptr) {
    RenderStatistics& statistics = *settings.statistics;
    statistics = RenderStatistics{};
    statistics.width = settings.width;
    statistics.height = settings.height;
    statistics.samplesPerPixel = nominalSamplesPerPixel(settings.antialiasing);
    statistics.effects = traced;
    statistics.maxRecursionDepth = maxDepth;
    statistics.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    statistics.counters = totals;
  }
  return image;
}

}  // namespace hillray
