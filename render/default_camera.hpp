#pragma once
// The camera a scene is rendered with: its own `camera { ... }`, or, for Hill's files (which
// have none), a framing of the whole scene.

#include "render/camera_spec.hpp"
#include "render/scene.hpp"

namespace hillray {

// With no camera statement: look at the centre of the objects' bounds from above-right-front
// (direction (1, 0.75, 2) from the centre, y up), far enough that the bounding sphere fits in
// the default 40 degree vertical view with a margin. An empty scene gets CameraSpec's defaults.
CameraSpec cameraFor(const Scene& scene);

}  // namespace hillray
