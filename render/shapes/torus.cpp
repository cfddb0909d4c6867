#include "render/shapes/torus.hpp"

#include "render/float_error.hpp"
#include "render/shapes/quartic.hpp"

#include <array>
#include <cmath>

namespace hillray {
namespace {

constexpr double R = Torus::majorRadius;
constexpr double r = Torus::minorRadius;
constexpr double boundingRadius = R + r;  // of the sphere about the origin through the rim

// The quartic is searched over the ray's stretch inside the bounding box widened by this
// much (object units, the torus being of size 1). It only has to exceed the rounding of the
// preconditioned origin (an ulp of the original distance: 1e-10 at 1e6) so that a ray
// touching the box's faces keeps its root; any root it adds outside the box is not on the
// torus, so it can add nothing wrong.
constexpr double searchMargin = 1e-6;

// The parameter range (along a unit direction u from o) inside the widened bounding box.
bool boxRange(const Point3& o, const Vec3& u, double& lo, double& hi) {
  const Vec3 half(boundingRadius + searchMargin, boundingRadius + searchMargin, r + searchMargin);
  lo = -infinity;
  hi = infinity;
  for (int axis = 0; axis < 3; ++axis) {
    if (u[axis] == 0.0) {
      if (std::abs(o[axis]) > half[axis]) return false;
      continue;
    }
    double near = (-half[axis] - o[axis]) / u[axis];
    double far = (half[axis] - o[axis]) / u[axis];
    if (near > far) std::swap(near, far);
    lo = std::max(lo, near);
    hi = std::min(hi, far);
  }
  return lo <= hi;
}

}  // namespace

bool Torus::intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const {
  // Solve along the unit direction u = d / |d| (so the coefficients are of the torus' size
  // whatever the ray's scale); the parameter s along u is t |d|.
  const double length = glm::length(ray.direction);
  if (!(length > 0.0)) return false;
  const Vec3 u = ray.direction / length;

  // Precondition: an origin outside the bounding sphere moves along the ray to the point
  // nearest the centre (the shift is added back to s), so every coefficient below is of the
  // size of the torus however far the origin; a distant origin would otherwise swamp the
  // quartic's constant term. Origins nearer (rays spawned off the surface) stay, so roots
  // near s = 0 keep full precision.
  Point3 o = ray.origin;
  double shift = 0.0;
  if (glm::dot(o, o) > boundingRadius * boundingRadius) {
    shift = -glm::dot(o, u);
    o += shift * u;
  }
  double lo, hi;
  if (!boxRange(o, u, lo, hi)) return false;
  // Only roots with tMin < t < tMax matter; the margin keeps those at the ends.
  lo = std::max(lo, tMin * length - shift - searchMargin);
  hi = std::min(hi, tMax * length - shift + searchMargin);
  if (!(lo <= hi)) return false;

  // |p|^2 + R^2 - r^2 along the ray is a s^2 + 2 n s + k; the quartic is its square minus
  // 4 R^2 (x^2 + y^2).
  const double a = glm::dot(u, u);
  const double n = glm::dot(o, u);
  const double k = glm::dot(o, o) + (R * R - r * r);
  const double uxy = u.x * u.x + u.y * u.y;
  const double ouxy = o.x * u.x + o.y * u.y;
  const double oxy = o.x * o.x + o.y * o.y;
  const QuarticCoefficients c = {k * k - 4.0 * R * R * oxy, 4.0 * n * k - 8.0 * R * R * ouxy,
                                 4.0 * n * n + 2.0 * a * k - 4.0 * R * R * uxy, 4.0 * a * n, a * a};
  std::array<double, 4> roots;
  // Only crossings: a ray touching the tube without entering it (the quartic's double root)
  // is no hit, as the sphere's and the cylinder's tangents, and as in POV-Ray. A ray inside
  // the tube by more than the quartic's rounding has two roots with a sign change at each.
  const int count = solveQuartic(c, lo, hi, roots, QuarticRoots::crossings);
  for (int i = 0; i < count; ++i) {
    const double t = (shift + roots[i]) / length;
    if (!(t > tMin)) continue;
    if (!(t < tMax)) return false;

    // Onto the torus: the nearest point of the centre circle, then out along the tube's
    // radius through the computed point. The normal is that radius.
    Point3 p = o + roots[i] * u;
    const double rho = std::hypot(p.x, p.y);
    const Point3 centre(R * p.x / rho, R * p.y / rho, 0.0);
    const Vec3 radial = p - centre;
    p = centre + (r / glm::length(radial)) * radial;
    // The error that matters is the one along the normal that decides on which side of the
    // surface a spawned origin evaluates: the quartic's constant term (the implicit function
    // at the origin) is computed to within gamma(12) of its terms (|p|^2 + R^2 - r^2)^2 +
    // 4 R^2 rho^2, and |grad F| = 8 R r rho on the torus, so an origin moved by that ratio
    // along the normal has the right sign there. The reprojection adds a few ulps of p.
    const double q = glm::dot(p, p) + (R * R - r * r);
    const double rhoHit = std::hypot(p.x, p.y);
    const double implicitError =
        gamma(12) * (q * q + 4.0 * R * R * rhoHit * rhoHit) / (8.0 * R * r * rhoHit);
    hit.t = t;
    hit.point = p;
    hit.pointError = Vec3(implicitError) + gamma(5) * glm::abs(p);
    hit.normal = p - Point3(R * p.x / rhoHit, R * p.y / rhoHit, 0.0);
    hit.geometricNormal = hit.normal;
    return true;
  }
  return false;
}

}  // namespace hillray
