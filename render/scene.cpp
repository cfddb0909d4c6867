#include "render/scene.hpp"

#include <cmath>

namespace hillray {

Bounds3 Scene::worldBounds() const {
  Bounds3 bounds;
  for (const SceneObject& object : objects) {
    const Bounds3 world = object.worldFromObject.applyToBounds(object.shape->objectBounds());
    const bool finite = std::isfinite(world.lower.x) && std::isfinite(world.lower.y) &&
                        std::isfinite(world.lower.z) && std::isfinite(world.upper.x) &&
                        std::isfinite(world.upper.y) && std::isfinite(world.upper.z);
    if (finite) bounds.include(world);  // an infinite plane does not frame a scene
  }
  return bounds;
}

}  // namespace hillray
