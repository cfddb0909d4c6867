#include "render/shapes/tapered_tube.hpp"

#include "render/cpu_features.hpp"
#include "render/float_error.hpp"
#include "render/shapes/hits_in_order.hpp"
#include "render/shapes/shape_hit_store.hpp"
#include "render/shapes/tapered_cylinder.hpp"
#include "render/shapes/tapered_tube_walls.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hillray {
TaperedTube::TaperedTube(double smallRadius, double thickness)
    : Shape(ShapeKind::taperedTube), smallRadius_(smallRadius), thickness_(thickness) {
  if (!(std::isfinite(smallRadius) && std::isfinite(thickness) && thickness > 0.0 &&
        thickness < std::min(1.0, smallRadius))) {
    throw std::invalid_argument("a tapered tube's thickness must lie strictly between 0 and the "
                                "smaller of its radii 1 and " + std::to_string(smallRadius) +
                                ", got " + std::to_string(thickness));
  }
}

Bounds3 TaperedTube::objectBounds() const {
  const double r = std::max(1.0, smallRadius_);
  return Bounds3{Point3(-r, -r, 0.0), Point3(r, r, 1.0)};
}

// What findCandidates starts from, made apart so that a packet can solve two rays' walls first.
__attribute__((always_inline)) inline TaperedTube::Start TaperedTube::startOf(const Ray& ray) const {
  const double k = taper();
  const Vec3& d = ray.direction;
  Start start;
  // Solved from an origin near the shape, as the tapered cylinder is (tapered_cylinder.hpp).
  start.near = taperedShapeOrigin(ray, smallRadius_);
  // A wall x^2 + y^2 = (r0 + k z)^2 along the ray: A t^2 + 2 B t + C = 0 (findCandidates).
  start.a = d.x * d.x + d.y * d.y - k * k * d.z * d.z;
  return start;
}

// Every crossing of the ray with the tube's surface with tMin < shift + t < tMax, in the order
// the walls and annuli are solved; none of them depends on tMin or tMax, which only choose.
__attribute__((always_inline)) inline int TaperedTube::candidatesFrom(const Ray& ray, const Start& start,
                                                                     double tMin, double tMax,
                                                                     Candidates& found, bool anyWillDo) const {
  const double k = taper();
  const double innerBase = innerBaseRadius();
  const Vec3& d = ray.direction;

  const TaperedOrigin& near = start.near;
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
  const auto inSlab = [&](double t) {
    const double z = o.z + t * d.z;
    return z >= 0.0 && z <= 1.0;
  };

  // A wall x^2 + y^2 = (r0 + k z)^2 along the ray: A t^2 + 2 B t + C = 0. Within the slab
  // 0 <= z <= 1 both walls' radii are positive, so every root there is on the wall itself
  // (not on the mirror nappe of its cone beyond the apex). a is startOf's.
  const double a = start.a;
  // A wall's roots (tapered_tube_walls.hpp), outer before inner, the second when it differs.
  const auto considerRoots = [&](const double* t, Part part) {
    if (inSlab(t[0])) consider(t[0], part);
    if (t[1] != t[0] && inSlab(t[1])) consider(t[1], part);
  };
  if (a == 0.0) {
    // Parallel to the axis (s = 1) or to a generator: one crossing unless b = 0 too; then
    // the ray runs inside or outside this wall without crossing it, or (c = 0) in it, and
    // meets the closed solid where it enters the slab, at a rim.
    const auto wall = [&](double r0, Part part) {
      const double rOrigin = r0 + k * o.z;
      const double b = o.x * d.x + o.y * d.y - k * rOrigin * d.z;
      const double c = o.x * o.x + o.y * o.y - rOrigin * rOrigin;
      if (b != 0.0) {
        const double t = -c / (2.0 * b);
        if (inSlab(t)) consider(t, part);
      } else if (c == 0.0 && d.z != 0.0) {
        consider(-o.z / d.z, part);
        consider((1.0 - o.z) / d.z, part);
      }
    };
    wall(1.0, Part::outerWall);
    if (anyWillDo && count > 0) return count;  // a shadow feeler's question
    wall(innerBase, Part::innerWall);
  } else if (processorHasAvx()) {
    // Both walls at once, with the roots of each alone (the inner wall's solved even where a
    // feeler's question is answered by the outer: in the same registers, it costs nothing).
    double own[4];
    const double* t = start.wallRoots;
    unsigned real = start.realWalls;
    if (t == nullptr) {
      real = taperedWallRootsTogether(o, d, k, a, innerBase, own);
      t = own;
    }
    if (real & 1u) considerRoots(t, Part::outerWall);
    if (anyWillDo && count > 0) return count;  // a shadow feeler's question
    if (real & 2u) considerRoots(t + 2, Part::innerWall);
  } else {
    double t[2];
    if (taperedWallRoots(o, d, k, a, 1.0, t)) considerRoots(t, Part::outerWall);
    if (anyWillDo && count > 0) return count;  // a shadow feeler's question
    if (taperedWallRoots(o, d, k, a, innerBase, t)) considerRoots(t, Part::innerWall);
  }
  if (anyWillDo && count > 0) return count;  // a shadow feeler's question

  // The annuli, with the walls' own radii at their heights (so that a rim is where both the
  // wall and the annulus put it). A ray parallel to them does not cross them; one in their
  // plane meets the solid at a wall.
  if (d.z != 0.0) {
    const auto annulus = [&](double zPlane, Part part) {
      const double t = (zPlane - o.z) / d.z;
      const double x = o.x + t * d.x;
      const double y = o.y + t * d.y;
      const double rho2 = x * x + y * y;
      const double outer = outerRadius(zPlane), inner = innerRadius(zPlane);
      if (rho2 <= outer * outer && rho2 >= inner * inner) consider(t, part);
    };
    annulus(0.0, Part::base);
    annulus(1.0, Part::cap);
  }

  return count;
}

