#pragma once
// Hill's `backgroundImage FILE` (the course code drew the picture pixel for pixel behind the
// scene): the picture hangs on a rectangle facing the camera behind everything, exactly
// filling the frame, so a camera ray that meets nothing sees the picture at its own pixel,
// scaled to the frame. POV-Ray has no screen-space background; a rectangle is what it can
// show, so the exporter writes the same rectangle (`polygon`, lit by its ambient alone, no
// shadow, unseen by mirror rays) and `hillray compare` stays exact.
//
// Which rays see it: camera rays and the rays transmitted or refracted from them, wherever
// they meet the rectangle (a refracted ray sees the part of the picture it points at), as
// POV-Ray's `no_reflection` object is seen. Mirror rays (and totally internally reflected
// ones) that leave the scene take the `background` colour, as does any ray that misses the
// rectangle. Nothing casts a shadow on it and it lights nothing.
//
// Where: at a distance along the view of twice the farthest corner of the scene's finite
// objects' world box (1 if they all lie behind the eye); the texel is picked as POV-Ray's
// planar image_map picks it (render/textures/image_texture.hpp), u across the frame, v up it.

#include "image/image.hpp"
#include "render/camera.hpp"
#include "render/geometry.hpp"

#include <optional>

namespace hillray {

struct Scene;

class Backdrop {
 public:
  // The backdrop of the scene's backgroundImage for this camera, or nothing without one.
  static std::optional<Backdrop> forScene(const Scene& scene, const PerspectiveCamera& camera);

  // The picture where the ray meets the rectangle (t > 0), or nothing.
  std::optional<Color> seen(const Ray& ray) const;

  // The rectangle: its lower left corner (the picture's bottom left), and the vectors along
  // its bottom edge (the frame's width) and its left edge (the frame's height).
  const Point3& corner() const { return corner_; }
  const Vec3& across() const { return across_; }
  const Vec3& upwards() const { return upwards_; }
  const Image& picture() const { return *picture_; }

 private:
  const Image* picture_ = nullptr;
  Point3 corner_{0.0};
  Vec3 across_{0.0};
  Vec3 upwards_{0.0};
  Vec3 normal_{0.0};  // unit, away from the camera
};

}  // namespace hillray
