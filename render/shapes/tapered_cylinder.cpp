#include "render/shapes/tapered_cylinder.hpp"

#include "render/float_error.hpp"
#include "render/shapes/hits_in_order.hpp"
#include "render/shapes/shape_hit_store.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace hillray {
namespace {

// The normal at the cone's apex, where the wall's gradient vanishes: the axis direction
// (any direction is as right at a point; this one is the way the missing cap would face).
constexpr Vec3 apexNormal{0.0, 0.0, 1.0};

}  // namespace

TaperedCylinder::TaperedCylinder(double smallRadius, ShapeKind kind)
    : Shape(kind), smallRadius_(smallRadius) {
  if (!(std::isfinite(smallRadius) && smallRadius >= 0.0)) {
    throw std::invalid_argument("a tapered cylinder's small radius must be a finite number >= 0, got " +
                                std::to_string(smallRadius));
  }
  const bool ownKind = kind == ShapeKind::taperedCylinder ||
                       (kind == ShapeKind::cylinder && smallRadius == 1.0) ||
                       (kind == ShapeKind::cone && smallRadius == 0.0);
  if (!ownKind) {
    throw std::invalid_argument("a tapered cylinder of small radius " + std::to_string(smallRadius) +
                                " is no " + std::string(shapeKindName(kind)));
  }
}

Bounds3 TaperedCylinder::objectBounds() const {
  const double r = std::max(1.0, smallRadius_);
  return Bounds3{Point3(-r, -r, 0.0), Point3(r, r, 1.0)};
}

// Every crossing of the ray with the surface with tMin < shift + t < tMax, in the order the
// wall and the disks are solved; none of them depends on tMin or tMax, which only choose.
int TaperedCylinder::findCandidates(const Ray& ray, double tMin, double tMax,
                                    Candidates& found, bool anyWillDo) const {
  const double s = smallRadius_;
  const double k = s - 1.0;  // the radius is r(z) = 1 + k z
  const Vec3& d = ray.direction;

  // Solved from an origin near the shape (taperedShapeOrigin, tapered_cylinder.hpp).
  const TaperedOrigin near = taperedShapeOrigin(ray, s);
  const Point3& o = near.origin;
  const double shift = near.shift;
  found.origin = o;
  found.shift = shift;

  Candidate* candidates = found.list;
  int count = 0;
  const auto consider = [&](double t, Part part) {
    const double total = shift + t;
    if (total > tMin && total < tMax) candidates[count++] = {t, part};
  };

  // The wall: x^2 + y^2 - (1 + k z)^2 = 0 along the ray is A t^2 + 2 B t + C = 0.
  const double rOrigin = 1.0 + k * o.z;
  const double a = d.x * d.x + d.y * d.y - k * k * d.z * d.z;
  const double b = o.x * d.x + o.y * d.y - k * rOrigin * d.z;
  const double c = o.x * o.x + o.y * o.y - rOrigin * rOrigin;
  const auto onWall = [&](double t) {
    const double z = o.z + t * d.z;
    return z >= 0.0 && z <= 1.0;
  };
  if (a == 0.0) {
    // Parallel to the axis (cylinder) or to one of the cone's generators: the quadratic is
    // linear, with one crossing unless b = 0 too. Then the ray runs inside or outside the
    // wall and never crosses it (the disks decide), or, when c = 0 as well, along it: the
    // closed solid is met where the ray enters the slab 0 <= z <= 1 (at the rim, or at the
    // cone's apex), as the cube is met by a ray running in a face plane.
    if (b != 0.0) {
      const double t = -c / (2.0 * b);
      if (onWall(t)) consider(t, Part::wall);
    } else if (c == 0.0 && d.z != 0.0) {
      consider(-o.z / d.z, Part::wall);
      consider((1.0 - o.z) / d.z, Part::wall);
    }
  } else {
    const double discriminant = b * b - a * c;
    // A double root with a > 0 touches the wall without crossing it (a ray tangent to the side,
    // or through the cone's apex flatter than its wall): no crossing, as the sphere's tangent.
    // With a < 0 (steeper than the wall) it is the apex of a ray through it into the solid.
    if (discriminant > 0.0 || (discriminant == 0.0 && a < 0.0)) {
      // The stable pair c/q and q/a (no cancellation between b and the root), each then
      // polished by one Newton step on the wall's implicit function along the ray: where the
      // ray crosses a thin part of the solid (near the cone's apex the chord is short while b
      // is not) b^2 - a c cancels, and the roots lose digits (1e-14 of t across a tip 0.02
      // wide) that the step gives back, F being evaluated at a point on the wall, to a few
      // ulps of its terms.
      const auto polish = [&](double t) {
        const Point3 p = o + t * d;
        const double r = 1.0 + k * p.z;
        const double f = p.x * p.x + p.y * p.y - r * r;
        const double slope = 2.0 * (p.x * d.x + p.y * d.y - k * r * d.z);
        return slope != 0.0 ? t - f / slope : t;
      };
      const double q = -(b + std::copysign(std::sqrt(discriminant), b));
      const double t0 = polish(q == 0.0 ? 0.0 : c / q);
      const double t1 = polish(q / a);
      if (onWall(t0)) consider(t0, Part::wall);
      if (t1 != t0 && onWall(t1)) consider(t1, Part::wall);
    }
  }

  if (anyWillDo && count > 0) return count;  // a shadow feeler's question

  // The disks. A ray parallel to them does not cross them; one running in a disk's plane
  // meets the closed solid where it meets the wall, at the rim.
  if (d.z != 0.0) {
    const auto disk = [&](double zPlane, double radius, Part part) {
      const double t = (zPlane - o.z) / d.z;
      const double x = o.x + t * d.x;
      const double y = o.y + t * d.y;
      if (x * x + y * y <= radius * radius) consider(t, part);
    };
    disk(0.0, 1.0, Part::base);
    if (s > 0.0) disk(1.0, s, Part::cap);
  }

  return count;
}

