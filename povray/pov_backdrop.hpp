#pragma once
// Hill's `backgroundImage` (render/backdrop.hpp) as POV-Ray 3.7 SDL: the same rectangle as a
// `polygon` with the picture as a planar `image_map` (gamma 1.0, nearest texel), lit by its
// ambient alone (`ambient 1 diffuse 0`, so it shows the texel as it is), `no_shadow` (it
// blocks no light) and `no_reflection` (mirror rays do not see it, as in hillray).

#include "render/backdrop.hpp"

#include <string>

namespace hillray::pov {

// `path`: the picture's file, absolute.
std::string backdropBlock(const Backdrop& backdrop, const std::string& path);

}  // namespace hillray::pov
