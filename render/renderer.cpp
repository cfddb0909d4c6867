#include "render/renderer.hpp"

#include "render/camera.hpp"
#include "render/default_camera.hpp"
#include "render/intersection.hpp"
#include "render/lane_vectors.hpp"
#include "render/whitted.hpp"

#include <emmintrin.h>
#include <time.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace hillray {
namespace {

int threadCount(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

// The calling thread's CPU time so far, in seconds.
double threadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return double(now.tv_sec) + 1e-9 * double(now.tv_nsec);
}

// How often at most a worker wakes the calling thread to report finished tiles.
constexpr std::chrono::milliseconds reportInterval{25};

std::uint64_t raysCounted(const ThreadCounters& counters) {
  std::uint64_t total = 0;
  for (std::uint64_t n : counters.rays) total += n;
  return total;
}

struct TraceContext {
  const Scene& scene;
  const SceneIntersector& intersector;
  const PerspectiveCamera& camera;
  int maxRecursionDepth;
  InteriorStack cameraInteriors;  // what the camera's eye is inside
  std::optional<Backdrop> backdrop;  // the scene's backgroundImage, if any
};

// The Whitted tracer for one set of effects over the context's scene.
template <unsigned EffectBits>
WhittedTracer<Effects{EffectBits}> whittedTracerFor(const TraceContext& context) {
  return WhittedTracer<Effects{EffectBits}>(context.scene, context.intersector, context.maxRecursionDepth,
                                            context.cameraInteriors,
                                            context.backdrop ? &*context.backdrop : nullptr);
}

// The camera-ray tracer for one set of effects; the dispatch table below holds one per set,
// so the effects are chosen once per render, never per ray.
template <unsigned EffectBits>
SampleTracer makeSampleTracer(const TraceContext& context) {
  return [tracer = whittedTracerFor<EffectBits>(context), &camera = context.camera](double x, double y) {
    return tracer.radiance(camera.generateRay(x, y));
  };
}

// Each batch tracer's number, so that a thread's remembered candidate list (below) is never
// taken for another render's, whatever addresses that render's objects reuse.
std::atomic<std::uint64_t> batchTracersMade{0};

// The objects a cell of the image's camera rays may meet: the cells are tileSize pixels square,
// at multiples of tileSize (the renderer's tiles), and the list is made when a thread's packet
// first falls in a cell (SceneIntersector::cameraCandidates, from the cell's direction ranges:
// PerspectiveCamera::directionRangesThrough). A thread renders a tile's batches one after
// another, so each list serves the tile's packets.
struct CameraCell {
  std::uint64_t tracer = 0;  // batchTracersMade's number of the tracer it was made for; 0: none
  double x0 = 0.0, y0 = 0.0;
  SceneIntersector::CameraCandidates candidates;
};

// A thread's camera packet and cell, kept from batch to batch and shared by every tracer's
// instantiation (each keys what it keeps by its tracer's number). One per thread, not one per
// set of effects: a thread-local inside the template was a copy per instantiation, about 160 KB
// of thread-local storage that every new thread had to copy and zero page by page (on this
// project's VM a first touch of a page costs about 10 microseconds: 120 faults a render).
struct BatchScratch {
  CameraCell cell;
  // The packet's camera rays by coordinate, as the scene's packet tests and the shading read
  // them (SceneIntersector::intersectCameraPacket, WhittedTracer::radiancePacket): the eye in
  // every lane, written once per thread and tracer (eyeFor, the tracer's number), and each
  // packet's directions. No array of Rays lies between the camera and the colour.
  LaneVectors eye;
  LaneVectors directions;
  std::uint64_t eyeFor = 0;
  // Made afresh, their default values were written for every batch (2 KB per 16 pixels), and
  // every field is overwritten before it is read.
  SurfaceInteraction hits[SceneIntersector::packetCapacity];
};

BatchScratch& threadBatchScratch() {
  thread_local BatchScratch scratch;
  return scratch;
}

// The cell list for a packet of samples, or null where they do not lie in one cell (or lie
// left of or above the image, or a coordinate is NaN or huge).
const SceneIntersector::CameraCandidates* candidatesFor(CameraCell& cell, std::uint64_t tracer,
                                                        const PerspectiveCamera& camera,
                                                        const SceneIntersector& intersector,
                                                        const SamplePosition* packet, std::size_t n) {
  // The samples' least and greatest (x, y), four running pairs (a single running minimum was a
  // chain of dependent steps, 1.4 % of the held-out trace), and whether any is NaN.
  static_assert(sizeof(SamplePosition) == 2 * sizeof(double));
  const auto at = [&](std::size_t i) { return _mm_loadu_pd(&packet[i < n ? i : 0].x); };
  __m128d low[4], high[4], unordered = _mm_setzero_pd();
  for (std::size_t k = 0; k < 4; ++k) low[k] = high[k] = at(k);
  for (std::size_t i = 4; i < n; i += 4) {
    for (std::size_t k = 0; k < 4; ++k) {
      const __m128d v = at(i + k);
      low[k] = _mm_min_pd(low[k], v);
      high[k] = _mm_max_pd(high[k], v);
      unordered = _mm_or_pd(unordered, _mm_cmpunord_pd(v, v));
    }
  }
  for (std::size_t k = 0; k < 4; ++k) unordered = _mm_or_pd(unordered, _mm_cmpunord_pd(low[k], high[k]));
  if (_mm_movemask_pd(unordered) != 0) return nullptr;
  alignas(16) double least[2], most[2];
  _mm_store_pd(least, _mm_min_pd(_mm_min_pd(low[0], low[1]), _mm_min_pd(low[2], low[3])));
  _mm_store_pd(most, _mm_max_pd(_mm_max_pd(high[0], high[1]), _mm_max_pd(high[2], high[3])));
  static_assert((tileSize & (tileSize - 1)) == 0, "the cells' quotient below is exact for a power of two");
  constexpr double side = tileSize;
  constexpr double limit = 1e9;  // far beyond any image, well inside an int's range in cells
  if (!(least[0] >= 0.0 && least[1] >= 0.0 && most[0] < limit && most[1] < limit)) return nullptr;
  // Truncation is the floor of a non-negative number; side is a power of two, so the product
  // by its reciprocal is the exact quotient.
  const double x0 = double(int(least[0] * (1.0 / side))) * side;
  const double y0 = double(int(least[1] * (1.0 / side))) * side;
  if (!(most[0] <= x0 + side && most[1] <= y0 + side)) return nullptr;
  if (cell.tracer != tracer || cell.x0 != x0 || cell.y0 != y0) {
    // Screen offsets: screenX grows with x, screenY falls as y grows (each rounded step
    // monotone, so every sample's offsets lie between the cell's edges').
    const PerspectiveCamera::DirectionRanges ranges = camera.directionRangesThrough(
        camera.screenX(x0), camera.screenX(x0 + side), camera.screenY(y0 + side), camera.screenY(y0));
    intersector.cameraCandidates(RayRegionBoxTest(camera.eye(), ranges.low, ranges.high), cell.candidates);
    cell.tracer = tracer;
    cell.x0 = x0;
    cell.y0 = y0;
  }
  return &cell.candidates;
}

// The same tracer for a batch of samples: their camera rays go through the scene in packets
// of up to SceneIntersector::packetCapacity, then the packet's hits are shaded together
// (WhittedTracer::radiancePacket), each as radiance(ray) would. A packet whose samples lie in
// one cell tests the cell's candidate objects instead of walking the object BVH (the same
// hits, bit for bit).
template <unsigned EffectBits>
SampleBatchTracer makeSampleBatchTracer(const TraceContext& context) {
  return [tracer = whittedTracerFor<EffectBits>(context), &camera = context.camera,
          &intersector = context.intersector, number = ++batchTracersMade](
             std::span<const SamplePosition> positions, std::span<Color> colours) {
    constexpr std::size_t capacity = SceneIntersector::packetCapacity;
    BatchScratch& scratch = threadBatchScratch();
    CameraCell& cell = scratch.cell;
    SurfaceInteraction* const hits = scratch.hits;
    if (scratch.eyeFor != number) {
      for (int i = 0; i < LaneVectors::capacity; ++i) scratch.eye.set(i, camera.eye());
      scratch.eyeFor = number;
    }
    // The packets' directions straight from the samples' positions, their screen offsets
    // worked out in the camera's lanes (generateRay's own arithmetic, so the same bits).
    for (std::size_t first = 0; first < positions.size(); first += capacity) {
      const std::size_t n = std::min(capacity, positions.size() - first);
      const SamplePosition* packet = positions.data() + first;
      camera.directionsThroughPositions(packet, n, scratch.directions);
      const SceneIntersector::CameraCandidates* candidates =
          candidatesFor(cell, number, camera, intersector, packet, n);
      const std::uint32_t met = intersector.intersectCameraPacket(scratch.eye, scratch.directions, int(n),
                                                                  std::span<SurfaceInteraction>(hits, n), candidates);
      tracer.radiancePacket(camera.eye(), scratch.directions, int(n), std::span<const SurfaceInteraction>(hits, n),
                            met, colours.subspan(first, n));
    }
  };
}

struct SampleTracerFactories {
  SampleTracer (*one)(const TraceContext&);
  SampleBatchTracer (*batch)(const TraceContext&);
};

template <unsigned... EffectBits>
constexpr std::array<SampleTracerFactories, sizeof...(EffectBits)> sampleTracerTable(
    std::integer_sequence<unsigned, EffectBits...>) {
  return {SampleTracerFactories{&makeSampleTracer<EffectBits>, &makeSampleBatchTracer<EffectBits>}...};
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

const RenderSettings& checkedSize(const RenderSettings& settings) {
  if (settings.width <= 0 || settings.height <= 0) {
    throw std::invalid_argument("image width and height must be positive");
  }
  return settings;
}

Effects tracedEffects(const Scene& scene, const RenderSettings& settings, int maxDepth) {
  const Effects effects =
      settings.allEffectsPath ? allEffects : liveEffects(scene, settings.shadows, maxDepth);
  // With shadows off, even the all-effects path must not cast feelers.
  return Effects{settings.shadows ? effects.bits : effects.bits & ~unsigned(Effects::shadows)};
}

}  // namespace

std::vector<Tile> frameTiles(int width, int height) {
  std::vector<Tile> tiles;
  for (int y = 0; y < height; y += tileSize) {
    for (int x = 0; x < width; x += tileSize) {
      tiles.push_back({x, y, std::min(x + tileSize, width), std::min(y + tileSize, height)});
    }
  }
  return tiles;
}

std::vector<int> tilesMeeting(const std::vector<Tile>& tiles, const Tile& region) {
  std::vector<int> indices;
  for (size_t i = 0; i < tiles.size(); ++i) {
    const Tile& t = tiles[i];
    if (t.x0 < region.x1 && region.x0 < t.x1 && t.y0 < region.y1 && region.y0 < t.y1) {
      indices.push_back(static_cast<int>(i));
    }
  }
  return indices;
}

namespace {

// A worker's buffers for one tile at a time, reused from tile to tile (a tile is at most
// tileSize square): its colours when no frame holds them, its coverage and its alpha.
struct TileScratch {
  std::vector<Color> colours, coverage;
  std::vector<double> alpha;

