// The exact surfaces of the shapes in long double (exact_shapes.hpp), each computed from the
// numbers that define the shape, independently of the shape's own intersection code.
#include "tests/support/exact_shapes.hpp"

#include "render/shapes/convex_polyhedron.hpp"
#include "render/shapes/tapered_cylinder.hpp"
#include "render/shapes/tapered_tube.hpp"
#include "render/shapes/torus.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

namespace hillray::testing_support {
namespace {

void sortCrossings(std::vector<ExactCrossing>& crossings) {
  std::sort(crossings.begin(), crossings.end(),
            [](const ExactCrossing& a, const ExactCrossing& b) { return a.t < b.t; });
}

// Newton steps on an implicit function along the ray, from a good first guess.
template <class Implicit, class Gradient>
Real polish(const ExactRay& ray, Real t, const Implicit& f, const Gradient& gradient) {
  for (int step = 0; step < 4; ++step) {
    const RVec p = ray.at(t);
    const Real slope = glm::dot(gradient(p), ray.direction);
    if (slope == 0) break;
    t -= f(p) / slope;
  }
  return t;
}

// The roots of a t^2 + 2 b t + c, by the stable pair.
int quadraticRoots(Real a, Real b, Real c, Real roots[2]) {
  if (a == 0) {
    if (b == 0) return 0;
    roots[0] = -c / (2 * b);
    return 1;
  }
  const Real discriminant = b * b - a * c;
  if (discriminant < 0) return 0;
  const Real q = -(b + std::copysign(std::sqrt(discriminant), b));
  roots[0] = q == 0 ? 0 : c / q;
  roots[1] = q / a;
  return 2;
}

class ExactSphere final : public ExactShape {
 public:
  std::vector<ExactCrossing> crossings(const ExactRay& ray) const override {
    const auto f = [](const RVec& p) { return glm::dot(p, p) - 1; };
    const auto gradient = [](const RVec& p) { return Real(2) * p; };
    // From the point of the line nearest the centre, so far origins lose nothing.
    const Real dd = glm::dot(ray.direction, ray.direction);
    const Real shift = -glm::dot(ray.origin, ray.direction) / dd;
    const RVec o = ray.at(shift);
    Real roots[2];
    const int count = quadraticRoots(dd, glm::dot(o, ray.direction), glm::dot(o, o) - 1, roots);
    std::vector<ExactCrossing> result;
    for (int i = 0; i < count; ++i) {
      const Real t = polish(ray, shift + roots[i], f, gradient);
      result.push_back({t, ray.at(t)});
    }
    sortCrossings(result);
    return result;
  }
  RVec nearestSurfacePoint(const RVec& p) const override { return p / glm::length(p); }
  bool inside(const RVec& q) const override { return glm::dot(q, q) < 1; }
};

// The convex solid of half-spaces n.p <= offset (the cube: the six faces at +-1).
class ExactConvexPolyhedron final : public ExactShape {
 public:
  struct Face {
    RVec normal;  // unit, or exactly axis-aligned
    Real offset;
  };
  explicit ExactConvexPolyhedron(std::vector<Face> faces) : faces_(std::move(faces)) {}

  std::vector<ExactCrossing> crossings(const ExactRay& ray) const override {
    Real tIn = -realInfinity, tOut = realInfinity;
    RVec normalIn(0), normalOut(0);
    for (const Face& face : faces_) {
      const Real numer = face.offset - glm::dot(face.normal, ray.origin);
      const Real denom = glm::dot(face.normal, ray.direction);
      if (denom == 0) {
        if (numer < 0) return {};
        continue;
      }
      const Real t = numer / denom;
      if (denom > 0 && t < tOut) tOut = t, normalOut = face.normal;
      if (denom < 0 && t > tIn) tIn = t, normalIn = face.normal;
    }
    if (!(tIn <= tOut) || std::isinf(tIn) || std::isinf(tOut)) return {};
    return {{tIn, normalIn}, {tOut, normalOut}};
  }
  RVec nearestSurfacePoint(const RVec& point) const override {
    // Project onto the most violated face until none is (alternating projections reach an
    // edge point in a few steps); from inside, onto the nearest face.
    RVec p = point;
    for (int step = 0; step < 16; ++step) {
      const Face* worst = &faces_[0];
      Real worstDistance = -realInfinity;
      for (const Face& face : faces_) {
        const Real distance = (glm::dot(face.normal, p) - face.offset) / glm::length(face.normal);
        if (distance > worstDistance) worstDistance = distance, worst = &face;
      }
      if (worstDistance == 0) break;
      p -= worstDistance * worst->normal / glm::length(worst->normal);
      if (worstDistance < 0) break;
    }
    return p;
  }
  bool inside(const RVec& q) const override {
    for (const Face& face : faces_) {
      if (!(glm::dot(face.normal, q) < face.offset)) return false;
    }
    return true;
  }

