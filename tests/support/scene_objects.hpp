#pragma once
// A scene object made in code, as the interpreter would make it for `shape` under a transform
// with a material, for the tests that build scenes without a script.

#include "render/scene.hpp"

#include <memory>
#include <utility>

namespace hillray::testing_support {

inline SceneObject object(std::shared_ptr<const Shape> shape, const Transform& worldFromObject,
                          const Material& material = Material{}) {
  SceneObject object;
  object.shape = std::move(shape);
  object.worldFromObject = worldFromObject;
  object.material = material;
  return object;
}

}  // namespace hillray::testing_support
