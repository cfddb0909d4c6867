#include "render/scene.hpp"

#include <cmath>

namespace hillray {

Bounds3 worldBoundsOf(const SceneObject& object) {
  if (!object.isBoolean()) {
    return object.worldFromObject.applyToBounds(object.shape->objectBounds());
  }
  // A union spans all its operands; an intersection or difference lies within its first
  // operand (an intersection within each: the first is a safe, simple choice).
  Bounds3 bounds;
  if (object.operation == BooleanOperation::unionOf) {
    for (const SceneObject& operand : object.operands) bounds.include(worldBoundsOf(operand));
  } else if (!object.operands.empty()) {
    bounds = worldBoundsOf(object.operands.front());
  }
  return bounds;
}

Bounds3 Scene::worldBounds() const {
  Bounds3 bounds;
  for (const SceneObject& object : objects) {
    const Bounds3 world = worldBoundsOf(object);
    const bool finite = std::isfinite(world.lower.x) && std::isfinite(world.lower.y) &&
                        std::isfinite(world.lower.z) && std::isfinite(world.upper.x) &&
                        std::isfinite(world.upper.y) && std::isfinite(world.upper.z);
    if (finite) bounds.include(world);  // an infinite plane does not frame a scene
  }
  return bounds;
}

}  // namespace hillray
