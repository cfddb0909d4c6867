#include "cli/accuracy/scene_variants.hpp"

namespace hillray::cli::accuracy {

SceneVariants::SceneVariants(const SceneInput& input)
    : SceneVariants(input.teapotTessellation, [input](int tessellation) {
        SceneInput at = input;
        at.teapotTessellation = tessellation;
        return loadScene(at);
      }) {}

SceneVariants::SceneVariants(int tessellation, Loader load) : tessellation_(tessellation), load_(std::move(load)) {
  loadedAt(tessellation_);
}

const Scene& SceneVariants::base() const {
  return loaded_.at(tessellation_)->evaluation.scene;
}

const std::vector<std::filesystem::path>& SceneVariants::filesRead() const {
  return loaded_.at(tessellation_)->evaluation.filesRead;
}

const Scene& SceneVariants::loadedAt(int tessellation) {
  std::unique_ptr<LoadedScene>& loaded = loaded_[tessellation];
  if (!loaded) loaded = std::make_unique<LoadedScene>(load_(tessellation));
  return loaded->evaluation.scene;
}

Scene SceneVariants::with(const TracerDials& dials) {
  Scene scene = loadedAt(dials.teapotTessellation.value_or(tessellation_));
  scene.settings = withDials(scene.settings, dials);
  return scene;
}

}  // namespace hillray::cli::accuracy