 private:
  std::vector<Face> faces_;
};

// The walls of Hill's tapered shapes, x^2 + y^2 = (r0 + k z)^2: the implicit function's
// gradient at p, and p's foot on the wall by Newton steps along it (p near the wall).
RVec taperedWallGradient(Real r0, Real k, const RVec& p) { return RVec(2 * p.x, 2 * p.y, -2 * k * (r0 + k * p.z)); }

RVec footOnTaperedWall(Real r0, Real k, const RVec& p) {
  RVec q = p;
  for (int step = 0; step < 3; ++step) {
    const RVec g = taperedWallGradient(r0, k, q);
    const Real r = r0 + k * q.z;
    q -= (q.x * q.x + q.y * q.y - r * r) / glm::dot(g, g) * g;
  }
  return q;
}

// Where the whole line crosses the tapered wall's double cone, polished: the roots of its
// quadratic from the point of the line nearest the middle of the axis (so far origins lose
// nothing), then Newton steps on the implicit function. Returns how many (0 to 2).
int taperedWallRoots(const ExactRay& ray, Real r0, Real k, Real roots[2]) {
  const RVec& d = ray.direction;
  const auto f = [&](const RVec& p) {
    const Real r = r0 + k * p.z;
    return p.x * p.x + p.y * p.y - r * r;
  };
  const auto gradient = [&](const RVec& p) { return taperedWallGradient(r0, k, p); };
  const RVec centre(0, 0, 0.5L);
  const Real shift = glm::dot(centre - ray.origin, d) / glm::dot(d, d);
  const RVec o = ray.at(shift);
  const Real rOrigin = r0 + k * o.z;
  const int count = quadraticRoots(d.x * d.x + d.y * d.y - k * k * d.z * d.z, o.x * d.x + o.y * d.y - k * rOrigin * d.z,
                                   o.x * o.x + o.y * o.y - rOrigin * rOrigin, roots);
  for (int i = 0; i < count; ++i) roots[i] = polish(ray, shift + roots[i], f, gradient);
  return count;
}

// The point of the circle of `radius` round the z axis at height z nearest p (on the axis,
// any point of it: the one towards +x).
RVec onCircle(const RVec& p, Real radius, Real z) {
  const Real rho = std::hypot(p.x, p.y);
  return rho > 0 ? RVec(p.x * radius / rho, p.y * radius / rho, z) : RVec(radius, 0, z);
}

// The first of the candidates nearest p.
RVec nearestTo(const RVec& p, const std::vector<RVec>& candidates) {
  RVec best = candidates[0];
  for (const RVec& c : candidates) {
    if (glm::length(c - p) < glm::length(best - p)) best = c;
  }
  return best;
}

// Hill's tapered cylinder: the wall x^2 + y^2 = (1 + k z)^2 for 0 <= z <= 1, k = s - 1
// (exact in long double), the base disk z = 0 of radius 1 and the cap z = 1 of radius s.
class ExactTaperedCylinder final : public ExactShape {
 public:
  explicit ExactTaperedCylinder(double smallRadius) : s_(smallRadius), k_(Real(smallRadius) - 1) {}

