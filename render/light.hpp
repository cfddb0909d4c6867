#pragma once

#include "image/color.hpp"
#include "render/geometry.hpp"

namespace hillray {

// Hill's `light x y z r g b`: a point light in world coordinates, never transformed.
struct PointLight {
  Point3 position{0.0};
  Color color{1.0};
};

}  // namespace hillray
