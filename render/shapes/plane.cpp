#include "render/shapes/plane.hpp"

#include "render/shapes/z_plane.hpp"

namespace hillray {

bool Plane::intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const {
  return crossZPlane(ray, tMin, tMax, hit);
}

}  // namespace hillray