  static ImageWindow windowOver(std::vector<Color>& pixels, const Tile& tile, int frameWidth, int frameHeight) {
    const int width = tile.x1 - tile.x0;
    pixels.resize(static_cast<size_t>(width) * static_cast<size_t>(tile.y1 - tile.y0));
    return ImageWindow(pixels.data(), width, tile.x0, tile.y0, tile.x1, tile.y1, frameWidth, frameHeight);
  }
  ImageWindow colourWindow(const Tile& tile, int frameWidth, int frameHeight) {
    return windowOver(colours, tile, frameWidth, frameHeight);
  }
  ImageWindow coverageWindow(const Tile& tile, int frameWidth, int frameHeight) {
    return windowOver(coverage, tile, frameWidth, frameHeight);
  }
};

}  // namespace

struct TileRenderer::Context {
  Context(const Scene& scene, const RenderSettings& settings)
      : settings(checkedSize(settings)),
        camera(cameraFor(scene), settings.width, settings.height),
        intersector(scene),
        maxDepth(settings.maxRecursionDepth.value_or(scene.settings.maxRecursionDepth)),
        traced(tracedEffects(scene, settings, maxDepth)),
        // Braces, not parentheses: clang before 16 has no parenthesised aggregate initialisation.
        trace{scene, intersector, camera, maxDepth,
              traced.has(Effects::refraction) ? interiorsAround(scene, camera.eye()) : InteriorStack{},
              Backdrop::forScene(scene, camera)},
        colourTracer(sampleTracers[traced.bits].one(trace)),
        colourBatchTracer(sampleTracers[traced.bits].batch(trace)),
        coverageTracer(makeCoverageTracer(trace)),
        antialiaser(makeAntialiaser(settings.antialiasing)),
        tiles(frameTiles(settings.width, settings.height)) {}