int TaperedTube::findCandidates(const Ray& ray, double tMin, double tMax, Candidates& found,
                                bool anyWillDo) const {
  return candidatesFrom(ray, startOf(ray), tMin, tMax, found, anyWillDo);
}

int TaperedTube::findCandidates(const Ray& ray, const Start& start, double tMin, double tMax,
                                Candidates& found, bool anyWillDo) const {
  return candidatesFrom(ray, start, tMin, tMax, found, anyWillDo);
}

// The hit at one of the candidates (the same whichever others there are).
void TaperedTube::makeHit(const Ray& ray, const Candidates& found, const Candidate* nearest,
                          ShapeHit& hit) const {
  const double k = taper();
  const double innerBase = innerBaseRadius();
  const Vec3& d = ray.direction;
  const Point3& o = found.origin;
  const double shift = found.shift;
  const double t = nearest->t;
  Point3 p = o + t * d;
  Vec3 pointError, normal;
  if (nearest->part == Part::outerWall || nearest->part == Part::innerWall) {
    // Onto the wall: (x, y) scaled radially to r(z). What remains is the rounding of r(z)
    // (of 1 - w and s - 1 too) and of the scaling: a few ulps of the terms.
    const bool outer = nearest->part == Part::outerWall;
    p.z = std::clamp(p.z, 0.0, 1.0);
    const double r0 = outer ? 1.0 : innerBase;
    const double r = r0 + k * p.z;
    const double rho = std::hypot(p.x, p.y);
    if (rho > 0.0) {
      p.x *= r / rho;
      p.y *= r / rho;
    }
    pointError = Vec3(gamma(7) * (std::abs(p.x) + std::abs(p.y) + std::abs(k * p.z) + 1.0));
    // The gradient of x^2 + y^2 - r(z)^2, turned towards the axis for the inner wall (the
    // solid lies outside it).
    const Vec3 gradient(p.x, p.y, -k * r);
    normal = outer ? gradient : -gradient;
  } else {
    // The base or the cap: on the annulus's plane exactly; x and y carry the rounding of
    // o + t d.
    p.z = nearest->part == Part::base ? 0.0 : 1.0;
    pointError = Vec3(gamma(5) * (std::abs(o.x) + std::abs(t * d.x)),
                      gamma(5) * (std::abs(o.y) + std::abs(t * d.y)), 0.0);
    normal = Vec3(0.0, 0.0, nearest->part == Part::base ? -1.0 : 1.0);
  }
  // In the shape its readers copy it in (render/shapes/shape_hit_store.hpp): written field by
  // field, the geometric normal was copied from the normal just stored by loads straddling
  // those stores, and so was every 16-byte move of the Boolean's and the intersector's copies.
  storeShapeHit(hit, shift + t, p, pointError, normal, normal);
}

