#pragma once
// A surface material as Hill's SDL describes it, with Hill's defaults (sdl.md, part 1).

#include "image/color.hpp"

#include <vector>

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
  // Cook-Torrance parameters of Hill's book: accepted and carried, not used by the shading.
  double specularFraction = 0.0;
  double surfaceRoughness = 0.0;
  // Hill's texture number: 0 none, negative a solid texture (-1 checkerboard, -2 wood,
  // -3 marble), positive a pixmap index (Scene::pixmaps); and its `parameters` list.
  int texture = 0;
  std::vector<double> textureParameters;

  bool operator==(const Material&) const = default;
};

}  // namespace hillray
