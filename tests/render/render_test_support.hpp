#pragma once
// Helpers shared by the tracer tests.

#include "render/scene.hpp"
#include "tests/support/scene_objects.hpp"

#include <gtest/gtest.h>


namespace hillray::testing_support {

inline void expectNear(const Color& a, const Color& b, double tolerance = 1e-12) {
  EXPECT_NEAR(a.r, b.r, tolerance);
  EXPECT_NEAR(a.g, b.g, tolerance);
  EXPECT_NEAR(a.b, b.b, tolerance);
}

}  // namespace hillray::testing_support
