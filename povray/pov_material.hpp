#pragma once
// A Hill material as POV-Ray 3.7 texture and interior blocks (povray-reference.md 3.6), so
// that POV-Ray's lighting of the object equals Hill's shading model (sdl.md):
//
//   I = emissive + ambient*globalAmbient
//       + sum over lights with n.l > 0: S * light * (diffuse*(n.l) + specular*max(0, n.h)^exp)
//       + reflectivity*I_reflected      (only where reflectivity > minReflectivity)
//       + transparency*I_refracted      (only where transparency > minTransparency)
//
// * Emission folds into POV's ambient term (ambient_light is 1): ambient = Ka*Ig + Ke.
// * Hill's Blinn highlight is POV's `specular Ks roughness 1/exp` (never `phong`).
// * Reflection and refraction are written only above Hill's thresholds: below them Hill traces
//   no secondary ray, so POV must not either.
// * Shadows: Hill's shadow feeler multiplies the light by the transparency of every surface it
//   crosses, whether or not refracted rays are traced. Above minTransparency the POV object
//   transmits T (rgbt), which gives exactly that shadow. At or below minTransparency (T > 0)
//   the visible object is opaque and `no_shadow`, and the exporter adds a shadow-only stand-in
//   (`shadowProxyTransmit`): the same shape with transmit T, `no_image no_reflection`, which
//   only shadow rays see (POV-Ray's image rays are primary and refracted rays, so refracted
//   rays skip it too). Its shadow factor is T per crossing, as Hill's.

#include "povray/pov_image_map.hpp"
#include "render/material.hpp"
#include "render/scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace hillray::pov {

struct PovMaterial {
  std::string textures;  // one texture block, or several (layered, top layer last), with newlines
  std::string interior;  // "interior { ior n }" when refracted rays are traced, else empty
  bool layered = false;  // the layered recipe was needed (coloured specular, T = 1, ...)
  bool noShadow = false; // the visible object casts no shadow (its proxy does)
  std::optional<double> shadowProxyTransmit;  // set: add a shadow-only stand-in with this T
  std::vector<std::string> notes;             // remarks for a comment above the object
  // What POV-Ray cannot show as hillray does (a negative specular: POV-Ray cannot subtract a
  // highlight), each also in `notes`: the exporter's caller warns about these.
  std::vector<std::string> inexact;
};

// `indent` prefixes every line written. `picture`: the material's texture is a picture the
// shape takes (povray/pov_image_map.hpp); null otherwise (untextured or a solid texture).
PovMaterial translateMaterial(const Material& material, const SceneSettings& settings,
                              const std::string& indent, const PovPicture* picture = nullptr);

// The texture of the shadow-only stand-in: black, no lighting, transmit `transmit`.
std::string shadowProxyTexture(double transmit, const std::string& indent);

}  // namespace hillray::pov
