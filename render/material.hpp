#pragma once
// A surface material as Hill's SDL describes it, with Hill's defaults (sdl.md, part 1).

#include "render/color.hpp"

namespace hillray {

struct Material {
  Color ambient{0.1};
  Color diffuse{0.8};
  Color specular{0.0};
  Color emissive{0.0};
  double specularExponent = 1.0;
  double reflectivity = 0.0;
  double transparency = 0.0;
  double speedOfLight = 1.0;  // inside relative to outside; index of refraction = 1/speedOfLight

  bool operator==(const Material&) const = default;
};

}  // namespace hillray
