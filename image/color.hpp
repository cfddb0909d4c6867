#pragma once
// Linear RGB colour. Values are not clamped anywhere inside the tracer, only when an image is
// quantised for a file (image/image.hpp), as POV-Ray does.

#include <glm/glm.hpp>

namespace hillray {

using Color = glm::dvec3;

}  // namespace hillray
