#include "render/shapes/sphere.hpp"

#include "render/float_error.hpp"
#include "render/shapes/shape_hit_store.hpp"

#include <cmath>
#include <utility>

namespace hillray {

namespace {

// The nearest crossing t with tMin < t < tMax, if any.
bool nearestCrossing(const Ray& ray, double tMin, double tMax, double& tHit) {
  // |o + t d|^2 = 1, i.e. a t^2 + 2 b t + c = 0 with a = d.d, b = o.d, c = o.o - 1.
  // The discriminant b^2 - a c is formed as a (1 - |o - (b/a) d|^2), from the point of the
  // line nearest the centre, which does not cancel catastrophically for distant origins or
  // grazing rays (Haines et al., "Precision Improvements for Ray/Sphere Intersection",
  // Ray Tracing Gems ch. 7). The roots come from the stable pair c/q and q/a.
  const Vec3& o = ray.origin;
  const Vec3& d = ray.direction;
  const double a = glm::dot(d, d);
  const double b = glm::dot(o, d);
  const double c = glm::dot(o, o) - 1.0;
  // From outside (c > 0) and moving away from the centre (b > 0) both roots are negative as
  // computed, not only as true values: q = -(b + root) < 0, so t1 = q / a < 0 and t0 = c / q
  // <= 0 (a quotient's sign is exact). With tMin >= 0 neither is taken, so the answer is known
  // before the square root and the divisions (a shadow feeler leaving a sphere it lies on).
  if (b > 0.0 && c > 0.0 && tMin >= 0.0) return false;
  const Vec3 nearest = o - (b / a) * d;
  const double discriminant = a * (1.0 - glm::dot(nearest, nearest));
  // A double root is a ray touching the sphere without entering it (a tangent): no crossing,
  // as in POV-Ray; shading it would use a normal perpendicular to the ray.
  if (!(discriminant > 0.0)) return false;
  const double root = std::sqrt(discriminant);
  const double q = -(b + std::copysign(root, b));
  double t0 = q == 0.0 ? 0.0 : c / q;
  double t1 = q / a;
  if (t0 > t1) std::swap(t0, t1);

  double t;
  if (t0 > tMin) t = t0;
  else if (t1 > tMin) t = t1;
  else return false;
  if (!(t < tMax)) return false;
  tHit = t;
  return true;
}

}  // namespace

bool Sphere::occludes(const Ray& ray, double tMin, double tMax) const {
  double t;
  return nearestCrossing(ray, tMin, tMax, t);
}

bool Sphere::intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const {
  double t;
  if (!nearestCrossing(ray, tMin, tMax, t)) return false;

  // Re-project onto the sphere; the error of the re-projected point is a few ulps of each
  // coordinate (pbrt-v4's bound for the sphere).
  Point3 p = ray.at(t);
  p /= glm::length(p);
  storeShapeHit(hit, t, p, gamma(5) * glm::abs(p), p, p);
  return true;
}

}  // namespace hillray