bool TaperedTube::intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const {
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

bool TaperedTube::occludes(const Ray& ray, double tMin, double tMax) const {
  Candidates found;
  return findCandidates(ray, tMin, tMax, found, true) > 0;
}

template <class Each>
void TaperedTube::lanesInPairs(std::span<const Ray> rays, std::uint32_t lanes, Each&& each) const {
  for (std::uint32_t left = lanes; left != 0;) {
    const int i = std::countr_zero(left);
    left &= left - 1;
    Start first = startOf(rays[std::size_t(i)]);
    if (left == 0 || first.a == 0.0) {
      each(i, first);  // alone: findCandidates solves its walls
      continue;
    }
    const int j = std::countr_zero(left);
    left &= left - 1;
    Start second = startOf(rays[std::size_t(j)]);
    double roots[8];
    if (second.a != 0.0) {
      const unsigned real = taperedWallRootsOfTwoRays(first.near.origin, rays[std::size_t(i)].direction, first.a,
                                                      second.near.origin, rays[std::size_t(j)].direction, second.a,
                                                      taper(), innerBaseRadius(), roots, roots + 4);
      first.wallRoots = roots;
      first.realWalls = real & 3u;
      second.wallRoots = roots + 4;
      second.realWalls = real >> 2;
    }
    each(i, first);
    each(j, second);
  }
}

std::uint32_t TaperedTube::intersectPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                           std::uint32_t lanes, std::span<ShapeHit> hits) const {
  if (!processorHasAvx()) return Shape::intersectPacket(rays, tMin, tMax, lanes, hits);
  std::uint32_t found = 0;
  lanesInPairs(rays, lanes, [&](int i, const Start& start) {
    const Ray& ray = rays[std::size_t(i)];
    Candidates candidates;
    const int count = findCandidates(ray, start, tMin, tMax[std::size_t(i)], candidates, false);
    if (count == 0) return;
    const Candidate* nearest = &candidates.list[0];
    for (int c = 1; c < count; ++c) {
      if (candidates.list[c].t < nearest->t) nearest = &candidates.list[c];
    }
    makeHit(ray, candidates, nearest, hits[std::size_t(i)]);
    found |= 1u << i;
  });
  return found;
}

std::uint32_t TaperedTube::occludesPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                          std::uint32_t lanes) const {
  if (!processorHasAvx()) return Shape::occludesPacket(rays, tMin, tMax, lanes);
  std::uint32_t blocked = 0;
  lanesInPairs(rays, lanes, [&](int i, const Start& start) {
    Candidates candidates;
    if (findCandidates(rays[std::size_t(i)], start, tMin, tMax[std::size_t(i)], candidates, true) > 0) {
      blocked |= 1u << i;
    }
  });
  return blocked;
}

// Every crossing from one solve, in order (render/shapes/hits_in_order.hpp).
std::size_t TaperedTube::hitsInOrder(const Ray& ray, double tMin, std::span<ShapeHit> hits) const {
  Candidates found;
  const int count = findCandidates(ray, tMin, infinity, found, false);
  return candidatesInOrder<maxCandidates>(found.list, count, found.shift, tMin, hits,
                                          [&](const Candidate* candidate, ShapeHit& hit) {
                                            makeHit(ray, found, candidate, hit);
                                          });
}

}  // namespace hillray
