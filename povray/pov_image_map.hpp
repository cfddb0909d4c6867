#pragma once
// Hill's image textures (render/textures/image_texture.hpp) as POV-Ray 3.7 pigments: one
// `image_map` per part of the shape, with the projection's map_type, no `interpolate`
// (POV-Ray's default: the nearest texel, as hillray), `gamma 1.0` (the file's 8-bit values are the linear colour, as
// hillray reads them) and the `matrix` patternToObject gives, written inside the object
// before the object's own matrix, so that it is in the object's space. Where the parts of a
// shape differ (the cube's six faces; a cylinder's wall and its disks) a `function` pattern
// of the object-space point picks the part.

#include "render/textures/image_texture.hpp"

#include <string>
#include <vector>

namespace hillray::pov {

struct PovPicture {
  std::string path;  // the file, absolute
  ImageProjection projection;
  std::vector<double> parameters;
};

// POV-Ray's file type keyword for the picture ("png", "bmp", "jpeg", ...), by the file's
// extension; empty when POV-Ray 3.7 reads no such files.
std::string povImageFileType(const std::string& path);

// `image_map { ... } matrix <...>` (what goes inside `pigment { }`) for one part.
// `transmitAll` is POV-Ray's `transmit all` (0: written as nothing).
std::string imageMapPigmentBody(const PovPicture& picture, ImagePart part, double transmitAll);

// The parts of the projection, as they are numbered in imagePartAt: six for the cube, one
// otherwise (a wall's disks are not a picture part).
int imagePartCount(ImageProjection projection);

// A `function { ... }` pattern whose value is (k + 0.5) / imagePartCount for the cube's face
// k, and for a wall 0 on the wall, 1 on the base and cap disks (empty for the square and the
// sphere, which have one part).
std::string imagePartPattern(ImageProjection projection);

}  // namespace hillray::pov
