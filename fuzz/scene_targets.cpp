// The scene targets: what `hillray check` (with and without --json) and `export-pov` do with a
// scene, and a tiny render of it.

#include "cli/scene_json.hpp"
#include "fuzz/fuzz_target.hpp"
#include "fuzz/scene_loading.hpp"
#include "image/image.hpp"
#include "povray/pov_export.hpp"
#include "render/default_camera.hpp"
#include "render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <string>
#include <typeinfo>

namespace hillray::fuzz {
namespace {

// The render target's image and its bounds on work: each input must finish in milliseconds,
// also under the sanitizers, so scenes with more than these are evaluated but not rendered.
constexpr int kRenderWidth = 8;
constexpr int kRenderHeight = 6;
constexpr int kMaxRenderDepth = 4;         // reflection and refraction double the rays per level
constexpr std::size_t kMaxRenderObjects = 2'000;  // operands of Booleans counted
constexpr std::size_t kMaxRenderLights = 8;

[[noreturn]] void failUnexpected(const char* stage, const std::exception& error) {
  fail(std::string(stage) + " threw " + typeid(error).name() + ": " + error.what());
}

std::size_t objectCount(const std::vector<SceneObject>& objects) {
  std::size_t count = 0;
  for (const SceneObject& object : objects) count += 1 + objectCount(object.operands);
  return count;
}

// FNV-1a: which antialiasing method renders an input, a function of its bytes, so that a
// finding replays exactly and every method gets its share of the inputs.
std::uint64_t hashOf(Bytes input) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const std::uint8_t byte : input) hash = (hash ^ byte) * 1099511628211ull;
  return hash;
}

bool finite(const Color& colour) {
  return std::isfinite(colour.r) && std::isfinite(colour.g) && std::isfinite(colour.b);
}

}  // namespace

void runSceneCheck(Bytes input) {
  const std::optional<FuzzScene> loaded = loadFuzzScene(input);
  if (!loaded) return;
  const Scene& scene = loaded->evaluation.scene;
  try {
    // What `check` prints, then `check --json`, then `export-pov` at the default size.
    std::size_t counted = 0;
    for (const auto& [kind, count] : scene.objectCountsByKind()) counted += static_cast<std::size_t>(count);
    if (counted != objectCount(scene.objects)) {
      fail("check: objectCountsByKind counts " + std::to_string(counted) + " objects, the scene has " +
           std::to_string(objectCount(scene.objects)));
    }
    const CameraSpec camera = cameraFor(scene);
    cli::sceneToJson(scene, camera);
    exportPov(scene, camera, 640, 480);
  } catch (const Finding&) {
    throw;
  } catch (const std::exception& error) {
    failUnexpected("check, check --json or export-pov", error);
  }
}

void runSceneRender(Bytes input) {
  const std::optional<FuzzScene> loaded = loadFuzzScene(input);
  if (!loaded) return;
  const Scene& scene = loaded->evaluation.scene;
  if (objectCount(scene.objects) > kMaxRenderObjects || scene.lights.size() > kMaxRenderLights) return;

  RenderSettings settings;
  settings.width = kRenderWidth;
  settings.height = kRenderHeight;
  settings.threads = 1;
  settings.maxRecursionDepth = std::min(scene.settings.maxRecursionDepth, kMaxRenderDepth);
  const std::uint64_t hash = hashOf(input);
  const auto methods = antialiasingMethods();
  settings.antialiasing.method = methods[hash % methods.size()].method;
  settings.antialiasing.samplesPerAxis = 2;
  settings.antialiasing.depth = 2;
  settings.antialiasing.seed = hash;
  settings.alpha = (hash >> 8) % 2 == 0;
  Image image;
  try {
    image = hillray::renderScene(scene, settings);
  } catch (const std::exception& error) {
    failUnexpected("render", error);
  }
  if (image.width != kRenderWidth || image.height != kRenderHeight ||
      image.pixels.size() != static_cast<std::size_t>(kRenderWidth * kRenderHeight)) {
    fail("render: the image is " + std::to_string(image.width) + "x" + std::to_string(image.height));
  }
  for (const Color& colour : image.pixels) {
    if (!finite(colour)) fail("render: a pixel is not finite (a NaN or an infinity reached the image)");
  }
  for (const double coverage : image.alpha) {
    if (!(coverage >= 0.0 && coverage <= 1.0)) fail("render: an alpha value lies outside [0, 1]");
  }
  quantise(image);
}

}  // namespace hillray::fuzz
