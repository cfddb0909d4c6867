#pragma once
// Helpers shared by the tracer tests.

#include "render/scene.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace hillray::testing_support {

inline void expectNear(const Color& a, const Color& b, double tolerance = 1e-12) {
  EXPECT_NEAR(a.r, b.r, tolerance);
  EXPECT_NEAR(a.g, b.g, tolerance);
  EXPECT_NEAR(a.b, b.b, tolerance);
}

inline SceneObject object(std::shared_ptr<const Shape> shape, const Transform& worldFromObject,
                          const Material& material) {
  SceneObject object;
  object.shape = std::move(shape);
  object.worldFromObject = worldFromObject;
  object.material = material;
  return object;
}

}  // namespace hillray::testing_support