// The hit at one of the candidates (the same whichever others there are).
void TaperedCylinder::makeHit(const Ray& ray, const Candidates& found, const Candidate* nearest,
                              ShapeHit& hit) const {
  const double k = smallRadius_ - 1.0;
  const Vec3& d = ray.direction;
  const Point3& o = found.origin;
  const double shift = found.shift;
  const double t = nearest->t;
  Point3 p = o + t * d;
  Vec3 pointError, normal;
  if (nearest->part == Part::wall) {
    // Onto the wall: scale (x, y) radially to r(z). What remains is the rounding of
    // x^2 + y^2 = r(z)^2 per unit gradient: a few ulps of its terms.
    p.z = std::clamp(p.z, 0.0, 1.0);
    const double r = 1.0 + k * p.z;
    const double rho = std::hypot(p.x, p.y);
    if (rho > 0.0) {
      p.x *= r / rho;
      p.y *= r / rho;
    }
    pointError = Vec3(gamma(7) * (std::abs(p.x) + std::abs(p.y) + std::abs(k * p.z) + 1.0));
    normal = r > 0.0 ? Vec3(p.x, p.y, -k * r) : apexNormal;
  } else {
    // On the disk's plane exactly; x and y carry the rounding of o + t d.
    p.z = nearest->part == Part::base ? 0.0 : 1.0;
    pointError = Vec3(gamma(5) * (std::abs(o.x) + std::abs(t * d.x)),
                      gamma(5) * (std::abs(o.y) + std::abs(t * d.y)), 0.0);
    normal = Vec3(0.0, 0.0, nearest->part == Part::base ? -1.0 : 1.0);
  }
  // In the shape its readers copy it in (render/shapes/shape_hit_store.hpp), as the tapered
  // tube's.
  storeShapeHit(hit, shift + t, p, pointError, normal, normal);
}

bool TaperedCylinder::intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const {
  Candidates found;
  const int count = findCandidates(ray, tMin, tMax, found, false);
  if (count == 0) return false;
  const Candidate* nearest = &found.list[0];
  for (int i = 1; i < count; ++i) {
    if (found.list[i].t < nearest->t) nearest = &found.list[i];
  }
  makeHit(ray, found, nearest, hit);
  return true;
}

bool TaperedCylinder::occludes(const Ray& ray, double tMin, double tMax) const {
  Candidates found;
  return findCandidates(ray, tMin, tMax, found, true) > 0;
}

// Every crossing from one solve, in order (render/shapes/hits_in_order.hpp).
std::size_t TaperedCylinder::hitsInOrder(const Ray& ray, double tMin, std::span<ShapeHit> hits) const {
  Candidates found;
  const int count = findCandidates(ray, tMin, infinity, found, false);
  return candidatesInOrder<maxCandidates>(found.list, count, found.shift, tMin, hits,
                                          [&](const Candidate* candidate, ShapeHit& hit) {
                                            makeHit(ray, found, candidate, hit);
                                          });
}

}  // namespace hillray
