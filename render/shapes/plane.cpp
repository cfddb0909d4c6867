#include "render/shapes/plane.hpp"

#include "render/float_error.hpp"

#include <cmath>

namespace hillray {

bool Plane::intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const {
  // Parallel to the plane: no crossing, even for a ray lying in it (a surface seen edge-on).
  if (ray.direction.z == 0.0) return false;
  const double t = -ray.origin.z / ray.direction.z;
  if (!(t > tMin && t < tMax)) return false;
  const double x = ray.origin.x + t * ray.direction.x;
  const double y = ray.origin.y + t * ray.direction.y;
  hit.t = t;
  hit.point = Point3(x, y, 0.0);  // on the plane exactly
  hit.pointError = Vec3(gamma(5) * (std::abs(ray.origin.x) + std::abs(t * ray.direction.x)),
                        gamma(5) * (std::abs(ray.origin.y) + std::abs(t * ray.direction.y)), 0.0);
  hit.normal = Vec3(0.0, 0.0, 1.0);
  hit.geometricNormal = hit.normal;
  return true;
}

}  // namespace hillray
