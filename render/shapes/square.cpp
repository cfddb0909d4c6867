#include "render/shapes/square.hpp"

#include "render/shapes/z_plane.hpp"

#include <cmath>

namespace hillray {

bool Square::intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const {
  ShapeHit crossing;
  if (!crossZPlane(ray, tMin, tMax, crossing)) return false;
  // Closed under rounding, as the cube's faces (render/shapes/cube.cpp): a crossing within the
  // ray's own error bound (the inverse transform's rounding) and the rounding of o + t d of an
  // edge counts as on it, so two squares sharing an edge leave no gap between them.
  const Vec3 slack = ray.errorAt(crossing.t) + crossing.pointError;
  if (!(std::abs(crossing.point.x) <= 1.0 + slack.x && std::abs(crossing.point.y) <= 1.0 + slack.y)) {
    return false;
  }
  hit = crossing;
  return true;
}

}  // namespace hillray
