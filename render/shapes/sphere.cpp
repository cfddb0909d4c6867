#include "render/shapes/sphere.hpp"

#include "render/float_error.hpp"
#include "render/shapes/ray_lanes.hpp"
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

namespace {

// glm::dot, four lanes: (u.x v.x + u.y v.y) + u.z v.z.
HILLRAY_AVX_LANES __m256d dotLanes(const __m256d u[3], const __m256d v[3]) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(u[0], v[0]), _mm256_mul_pd(u[1], v[1])),
                       _mm256_mul_pd(u[2], v[2]));
}

// nearestCrossing's verdict for four rays at once (ray_lanes.hpp): its operations in its
// order (glm::dot's (x x' + y y') + z z'), each branch a choice between both sides. A group
// whose lanes all leave at the first test (a feeler leaving the sphere it lies on) stops
// there, before the square root and the divisions; otherwise every lane goes on, the answer
// of one that left dropped.
HILLRAY_AVX_LANES unsigned crossingsBelow(const avxLanes::RayLanes& ray, double tMin, __m256d tMax,
                                          const avxLanes::FourLanes& group) {
  using namespace avxLanes;
  const __m256d zero = _mm256_setzero_pd();
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d signBit = _mm256_set1_pd(-0.0);
  const __m256d* o = ray.origin;
  const __m256d* d = ray.direction;
  const __m256d a = dotLanes(d, d);
  const __m256d b = dotLanes(o, d);
  const __m256d c = _mm256_sub_pd(dotLanes(o, o), one);
  // b > 0 && c > 0 && tMin >= 0: no crossing (nearestCrossing's early answer).
  __m256d out = tMin >= 0.0 ? _mm256_and_pd(greater(b, zero), greater(c, zero)) : zero;
  if (maskBits(out, group) == (1u << group.count) - 1u) return 0;
  const __m256d along = _mm256_div_pd(b, a);
  const __m256d nearest[3] = {_mm256_sub_pd(o[0], _mm256_mul_pd(along, d[0])),
                              _mm256_sub_pd(o[1], _mm256_mul_pd(along, d[1])),
                              _mm256_sub_pd(o[2], _mm256_mul_pd(along, d[2]))};
  const __m256d discriminant = _mm256_mul_pd(a, _mm256_sub_pd(one, dotLanes(nearest, nearest)));
  out = _mm256_or_pd(out, _mm256_cmp_pd(discriminant, zero, _CMP_NGT_UQ));  // !(discriminant > 0)
  const __m256d root = _mm256_sqrt_pd(discriminant);
  // -(b + std::copysign(root, b)): root's magnitude with b's sign, the sum's sign flipped.
  const __m256d signedRoot = _mm256_or_pd(_mm256_andnot_pd(signBit, root), _mm256_and_pd(signBit, b));
  const __m256d q = _mm256_xor_pd(_mm256_add_pd(b, signedRoot), signBit);
  __m256d t0 = select(equal(q, zero), zero, _mm256_div_pd(c, q));
  __m256d t1 = _mm256_div_pd(q, a);
  const __m256d swap = greater(t0, t1);
  const __m256d first = select(swap, t1, t0);
  const __m256d second = select(swap, t0, t1);
  const __m256d lowest = _mm256_set1_pd(tMin);
  const __m256d firstAhead = greater(first, lowest);
  const __m256d t = select(firstAhead, first, second);
  const __m256d ahead = _mm256_or_pd(firstAhead, greater(second, lowest));
  return maskBits(_mm256_andnot_pd(out, _mm256_and_pd(ahead, less(t, tMax))), group);
}

// Sphere::occludes for the lanes asked, four rays at a time; a group of one goes through the
// scalar test.
__attribute__((target("avx"))) std::uint32_t occludedBySphereFourAtATime(const Sphere& sphere,
                                                                        std::span<const Ray> rays, double tMin,
                                                                        std::span<const double> tMax,
                                                                        std::uint32_t tested) {
  std::uint32_t blocked = 0;
  avxLanes::FourLaneGroups groups(tested);
  for (avxLanes::FourLanes group; groups.next(group);) {
    if (group.count == 1) {
      const std::size_t i = std::size_t(group.index[0]);
      if (sphere.occludes(rays[i], tMin, tMax[i])) blocked |= 1u << i;
      continue;
    }
    avxLanes::RayLanes ray;
    avxLanes::gather(rays.data(), group, ray);
    blocked |= group.toPacket(crossingsBelow(ray, tMin, avxLanes::gatherLimits(tMax.data(), group), group));
  }
  return blocked;
}

}  // namespace

std::uint32_t Sphere::occludesPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                     std::uint32_t lanes) const {
  if (!avxLanes::fourWide()) return Shape::occludesPacket(rays, tMin, tMax, lanes);
  return occludedBySphereFourAtATime(*this, rays, tMin, tMax, lanes);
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
