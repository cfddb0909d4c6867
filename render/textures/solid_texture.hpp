#pragma once
// Hill's solid textures (`texture n` with n negative): the closed list hillray knows, and the
// value one gives at a point. Each is a function of the point in the object's own (generic)
// space, so it moves, turns and scales with the object:
//
//   -1 checkerboard  render/textures/checkerboard.hpp
//   -2 wood          render/textures/wood.hpp    (POV-Ray 3.7's `wood`)
//   -3 marble        render/textures/marble.hpp  (POV-Ray 3.7's `marble`)
//
// The value is Hill's texture modulation: it scales the material's ambient and diffuse
// colours (not emissive, not specular, not reflection or transmission). One scalar on both
// keeps each texture expressible as a POV-Ray pattern under the exporter's recipes, whose
// ambient follows the pigment (povray/pov_material.cpp).
//
// The point is the surface point pushed into the solid past its rounding-error bound
// (render/whitted.cpp), so a face lying exactly on a pattern boundary takes one value
// everywhere instead of flickering with the last bit of the point; the checkerboard's own
// tolerance, POV-Ray's (checkerboard.hpp), then picks the cell on the boundary's upper side,
// as POV-Ray does.
//
// Adding a texture: an enumerator here, its case in solid_texture.cpp's switches (the compiler
// names a missing one), and its POV-Ray form in povray/pov_material.cpp.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "render/geometry.hpp"
#include "render/material.hpp"

namespace hillray {

enum class SolidTexture { checkerboard = -1, wood = -2, marble = -3 };

// The solid texture a texture number names; nothing for 0, positive (pixmap) numbers and
// negative numbers hillray does not know.
std::optional<SolidTexture> solidTextureOf(int textureNumber);
const char* solidTextureName(SolidTexture texture);
// What is wrong with `parameters` for the texture (then it uses its defaults), if anything.
std::optional<std::string> solidTextureParametersProblem(SolidTexture texture,
                                                         const std::vector<double>& parameters);

// The factor the material's texture applies to its ambient and diffuse colours at the
// object-space point: 1 for no texture, or for one that is not a solid texture.
double solidTextureValue(const Material& material, const Point3& objectPoint);

// values[i] = solidTextureValue(*materials[i], objectPoints[i]) for each i (the spans of one
// length, any), bit for bit, with wood's and marble's turbulence taken for the points together
// (render/textures/turbulence.hpp: a packet's hits lie close together, and share the noise
// lattice's cells at the low octaves).
void solidTextureValues(std::span<const Material* const> materials,
                        std::span<const Point3> objectPoints, std::span<double> values);

}  // namespace hillray
