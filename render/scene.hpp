#pragma once
// The scene graph the interpreter builds and the tracer renders: shapes placed in the world
// with their materials, lights, the camera and scene-wide settings.

#include "render/camera_spec.hpp"
#include "image/image.hpp"
#include "image/color.hpp"
#include "render/light.hpp"
#include "render/material.hpp"
#include "render/shapes/shape.hpp"
#include "render/transform.hpp"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hillray {

// Where an object came from in the scene script: for diagnostics, `check --json` and export
// comments. Plain data; the tracer never reads it.
struct Provenance {
  std::string file;
  int line = 0;
  int column = 0;
};

enum class BooleanOperation { unionOf, intersectionOf, differenceOf };
inline constexpr int booleanOperationCount = 3;
static_assert(static_cast<int>(BooleanOperation::differenceOf) + 1 == booleanOperationCount);

// A shape placed in the world with its material; or a Boolean of other objects, each with
// its own placement and material (Hill's objects take both when they are made).
struct SceneObject {
  std::shared_ptr<const Shape> shape;  // shared: one generic shape serves every instance
  Transform worldFromObject;
  Material material;
  Provenance provenance;

  // A Boolean has no shape of its own: `operation` of `operands` (difference: the first
  // minus all the others). Operands are in world space (the Boolean's own transform stays
  // the identity).
  std::optional<BooleanOperation> operation;
  std::vector<SceneObject> operands;

  bool isBoolean() const { return operation.has_value(); }
};

// Hill's `makePixmap INDEX FILE`: the image a positive texture number refers to
// (render/textures/image_texture.hpp). A later `makePixmap` of the same index replaces it, for
// every object (Hill's course code kept one picture per index, looked up when drawing).
struct Pixmap {
  int index = 0;
  std::string path;  // resolved, as found on disk
  std::shared_ptr<const Image> picture;  // linear colour, value / 255 of 8-bit files; opaque
};

// Hill's scene statements and their defaults (sdl.md part 1).
struct SceneSettings {
  Color background{0.0, 0.0, 0.6};
  // `backgroundImage FILE`: the picture behind everything (render/backdrop.hpp), or null.
  std::shared_ptr<const Image> backgroundImage;
  std::string backgroundImagePath;  // as found on disk
  Color globalAmbient{0.1};
  double minReflectivity = 0.5;
  double minTransparency = 0.5;
  int maxRecursionDepth = 3;
  // Not a statement of Hill's: his fixed cut-off (and POV-Ray's adc_bailout), a secondary ray
  // whose weight (the product of the reflectivities and transparencies along its path) is
  // below it is not traced. `hillray accuracy --dial cutoff` varies it.
  double weightCutoff = 1.0 / 255.0;
};

// Hill's thresholds: a mirror ray, or a transmitted one, is traced only when the material's
// reflectivity, or transparency, lies strictly above the scene's minimum.
inline bool tracesReflection(const Material& m, const SceneSettings& s) {
  return m.reflectivity > s.minReflectivity;
}
inline bool tracesRefraction(const Material& m, const SceneSettings& s) {
  return m.transparency > s.minTransparency;
}

// The world-space box that holds the object (a Boolean: the box of what it can keep).
Bounds3 worldBoundsOf(const SceneObject& object);

std::string_view booleanName(BooleanOperation operation);  // "union", "intersection", "difference"

struct Scene {
  std::vector<SceneObject> objects;
  std::vector<PointLight> lights;
  std::optional<CameraSpec> camera;  // absent: frame the scene (render/default_camera.hpp)
  SceneSettings settings;
  std::vector<Pixmap> pixmaps;

  // The picture `makePixmap index` made, or null.
  const Image* picture(int index) const {
    for (const Pixmap& pixmap : pixmaps) {
      if (pixmap.index == index) return pixmap.picture.get();
    }
    return nullptr;
  }

  Bounds3 worldBounds() const;
  // How many objects of each kind (shape kinds and Boolean names), operands included.
  std::map<std::string, int, std::less<>> objectCountsByKind() const;
};

}  // namespace hillray
