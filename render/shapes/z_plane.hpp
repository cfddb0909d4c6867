#pragma once
// The crossing of a ray with the plane z = 0, shared by Plane and Square.

#include "render/float_error.hpp"
#include "render/shapes/shape.hpp"

#include <cmath>

namespace hillray {

// Fills `hit` with the crossing of the plane z = 0 (normal +z) if tMin < t < tMax. A ray
// parallel to the plane never crosses it, even one lying in it: the plane is a surface seen
// edge-on there, with no area.
inline bool crossZPlane(const Ray& ray, double tMin, double tMax, ShapeHit& hit) {
  if (ray.direction.z == 0.0) return false;
  const double t = -ray.origin.z / ray.direction.z;
  if (!(t > tMin && t < tMax)) return false;
  const double x = ray.origin.x + t * ray.direction.x;
  const double y = ray.origin.y + t * ray.direction.y;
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
