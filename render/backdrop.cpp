#include "render/backdrop.hpp"

#include "render/scene.hpp"
#include "render/textures/image_texture.hpp"

#include <algorithm>
#include <cmath>

namespace hillray {

std::optional<Backdrop> Backdrop::forScene(const Scene& scene, const PerspectiveCamera& camera) {
  if (!scene.settings.backgroundImage) return std::nullopt;
  const Vec3 view = glm::normalize(camera.direction());
  // The depth of the farthest corner of every finite object's world box.
  double farthest = 0.0;
  for (const SceneObject& object : scene.objects) {
    const Bounds3 box = worldBoundsOf(object);
    if (box.empty()) continue;
    for (int i = 0; i < 8; ++i) {
      const Point3 corner((i & 1) ? box.upper.x : box.lower.x, (i & 2) ? box.upper.y : box.lower.y,
                          (i & 4) ? box.upper.z : box.lower.z);
      if (!std::isfinite(corner.x) || !std::isfinite(corner.y) || !std::isfinite(corner.z)) continue;
      farthest = std::max(farthest, glm::dot(corner - camera.eye(), view));
    }
  }
  const double depth = farthest > 0.0 ? 2.0 * farthest : 1.0;
  // Camera rays go along direction + x0 right + y0 up, x0 and y0 from -1/2 to 1/2: the frame
  // at `depth` is that picture plane scaled by depth / |direction|.
  const double k = depth / glm::length(camera.direction());
  Backdrop backdrop;
  backdrop.picture_ = scene.settings.backgroundImage.get();
  backdrop.across_ = k * camera.right();
  backdrop.upwards_ = k * camera.up();
  backdrop.corner_ =
      camera.eye() + k * camera.direction() - 0.5 * backdrop.across_ - 0.5 * backdrop.upwards_;
  backdrop.normal_ = view;
  return backdrop;
}

std::optional<Color> Backdrop::seen(const Ray& ray) const {
  const double along = glm::dot(ray.direction, normal_);
  if (!(along > 0.0)) return std::nullopt;
  const double t = glm::dot(corner_ - ray.origin, normal_) / along;
  if (!(t > 0.0)) return std::nullopt;
  const Vec3 offset = ray.at(t) - corner_;
  const double u = glm::dot(offset, across_) / glm::dot(across_, across_);
  const double v = glm::dot(offset, upwards_) / glm::dot(upwards_, upwards_);
  if (!(u >= 0.0 && u <= 1.0 && v >= 0.0 && v <= 1.0)) return std::nullopt;
  return imageMapTexel(*picture_, ImageMapType::planar, Point3(u, v, 0.0));
}

}  // namespace hillray