  // Tile `index`'s colours into `colours` (a window holding the tile) and, when
  // settings.alpha, its coverage into `scratch`'s alpha; counts into the calling thread's
  // counters (the coverage pass is not counted).
  void render(int index, ImageWindow colours, TileScratch& scratch) const {
    const Tile& tile = tiles[static_cast<size_t>(index)];
    antialiaser->renderTileInBatches(tile, colourTracer, colourBatchTracer, colours);
    if (!settings.alpha) return;
    const ThreadCounters counted = threadCounters();
    const ImageWindow coverage = scratch.coverageWindow(tile, settings.width, settings.height);
    antialiaser->renderTile(tile, coverageTracer, coverage);
    threadCounters() = counted;
    scratch.alpha.clear();
    for (int y = tile.y0; y < tile.y1; ++y) {
      for (int x = tile.x0; x < tile.x1; ++x) scratch.alpha.push_back(coverage.at(x, y).r);
    }
  }

  // Tile `index` into the frame `image`: its colours in place, its alpha copied in.
  void renderInto(int index, Image& image, TileScratch& scratch) const {
    const Tile& tile = tiles[static_cast<size_t>(index)];
    render(index, ImageWindow(image).part(tile.x0, tile.y0, tile.x1, tile.y1), scratch);
    if (!settings.alpha) return;
    std::size_t next = 0;
    for (int y = tile.y0; y < tile.y1; ++y) {
      for (int x = tile.x0; x < tile.x1; ++x) image.alpha[static_cast<size_t>(y) * image.width + x] = scratch.alpha[next++];
    }
  }

