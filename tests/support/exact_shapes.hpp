#pragma once
// The exact surfaces of the shapes, recomputed independently in long double from the numbers
// that define each shape, for the shape contract test (tests/render/shape_contract_test.cpp):
// every crossing of a ray's line, the surface point nearest a point, and the solid's inside.
// exactShape's switch names every ShapeKind, so a new kind does not build (-Werror=switch)
// until it has its exact geometry here.

#include "render/geometry.hpp"
#include "render/shapes/shape.hpp"

#include <glm/glm.hpp>

#include <limits>
#include <memory>
#include <vector>

namespace hillray::testing_support {

using Real = long double;
using RVec = glm::vec<3, Real>;
constexpr Real realInfinity = std::numeric_limits<Real>::infinity();

inline RVec widen(const Vec3& v) { return RVec(v.x, v.y, v.z); }
inline RVec widen(const glm::vec3& v) { return RVec(v.x, v.y, v.z); }

struct ExactRay {
  RVec origin;
  RVec direction;
  RVec at(Real t) const { return origin + t * direction; }
};

// A crossing of the exact surface: t and the outward normal there (not unit length).
struct ExactCrossing {
  Real t;
  RVec normal;
};

// A shape's exact surface (its defining numbers taken as exact), and the solid it bounds.
class ExactShape {
 public:
  virtual ~ExactShape() = default;
  // Every crossing of the whole line with the surface, ascending in t.
  virtual std::vector<ExactCrossing> crossings(const ExactRay& ray) const = 0;
  // The point of the surface nearest p (p is near the surface).
  virtual RVec nearestSurfacePoint(const RVec& p) const = 0;
  // Whether q lies strictly inside the solid (the plane: the half-space z < 0). Asked only
  // of closed solids and the plane.
  virtual bool inside(const RVec& q) const = 0;
  // Whether the surface as a whole faces out (a mesh: consistently oriented, enclosing a
  // positive volume); the other shapes face out by construction, checked hit by hit.
  virtual bool facesOutAsAWhole() const { return true; }
  // The surface is closed (encloses its solid); the solid is convex; the shape is flat.
  bool closed = true;
  bool convex = true;
  bool flat = false;
};

// The exact geometry of `shape`'s kind, from the numbers that define it.
std::unique_ptr<ExactShape> exactShape(const Shape& shape);

}  // namespace hillray::testing_support
