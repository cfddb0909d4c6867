#include "render/shapes/square.hpp"

#include "render/shapes/z_plane.hpp"

#include <cmath>

namespace hillray {

bool Square::intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const {
  ShapeHit crossing;
  if (!crossZPlane(ray, tMin, tMax, crossing)) return false;
  if (!(std::abs(crossing.point.x) <= 1.0 && std::abs(crossing.point.y) <= 1.0)) return false;
  hit = crossing;
  return true;
}

}  // namespace hillray
