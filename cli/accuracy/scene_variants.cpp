#include "cli/accuracy/scene_variants.hpp"

namespace hillray::cli::accuracy {

SceneVariants::SceneVariants(const SceneInput& input) : input_(input) {
  loadedAt(input.teapotTessellation);
}

const Scene& SceneVariants::base() const {
  return loaded_.at(input_.teapotTessellation)->evaluation.scene;
}

const Scene& SceneVariants::loadedAt(int tessellation) {
  std::unique_ptr<LoadedScene>& loaded = loaded_[tessellation];
  if (!loaded) {
    SceneInput input = input_;
    input.teapotTessellation = tessellation;
    loaded = std::make_unique<LoadedScene>(loadScene(input));
  }
  return loaded->evaluation.scene;
}

Scene SceneVariants::with(const TracerDials& dials) {
  Scene scene = loadedAt(dials.teapotTessellation.value_or(input_.teapotTessellation));
  scene.settings = withDials(scene.settings, dials);
  return scene;
}

}  // namespace hillray::cli::accuracy
