#include "render/renderer.hpp"

#include "render/camera.hpp"
#include "render/default_camera.hpp"
#include "render/intersection.hpp"
#include "render/whitted.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>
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

}  // namespace

Image renderScene(const Scene& scene, const RenderSettings& settings) {
  if (settings.width <= 0 || settings.height <= 0) {
    throw std::invalid_argument("image width and height must be positive");
  }
  const PerspectiveCamera camera(cameraFor(scene), settings.width, settings.height);
  const SceneIntersector intersector(scene);
  const WhittedTracer tracer(scene, intersector);
  const std::unique_ptr<Antialiaser> antialiaser = makeAntialiaser(settings.antialiasing);
  const SampleTracer trace = [&](double x, double y) {
    return tracer.radiance(camera.generateRay(x, y));
  };

  Image image(settings.width, settings.height);
  const std::vector<Tile> tiles = tilesOf(settings.width, settings.height);
  const int total = static_cast<int>(tiles.size());
  std::atomic<int> nextTile{0};
  std::atomic<int> tilesDone{0};
  std::mutex mutex;
  std::condition_variable tileFinished;

  auto work = [&] {
    for (int index = nextTile++; index < total; index = nextTile++) {
      antialiaser->renderTile(tiles[index], trace, image);
      if (++tilesDone == total) {
        const std::lock_guard lock(mutex);  // so the notification cannot slip past the wait
        tileFinished.notify_one();
      }
    }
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
  return image;
}

}  // namespace hillray
