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

std::string_view booleanName(BooleanOperation operation) {
  switch (operation) {
    case BooleanOperation::unionOf: return "union";
    case BooleanOperation::intersectionOf: return "intersection";
    case BooleanOperation::differenceOf: return "difference";
  }
  return "boolean";
}

namespace {

void countKinds(const SceneObject& object, std::map<std::string, int, std::less<>>& counts) {
  if (object.isBoolean()) {
    ++counts[std::string(booleanName(*object.operation))];
    for (const SceneObject& operand : object.operands) countKinds(operand, counts);
  } else {
    ++counts[std::string(object.shape->kind())];
  }
}

}  // namespace

std::map<std::string, int, std::less<>> Scene::objectCountsByKind() const {
  std::map<std::string, int, std::less<>> counts;
  for (const SceneObject& object : objects) countKinds(object, counts);
  return counts;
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
