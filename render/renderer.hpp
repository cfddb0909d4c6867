#pragma once
// Renders a scene to a linear image: tiles handed out to worker threads, each traced with the
// chosen antialiasing method.

#include "render/antialiasing.hpp"
#include "image/image.hpp"
#include "render/render_statistics.hpp"
#include "render/scene.hpp"

#include <functional>
#include <optional>

namespace hillray {

struct RenderSettings {
  int width = 640;
  int height = 480;
  AntialiasingSettings antialiasing;
  int threads = 0;  // 0: one per hardware thread
  bool shadows = true;                   // false (--no-shadows): lights are never occluded
  std::optional<int> maxRecursionDepth;  // --max-depth: overrides the scene's
  // Fill Image::alpha: per pixel the fraction of primary samples that met an object (with the
  // same antialiasing method and sample positions as the colours; a second pass that only
  // intersects, and is not counted in the statistics).
  bool alpha = false;
  // Trace through the instantiation with every effect compiled in, whatever the scene calls
  // for: for tests, which check that the choice of effects never changes the image.
  bool allEffectsPath = false;
  // If set, receives the render's statistics.
  RenderStatistics* statistics = nullptr;
  // Called on the calling thread as tiles complete (tilesDone of tilesTotal), at most ten
  // times a second and once at the end.
  std::function<void(int tilesDone, int tilesTotal)> onProgress;
};

// POV-Ray's render block size (+BS default): method 1 antialiasing depends on block borders.
inline constexpr int tileSize = 32;

// Throws std::invalid_argument for a non-positive size or a degenerate camera.
Image renderScene(const Scene& scene, const RenderSettings& settings);

}  // namespace hillray
