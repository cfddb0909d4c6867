#pragma once
// Finding the nearest surface a world-space ray meets among the scene's objects.

#include "render/scene.hpp"

#include <vector>

namespace hillray {

// A world-space hit, ready for shading.
struct SurfaceInteraction {
  double t = infinity;
  Point3 point{0.0};
  Vec3 pointError{0.0};  // bound on the rounding error of each coordinate of `point`
  Vec3 normal{0.0};      // unit, outward (not yet turned towards the ray)
  const SceneObject* object = nullptr;
};

// Tests every object whose world bounds the ray meets. (A BVH over the objects replaces the
// linear walk when scenes grow: the interface stays.)
class SceneIntersector {
 public:
  // Throws std::invalid_argument for a scene holding a Boolean object (not intersected yet).
  explicit SceneIntersector(const Scene& scene);

  // The nearest hit with 0 < t < tMax.
  bool intersect(const Ray& ray, double tMax, SurfaceInteraction& interaction) const;

 private:
  struct Entry {
    const SceneObject* object;
    Bounds3 worldBounds;
  };
  std::vector<Entry> entries_;
};

// A ray leaving a surface point towards `direction`, its origin moved off the surface by the
// point's own error bound (render/float_error.hpp) rather than by a fixed epsilon.
Ray spawnRay(const SurfaceInteraction& from, const Vec3& direction);

}  // namespace hillray
