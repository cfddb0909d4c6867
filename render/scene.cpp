#include "render/scene.hpp"

#include <cmath>

namespace hillray {

namespace {

// The world box of an operand as a solid (a plane's half-space, nothing for a square:
// solidObjectBounds, render/shapes/shape.hpp).
Bounds3 solidWorldBoundsOf(const SceneObject& object) {
  if (object.isBoolean()) return worldBoundsOf(object);
  return object.worldFromObject.applyToBounds(solidObjectBounds(*object.shape));
}

}  // namespace

Bounds3 worldBoundsOf(const SceneObject& object) {
  if (!object.isBoolean()) {
    return object.worldFromObject.applyToBounds(object.shape->objectBounds());
  }
  // What a Boolean keeps lies within: a union, all its operands; an intersection, each of
  // them; a difference, its first. Operands count as solids, whose boxes hold their surfaces.
  Bounds3 bounds;
  for (std::size_t i = 0; i < object.operands.size(); ++i) {
    const Bounds3 operand = solidWorldBoundsOf(object.operands[i]);
    if (object.operation == BooleanOperation::unionOf || i == 0) {
      bounds.include(operand);
    } else if (object.operation == BooleanOperation::intersectionOf) {
      bounds.lower = glm::max(bounds.lower, operand.lower);
      bounds.upper = glm::min(bounds.upper, operand.upper);
    } else {
      break;
    }
  }
  if (bounds.empty()) return Bounds3{};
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
    ++counts[std::string(shapeKindName(object.shape->kind()))];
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
