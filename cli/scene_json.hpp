#pragma once
// `hillray check --json`: the evaluated scene graph as JSON, for tools and for debugging.
// The schema is documented in docs/scene-json.md.

#include "render/camera_spec.hpp"
#include "render/scene.hpp"

#include <string>

namespace hillray::cli {

// `camera` is the camera the scene renders with (its own, or the default framing).
std::string sceneToJson(const Scene& scene, const CameraSpec& camera);

}  // namespace hillray::cli
