#pragma once
// What a scene says about its camera (hillray's `camera { ... }` addition): an OpenGL-style
// gluLookAt eye/look/up and a vertical field of view, as povray-reference.md section 1.

#include "render/geometry.hpp"

namespace hillray {

struct CameraSpec {
  Point3 eye{0.0, 0.0, 5.0};
  Point3 look{0.0};
  Vec3 up{0.0, 1.0, 0.0};
  double viewAngleDegrees = 40.0;  // vertical field of view

  bool operator==(const CameraSpec&) const = default;
};

}  // namespace hillray