  std::vector<ExactCrossing> crossings(const ExactRay& ray) const override {
    std::vector<ExactCrossing> result;
    const RVec& d = ray.direction;
    Real roots[2];
    const int count = taperedWallRoots(ray, 1, k_, roots);
    for (int i = 0; i < count; ++i) {
      const Real t = roots[i];
      const RVec p = ray.at(t);
      if (p.z >= 0 && p.z <= 1 && 1 + k_ * p.z >= 0) result.push_back({t, wallGradient(p)});
    }
    if (d.z != 0) {
      const auto disk = [&](Real z, Real radius, Real normalZ) {
        const Real t = (z - ray.origin.z) / d.z;
        const RVec p = ray.at(t);
        if (p.x * p.x + p.y * p.y <= radius * radius) result.push_back({t, RVec(0, 0, normalZ)});
      };
      disk(0, 1, -1);
      if (s_ > 0) disk(1, s_, 1);
    }
    sortCrossings(result);
    return result;
  }
  RVec nearestSurfacePoint(const RVec& p) const override {
    std::vector<RVec> candidates;
    const Real rho = std::hypot(p.x, p.y);
    const RVec q = footOnTaperedWall(1, k_, p);
    if (q.z >= 0 && q.z <= 1) candidates.push_back(q);
    candidates.push_back(rho <= 1 ? RVec(p.x, p.y, 0) : onCircle(p, 1, 0));
    candidates.push_back(rho <= s_ ? RVec(p.x, p.y, 1) : onCircle(p, s_, 1));
    return nearestTo(p, candidates);
  }
  bool inside(const RVec& q) const override {
    const Real r = 1 + k_ * q.z;
    return q.z > 0 && q.z < 1 && q.x * q.x + q.y * q.y < r * r;
  }

 private:
  RVec wallGradient(const RVec& p) const { return taperedWallGradient(1, k_, p); }
  Real s_;
  Real k_;
};

// The course's tapered tube: the outer wall x^2 + y^2 = (1 + k z)^2 and the inner wall
// x^2 + y^2 = (1 - w + k z)^2 for 0 <= z <= 1, k = s - 1 and 1 - w exact in long double, and
// the annuli between them at z = 0 and z = 1. The solid lies between the walls.
class ExactTaperedTube final : public ExactShape {
 public:
  ExactTaperedTube(double smallRadius, double thickness)
      : k_(Real(smallRadius) - 1), innerBase_(1 - Real(thickness)) {
    convex = false;
  }

  std::vector<ExactCrossing> crossings(const ExactRay& ray) const override {
    std::vector<ExactCrossing> result;
    const RVec& d = ray.direction;
    for (const Real r0 : {Real(1), innerBase_}) {
      const Real sign = r0 == 1 ? 1 : -1;  // the inner wall's outward normal faces the axis
      Real roots[2];
      const int count = taperedWallRoots(ray, r0, k_, roots);
      for (int i = 0; i < count; ++i) {
        const Real t = roots[i];
        const RVec p = ray.at(t);
        if (p.z >= 0 && p.z <= 1) result.push_back({t, sign * wallGradient(r0, p)});
      }
    }
    if (d.z != 0) {
      const auto annulus = [&](Real z, Real normalZ) {
        const Real t = (z - ray.origin.z) / d.z;
        const RVec p = ray.at(t);
        const Real rho2 = p.x * p.x + p.y * p.y;
        const Real outer = 1 + k_ * z, inner = innerBase_ + k_ * z;
        if (rho2 <= outer * outer && rho2 >= inner * inner) result.push_back({t, RVec(0, 0, normalZ)});
      };
      annulus(0, -1);
      annulus(1, 1);
    }
    sortCrossings(result);
    return result;
  }
  RVec nearestSurfacePoint(const RVec& p) const override {
    std::vector<RVec> candidates;
    const Real rho = std::hypot(p.x, p.y);
    for (const Real r0 : {Real(1), innerBase_}) {
      const RVec q = footOnTaperedWall(r0, k_, p);
      if (q.z >= 0 && q.z <= 1) candidates.push_back(q);
    }
    for (const Real z : {Real(0), Real(1)}) {
      const Real outer = 1 + k_ * z, inner = innerBase_ + k_ * z;
      // Over the annulus: straight down onto it (exactly); else onto its nearer rim.
      candidates.push_back(rho >= inner && rho <= outer ? RVec(p.x, p.y, z)
                                                        : onCircle(p, std::clamp(rho, inner, outer), z));
    }
    return nearestTo(p, candidates);
  }
  bool inside(const RVec& q) const override {
    const Real rho2 = q.x * q.x + q.y * q.y;
    const Real outer = 1 + k_ * q.z, inner = innerBase_ + k_ * q.z;
    return q.z > 0 && q.z < 1 && rho2 < outer * outer && rho2 > inner * inner;
  }