  // Tile `index` into the worker's buffers, then handed to `sink`.
  void renderInto(int index, TileSink& sink, TileScratch& scratch) const {
    const Tile& tile = tiles[static_cast<size_t>(index)];
    const ImageWindow colours = scratch.colourWindow(tile, settings.width, settings.height);
    render(index, colours, scratch);
    sink.take(index, colours, settings.alpha ? std::span<const double>(scratch.alpha) : std::span<const double>());
  }

  // Renders the tiles `indices` on settings.threads workers, each with scratch of its own,
  // `renderOne(tile, scratch)` rendering one: TileRenderer::renderTiles.
  template <typename RenderOne>
  std::vector<int> renderSet(std::span<const int> indices, const TileSetControl& control, const RenderOne& renderOne);

  void check(const Image& image) const {
    if (image.width != settings.width || image.height != settings.height ||
        image.pixels.size() != static_cast<size_t>(image.width) * image.height ||
        (settings.alpha && image.alpha.size() != image.pixels.size())) {
      throw std::invalid_argument("the image to render into is not the frame's size (TileRenderer::blankImage)");
    }
  }

  void check(std::span<const int> indices) const {
    for (int index : indices) {
      if (index < 0 || static_cast<size_t>(index) >= tiles.size()) {
        throw std::invalid_argument("tile " + std::to_string(index) + " is not a tile of the frame");
      }
    }
  }

