#pragma once
// Writes a scene graph as POV-Ray 3.7 SDL that renders the same image (povray-reference.md).

#include "render/camera_spec.hpp"
#include "render/scene.hpp"

#include <string>
#include <vector>

namespace hillray {

// `camera` is the camera actually used (the scene's own, or the default framing), and
// width/height the image size, which the POV-Ray camera's `right` vector needs.
std::string exportPov(const Scene& scene, const CameraSpec& camera, int width, int height);
// The same, and in `inexact` what POV-Ray cannot show as hillray does (a negative specular),
// one line per object: the commands warn about these (docs/povray.md, "What the export cannot
// show").
std::string exportPov(const Scene& scene, const CameraSpec& camera, int width, int height,
                      std::vector<std::string>& inexact);

}  // namespace hillray