 private:
  RVec wallGradient(Real r0, const RVec& p) const { return taperedWallGradient(r0, k_, p); }
  Real k_;
  Real innerBase_;
};

// The square |x|, |y| <= 1 of z = 0, or (unbounded) the plane z = 0 bounding z <= 0.
class ExactZPlane final : public ExactShape {
 public:
  explicit ExactZPlane(bool unbounded) : unbounded_(unbounded) {
    closed = unbounded;  // the plane bounds its half-space; the square bounds nothing
    flat = true;
  }
  std::vector<ExactCrossing> crossings(const ExactRay& ray) const override {
    if (ray.direction.z == 0) return {};
    const Real t = -ray.origin.z / ray.direction.z;
    const RVec p = ray.at(t);
    if (!unbounded_ && (std::abs(p.x) > 1 || std::abs(p.y) > 1)) return {};
    return {{t, RVec(0, 0, 1)}};
  }
  RVec nearestSurfacePoint(const RVec& p) const override {
    if (unbounded_) return RVec(p.x, p.y, 0);
    return RVec(std::clamp<Real>(p.x, -1, 1), std::clamp<Real>(p.y, -1, 1), 0);
  }
  bool inside(const RVec& q) const override { return q.z < 0; }

 private:
  bool unbounded_;
};

// The torus (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2) = 0 with Torus's R and r.
class ExactTorus final : public ExactShape {
 public:
  ExactTorus() { convex = false; }
  std::vector<ExactCrossing> crossings(const ExactRay& ray) const override {
    // The roots of F along the line's stretch through the bounding box, bracketed by sign
    // changes on a fine grid and bisected to the last bit. (A root pair closer than the grid
    // spacing, a ray all but tangent to the tube, can be missed; the checks below only look
    // for the crossing the shape reports and for ones clearly before it.)
    const Real half[3] = {R_ + r_, R_ + r_, r_};
    Real lo = -realInfinity, hi = realInfinity;
    for (int axis = 0; axis < 3; ++axis) {
      const Real o = ray.origin[axis], d = ray.direction[axis];
      if (d == 0) {
        if (std::abs(o) > half[axis]) return {};
        continue;
      }
      Real near = (-half[axis] - o) / d, far = (half[axis] - o) / d;
      if (near > far) std::swap(near, far);
      lo = std::max(lo, near);
      hi = std::min(hi, far);
    }
    if (!(lo < hi)) return {};
    // Sign changes of F along the line on a grid bracket the roots; between grid points where
    // F does not change sign but its slope does, the extremum is found and, if F changes sign
    // there, the two roots on either side of it are bracketed too (a ray grazing the tube).
    const RVec& d = ray.direction;
    const auto h = [&](Real t) { return implicit(ray.at(t)); };
    const auto slope = [&](Real t) { return glm::dot(gradient(ray.at(t)), d); };
    std::vector<ExactCrossing> result;
    const auto bisect = [&](Real a, Real b, const auto& f) {
      const bool negativeAtA = f(a) < 0;
      for (int step = 0; step < 200; ++step) {
        const Real middle = a + (b - a) / 2;
        if (middle == a || middle == b) break;
        if ((f(middle) < 0) == negativeAtA) a = middle;
        else b = middle;
      }
      return std::abs(f(a)) < std::abs(f(b)) ? a : b;
    };
    const auto addRoot = [&](Real a, Real b) {
      const Real root = bisect(a, b, h);
      result.push_back({root, gradient(ray.at(root))});
    };
    constexpr int samples = 1024;
    for (int i = 0; i < samples; ++i) {
      const Real a = lo + (hi - lo) * i / samples, b = lo + (hi - lo) * (i + 1) / samples;
      const Real ha = h(a), hb = h(b);
      if ((ha < 0) != (hb < 0)) {
        addRoot(a, b);
      } else if ((slope(a) < 0) != (slope(b) < 0)) {
        const Real extremum = bisect(a, b, slope);
        if ((h(extremum) < 0) != (ha < 0)) {
          addRoot(a, extremum);
          addRoot(extremum, b);
        }
      }
    }
    return result;
  }
  RVec nearestSurfacePoint(const RVec& p) const override {
    const Real rho = std::hypot(p.x, p.y);
    const RVec centre(R_ * p.x / rho, R_ * p.y / rho, 0);
    return centre + r_ * (p - centre) / glm::length(p - centre);
  }
  bool inside(const RVec& q) const override { return implicit(q) < 0; }