  void addTime(std::chrono::steady_clock::time_point start) {
    const std::lock_guard lock(totalsMutex);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  // One thread's CPU time over its tiles, from one of `threadsAtOnce` threads rendering.
  void addCpuTime(double threadSeconds, int threadsAtOnce) {
    const std::lock_guard lock(totalsMutex);
    cpuSeconds += threadSeconds;
    threadsUsed = std::max(threadsUsed, threadsAtOnce);
  }

  const RenderSettings settings;
  const PerspectiveCamera camera;
  const SceneIntersector intersector;
  const int maxDepth;
  const Effects traced;
  const TraceContext trace;
  const SampleTracer colourTracer;
  const SampleBatchTracer colourBatchTracer;
  const SampleTracer coverageTracer;
  const std::unique_ptr<Antialiaser> antialiaser;
  const std::vector<Tile> tiles;

  std::atomic<std::uint64_t> rays{0};
  mutable std::mutex totalsMutex;
  ThreadCounters totals;
  double seconds = 0.0;
  double cpuSeconds = 0.0;
  int threadsUsed = 0;
};

TileRenderer::TileRenderer(const Scene& scene, const RenderSettings& settings)
    : context_(std::make_unique<Context>(scene, settings)) {}

TileRenderer::~TileRenderer() = default;

int TileRenderer::width() const { return context_->settings.width; }
int TileRenderer::height() const { return context_->settings.height; }
const std::vector<Tile>& TileRenderer::tiles() const { return context_->tiles; }

Image TileRenderer::blankImage() const {
  Image image(width(), height());
  if (context_->settings.alpha) image.alpha.assign(image.pixels.size(), 0.0);
  return image;
}

void TileRenderer::renderTile(int index, Image& image) {
  Context& context = *context_;
  const int indices[] = {index};
  context.check(indices);
  context.check(image);
  const auto start = std::chrono::steady_clock::now();
  const double cpuStart = threadCpuSeconds();
  const ThreadCounters saved = std::exchange(threadCounters(), ThreadCounters{});
  TileScratch scratch;
  context.renderInto(index, image, scratch);
  context.addCpuTime(threadCpuSeconds() - cpuStart, 1);
  const ThreadCounters counted = std::exchange(threadCounters(), saved);
  context.rays += raysCounted(counted);
  {
    const std::lock_guard lock(context.totalsMutex);
    context.totals.merge(counted);
  }
  context.addTime(start);
}

std::vector<int> TileRenderer::renderTiles(std::span<const int> indices, Image& image,
                                           const TileSetControl& control) {
  context_->check(image);
  return context_->renderSet(indices, control, [&](int index, TileScratch& scratch) {
    context_->renderInto(index, image, scratch);
  });
}

std::vector<int> TileRenderer::renderTiles(std::span<const int> indices, TileSink& sink,
                                           const TileSetControl& control) {
  return context_->renderSet(indices, control, [&](int index, TileScratch& scratch) {
    context_->renderInto(index, sink, scratch);
  });
}

template <typename RenderOne>
std::vector<int> TileRenderer::Context::renderSet(std::span<const int> indices, const TileSetControl& control,
                                                  const RenderOne& renderOne) {
  Context& context = *this;
  context.check(indices);
  if (control.shouldStop && control.shouldStop()) return {};  // a stop asked for already
  const auto start = std::chrono::steady_clock::now();
  const int total = static_cast<int>(indices.size());
  std::atomic<int> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards the three below
  std::condition_variable changed;
  std::vector<int> finishedQueue;
  std::chrono::steady_clock::time_point lastWake{};
  std::exception_ptr failure;
  const int workers = std::min(threadCount(context.settings.threads), total);
  int workersRunning = workers;

  auto work = [&] {
    const double cpuStart = threadCpuSeconds();
    threadCounters() = ThreadCounters{};
    std::uint64_t raysReported = 0;
    TileScratch scratch;
    int tile = -1;
    try {
      while (!stop.load()) {
        const int k = next++;
        if (k >= total) break;
        tile = indices[k];
        renderOne(tile, scratch);
        const std::uint64_t rays = raysCounted(threadCounters());
        context.rays += rays - raysReported;
        raysReported = rays;
        const std::lock_guard lock(mutex);  // so the notification cannot slip past the wait
        finishedQueue.push_back(indices[k]);
        // Waking the calling thread for every tile cost a few per cent of a small render's
        // CPU time in the kernel; at most every reportInterval is enough for progress (the
        // wait's own timeout picks up the rest, and the last worker's exit wakes it at once).
        const auto now = std::chrono::steady_clock::now();
        if (now - lastWake >= reportInterval) {
          lastWake = now;
          changed.notify_one();
        }
      }
    } catch (const std::exception& error) {
      const std::lock_guard lock(mutex);
      if (!failure) failure = std::make_exception_ptr(TileFailure(tile, error.what()));
      stop = true;
    } catch (...) {
      const std::lock_guard lock(mutex);
      if (!failure) failure = std::make_exception_ptr(TileFailure(tile, "an unknown error"));
      stop = true;
    }
    {
      const std::lock_guard lock(context.totalsMutex);
      context.totals.merge(threadCounters());
    }
    context.addCpuTime(threadCpuSeconds() - cpuStart, workers);
    const std::lock_guard lock(mutex);
    --workersRunning;
    changed.notify_one();
  };

  std::vector<std::jthread> threads;
  threads.reserve(workers);
  for (int i = 0; i < workers; ++i) threads.emplace_back(work);

  // The calling thread reports finished tiles and asks whether to stop.
  std::vector<int> finished;
  finished.reserve(indices.size());
  std::exception_ptr callbackFailure;
  {
    using namespace std::chrono_literals;
    std::unique_lock lock(mutex);
    for (;;) {
      changed.wait_for(lock, 4 * reportInterval, [&] { return !finishedQueue.empty() || workersRunning == 0; });
      const bool workersDone = workersRunning == 0;
      std::vector<int> batch;
      batch.swap(finishedQueue);
      lock.unlock();
      for (int index : batch) {
        finished.push_back(index);
        if (callbackFailure || !control.onTileDone) continue;
        try {
          control.onTileDone(index);
        } catch (...) {
          callbackFailure = std::current_exception();
          stop = true;
        }
      }
      if (!callbackFailure && !stop.load() && control.shouldStop) {
        try {
          if (control.shouldStop()) stop = true;
        } catch (...) {
          callbackFailure = std::current_exception();
          stop = true;
        }
      }
      lock.lock();
      if (workersDone && finishedQueue.empty()) break;
    }
  }
  threads.clear();  // joins
  context.addTime(start);
  if (failure) std::rethrow_exception(failure);
  if (callbackFailure) std::rethrow_exception(callbackFailure);
  return finished;
}

std::uint64_t TileRenderer::raysTraced() const { return context_->rays.load(); }

RenderStatistics TileRenderer::statistics() const {
  const Context& context = *context_;
  RenderStatistics statistics;
  statistics.width = context.settings.width;
  statistics.height = context.settings.height;
  statistics.samplesPerPixel = nominalSamplesPerPixel(context.settings.antialiasing);
  statistics.effects = context.traced;
  statistics.maxRecursionDepth = context.maxDepth;
  const std::lock_guard lock(context.totalsMutex);
  statistics.seconds = context.seconds;
  statistics.cpuSeconds = context.cpuSeconds;
  statistics.threads = context.threadsUsed;
  statistics.counters = context.totals;
  return statistics;
}

Image renderScene(const Scene& scene, const RenderSettings& settings) {
  TileRenderer renderer(scene, settings);
  Image image = renderer.blankImage();
  std::vector<int> all(renderer.tiles().size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const int total = static_cast<int>(all.size());

  TileSetControl control;
  int done = 0;
  // Declared out here: the callback below, which refers to it, runs in renderTiles.
  auto lastReport = std::chrono::steady_clock::time_point{};
  if (settings.onProgress) {
    // Ten times a second at most, and once at the end.
    control.onTileDone = [&](int) {
      ++done;
      const auto now = std::chrono::steady_clock::now();
      if (done == total || now - lastReport >= std::chrono::milliseconds(100)) {
        lastReport = now;
        settings.onProgress(done, total);
      }
    };
  }
  renderer.renderTiles(all, image, control);
  if (settings.onProgress && total == 0) settings.onProgress(0, 0);
  if (settings.statistics != nullptr) *settings.statistics = renderer.statistics();
  return image;
}

}  // namespace hillray
