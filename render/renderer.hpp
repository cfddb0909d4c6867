#pragma once
// Renders a scene to a linear image: tiles handed out to worker threads, each traced with the
// chosen antialiasing method.

#include "render/antialiasing.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"

#include <functional>

namespace hillray {

struct RenderSettings {
  int width = 640;
  int height = 480;
  AntialiasingSettings antialiasing;
  int threads = 0;  // 0: one per hardware thread
  // Called on the calling thread as tiles complete (tilesDone of tilesTotal), at most ten
  // times a second and once at the end.
  std::function<void(int tilesDone, int tilesTotal)> onProgress;
};

// POV-Ray's render block size (+BS default): method 1 antialiasing depends on block borders.
inline constexpr int tileSize = 32;

// Throws std::invalid_argument for a non-positive size or a degenerate camera.
Image renderScene(const Scene& scene, const RenderSettings& settings);

}  // namespace hillray