 private:
  Real implicit(const RVec& p) const {
    const Real q = glm::dot(p, p) + R_ * R_ - r_ * r_;
    return q * q - 4 * R_ * R_ * (p.x * p.x + p.y * p.y);
  }
  RVec gradient(const RVec& p) const {
    const Real q = glm::dot(p, p) + R_ * R_ - r_ * r_;
    return 4 * q * p - 8 * R_ * R_ * RVec(p.x, p.y, 0);
  }
  Real R_ = Torus::majorRadius;
  Real r_ = Torus::minorRadius;
};

// The triangles of a mesh as built (float32 corners, exact in long double).
class ExactMesh final : public ExactShape {
 public:
  explicit ExactMesh(const TriangleMesh& mesh) {
    for (const MeshData::Triangle& t : mesh.triangles()) {
      const std::array<RVec, 3> corners{widen(mesh.positions()[t.vertex[0]]),
                                        widen(mesh.positions()[t.vertex[1]]),
                                        widen(mesh.positions()[t.vertex[2]])};
      triangles_.push_back(corners);
      Sphere3 sphere;
      sphere.centre = Vec3((corners[0] + corners[1] + corners[2]) / Real(3));
      for (const RVec& c : corners) {
        sphere.radius = std::max(sphere.radius, glm::length(Vec3(c) - sphere.centre));
      }
      spheres_.push_back(sphere);
    }
    // Closed: every edge is shared by exactly two triangles, once in each direction.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const MeshData::Triangle& t : mesh.triangles()) {
      for (int c = 0; c < 3; ++c) ++directed[{t.vertex[c], t.vertex[(c + 1) % 3]}];
    }
    closed = true;
    for (const auto& [edge, uses] : directed) {
      const auto reverse = directed.find({edge.second, edge.first});
      if (uses != 1) consistent_ = false;
      if (uses != 1 || reverse == directed.end() || reverse->second != 1) closed = false;
    }
    // Convex: no corner lies outside the plane of any triangle.
    convex = closed;
    for (const auto& t : triangles_) {
      const RVec n = glm::cross(t[1] - t[0], t[2] - t[0]);
      for (const auto& other : triangles_) {
        for (const RVec& v : other) {
          if (glm::dot(n, v - t[0]) > 0) convex = false;
        }
      }
      if (!convex) break;
    }
  }

  std::vector<ExactCrossing> crossings(const ExactRay& ray) const override {
    std::vector<ExactCrossing> result;
    const Vec3 origin(ray.origin), unit = glm::normalize(Vec3(ray.direction));
    for (std::size_t i = 0; i < triangles_.size(); ++i) {
      // A prefilter in double: the line passes within the triangle's bounding sphere. Its
      // rounding is far below the margin (1e-9 of the distances: the test's rays are exact
      // doubles, so only this arithmetic rounds).
      const Vec3 toCentre = spheres_[i].centre - origin;
      const double distance = glm::length(glm::cross(toCentre, unit));
      const double margin = 1e-9 * (glm::length(toCentre) + spheres_[i].radius);
      if (distance > spheres_[i].radius + margin) continue;
      const auto& t = triangles_[i];
      const RVec e1 = t[1] - t[0], e2 = t[2] - t[0];
      const RVec pv = glm::cross(ray.direction, e2);
      const Real det = glm::dot(e1, pv);
      if (det == 0) continue;
      const RVec tv = ray.origin - t[0];
      const Real u = glm::dot(tv, pv) / det;
      const RVec qv = glm::cross(tv, e1);
      const Real v = glm::dot(ray.direction, qv) / det;
      if (u < 0 || v < 0 || u + v > 1) continue;
      result.push_back({glm::dot(e2, qv) / det, glm::cross(e1, e2)});
    }
    sortCrossings(result);
    return result;
  }
  RVec nearestSurfacePoint(const RVec& p) const override {
    RVec best(realInfinity);
    Real bestDistance = realInfinity;
    for (std::size_t i = 0; i < triangles_.size(); ++i) {
      // No point of a triangle is nearer than its bounding sphere (with a margin for rounding).
      const Real toSphere = glm::length(widen(spheres_[i].centre) - p) - spheres_[i].radius;
      if (toSphere > bestDistance * (1 + 1e-9L) + 1e-12L) continue;
      const auto& t = triangles_[i];
      const RVec q = nearestOnTriangle(p, t[0], t[1], t[2]);
      const Real distance = glm::length(q - p);
      if (distance < bestDistance) best = q, bestDistance = distance;
    }
    return best;
  }
  // No edge is used twice in the same direction, and the volume the triangles enclose, each
  // counted with its orientation (the divergence theorem; for an open mesh, the cones of its
  // triangles to the origin), is positive. The teapot is open (its lid sits in the rim with a
  // gap, its spout is open at the tip, and the spout and handle end inside the body), so this
  // is how it is held to facing out.
  bool facesOutAsAWhole() const override {
    Real volume = 0;
    for (const auto& t : triangles_) volume += glm::dot(t[0], glm::cross(t[1], t[2])) / 6;
    return consistent_ && volume > 0;
  }

