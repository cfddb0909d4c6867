#include "render/shapes/square.hpp"

#include "render/float_error.hpp"

#include <cmath>

namespace hillray {

bool Square::intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const {
  // A ray parallel to the plane never crosses it, even one lying in it: the square is a
  // surface, not a solid, and has no edge-on area.
  if (ray.direction.z == 0.0) return false;
  const double t = -ray.origin.z / ray.direction.z;
  if (!(t > tMin && t < tMax)) return false;
  const double x = ray.origin.x + t * ray.direction.x;
  const double y = ray.origin.y + t * ray.direction.y;
  if (!(std::abs(x) <= 1.0 && std::abs(y) <= 1.0)) return false;
  hit.t = t;
  hit.point = Point3(x, y, 0.0);  // on the plane exactly
  // o + t d with t from one division: a few ulps of each in-plane coordinate's terms.
  hit.pointError = Vec3(gamma(5) * (std::abs(ray.origin.x) + std::abs(t * ray.direction.x)),
                        gamma(5) * (std::abs(ray.origin.y) + std::abs(t * ray.direction.y)), 0.0);
  hit.normal = Vec3(0.0, 0.0, 1.0);
  hit.geometricNormal = hit.normal;
  return true;
}

}  // namespace hillray