  bool inside(const RVec& q) const override {
    // Parity of the crossings of a ray in a direction no mesh edge lines up with.
    const ExactRay probe{q, RVec(0.3141592653589793L, 0.2718281828459045L, 0.9142135623730950L)};
    int count = 0;
    for (const ExactCrossing& c : crossings(probe)) count += c.t > 0;
    return count % 2 == 1;
  }

 private:
  // The point of triangle abc nearest p (Voronoi regions of its corners, edges and face).
  static RVec nearestOnTriangle(const RVec& p, const RVec& a, const RVec& b, const RVec& c) {
    const RVec ab = b - a, ac = c - a, ap = p - a;
    const Real d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const RVec bp = p - b;
    const Real d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const Real vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
    const RVec cp = p - c;
    const Real d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const Real vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
    const Real va = d3 * d6 - d5 * d4;
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
      return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    }
    // Over the face: p moved onto its plane along the normal (p itself when it lies in it).
    const RVec n = glm::cross(ab, ac);
    return p - (glm::dot(ap, n) / glm::dot(n, n)) * n;
  }
  struct Sphere3 {
    Vec3 centre{0.0};
    double radius = 0.0;
  };
  std::vector<std::array<RVec, 3>> triangles_;
  std::vector<Sphere3> spheres_;
  bool consistent_ = true;  // no edge is used twice in the same direction
};

std::vector<ExactConvexPolyhedron::Face> cubeFaces() {
  std::vector<ExactConvexPolyhedron::Face> faces;
  for (int axis = 0; axis < 3; ++axis) {
    for (const Real sign : {Real(1), Real(-1)}) {
      RVec n(0);
      n[axis] = sign;
      faces.push_back({n, 1});
    }
  }
  return faces;
}

std::vector<ExactConvexPolyhedron::Face> facesOf(const ConvexPolyhedron& solid) {
  std::vector<ExactConvexPolyhedron::Face> faces;
  for (const HalfSpace& face : solid.faces()) faces.push_back({widen(face.normal), face.offset});
  return faces;
}

}  // namespace

// The exact geometry of each kind. Each kind is made by one class (shape.hpp), whose data the
// casts read.
std::unique_ptr<ExactShape> exactShape(const Shape& shape) {
  switch (shape.kind()) {
    case ShapeKind::cube: return std::make_unique<ExactConvexPolyhedron>(cubeFaces());
    case ShapeKind::sphere: return std::make_unique<ExactSphere>();
    case ShapeKind::taperedCylinder:
    case ShapeKind::cylinder:
    case ShapeKind::cone:
      return std::make_unique<ExactTaperedCylinder>(
          static_cast<const TaperedCylinder&>(shape).smallRadius());
    case ShapeKind::taperedTube: {
      const auto& tube = static_cast<const TaperedTube&>(shape);
      return std::make_unique<ExactTaperedTube>(tube.smallRadius(), tube.thickness());
    }
    case ShapeKind::square: return std::make_unique<ExactZPlane>(false);
    case ShapeKind::plane: return std::make_unique<ExactZPlane>(true);
    case ShapeKind::torus: return std::make_unique<ExactTorus>();
    case ShapeKind::tetrahedron:
    case ShapeKind::octahedron:
    case ShapeKind::dodecahedron:
    case ShapeKind::icosahedron:
    case ShapeKind::buckyball:
    case ShapeKind::diamond:
    case ShapeKind::polyhedron:
      return std::make_unique<ExactConvexPolyhedron>(
          facesOf(static_cast<const ConvexPolyhedron&>(shape)));
    case ShapeKind::teapot:
    case ShapeKind::mesh:
    case ShapeKind::extrude:
      return std::make_unique<ExactMesh>(static_cast<const TriangleMesh&>(shape));
  }
  return nullptr;
}

}  // namespace hillray::testing_support
