#pragma once
// The shape family: one small interface, one file per generic shape (pbrt-v4's spirit), and
// the closed list of what a shape can be (ShapeKind). A shape lives in its own object space;
// SceneObject (render/scene.hpp) places it in the world.
//
// Code that treats kinds differently (the POV-Ray export, the contract test) switches on
// ShapeKind with no `default:`; the build makes a forgotten member an error (-Werror=switch),
// so a new kind is added where the compiler says (docs/architecture.md, "Adding a shape").

#include "render/geometry.hpp"

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace hillray {

// What a shape is, for export, statistics and Booleans. Each kind is made by one class, so code
// that needs the class's data may static_cast after switching on the kind; the classes that
// make several kinds check in their constructors that they are given one of theirs.
enum class ShapeKind : std::uint8_t {
  cube,             // Cube (also what `box` places)
  sphere,           // Sphere
  taperedCylinder,  // TaperedCylinder, any small radius s
  cylinder,         // TaperedCylinder, s = 1
  cone,             // TaperedCylinder, s = 0
  taperedTube,      // TaperedTube
  square,           // Square
  plane,            // Plane
  torus,            // Torus
  teapot,           // TriangleMesh (render/shapes/teapot.hpp)
  tetrahedron,      // ConvexPolyhedron (render/shapes/platonic_solids.hpp), as the next five
  octahedron,
  dodecahedron,
  icosahedron,
  buckyball,
  diamond,
  polyhedron,       // ConvexPolyhedron from `polyhedron { face ... }`
  mesh,             // TriangleMesh read from a mesh file
  extrude,          // TriangleMesh of an extruded quad-strip (render/shapes/extrusion.hpp)
};

// The word that makes the shape in the SDL ("cube", "taperedCylinder"; "polyhedron", "mesh"
// and "extrude" for the statements): its name in `check`, `check --json`, statistics and export comments.
// Empty for a value that is no member.
constexpr std::string_view shapeKindName(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::cube: return "cube";
    case ShapeKind::sphere: return "sphere";
    case ShapeKind::taperedCylinder: return "taperedCylinder";
    case ShapeKind::cylinder: return "cylinder";
    case ShapeKind::cone: return "cone";
    case ShapeKind::taperedTube: return "taperedTube";
    case ShapeKind::square: return "square";
    case ShapeKind::plane: return "plane";
    case ShapeKind::torus: return "torus";
    case ShapeKind::teapot: return "teapot";
    case ShapeKind::tetrahedron: return "tetrahedron";
    case ShapeKind::octahedron: return "octahedron";
    case ShapeKind::dodecahedron: return "dodecahedron";
    case ShapeKind::icosahedron: return "icosahedron";
    case ShapeKind::buckyball: return "buckyball";
    case ShapeKind::diamond: return "diamond";
    case ShapeKind::polyhedron: return "polyhedron";
    case ShapeKind::mesh: return "mesh";
    case ShapeKind::extrude: return "extrude";
  }
  return {};
}

namespace detail {
// The members are 0, 1, 2, ... : counted by the names the switch above gives them, so the
// count follows the enum without being written down.
constexpr int countShapeKinds() {
  int count = 0;
  while (count < 256 && !shapeKindName(static_cast<ShapeKind>(count)).empty()) ++count;
  return count;
}
constexpr bool noShapeKindsBeyond(int count) {
  for (int value = count; value < 256; ++value) {
    if (!shapeKindName(static_cast<ShapeKind>(value)).empty()) return false;
  }
  return true;
}
}  // namespace detail

inline constexpr int shapeKindCount = detail::countShapeKinds();
static_assert(detail::noShapeKindsBeyond(shapeKindCount),
              "ShapeKind members must be numbered 0, 1, 2, ... without gaps");

// Every kind, in the enum's order.
inline constexpr std::array<ShapeKind, shapeKindCount> allShapeKinds = [] {
  std::array<ShapeKind, shapeKindCount> kinds{};
  for (int i = 0; i < shapeKindCount; ++i) kinds[i] = static_cast<ShapeKind>(i);
  return kinds;
}();

// What a shape is the surface of, which is how it takes part in a Boolean (render/csg.hpp).
enum class SolidKind : std::uint8_t {
  solid,      // bounded and closed: the surface of the solid it encloses
  halfSpace,  // the plane: the half-space z <= 0 of its object space, as POV-Ray's plane
  patch,      // the square: a zero-thickness patch, containing nothing
};

constexpr SolidKind solidKindOf(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::plane: return SolidKind::halfSpace;
    case ShapeKind::square: return SolidKind::patch;
    case ShapeKind::cube:
    case ShapeKind::sphere:
    case ShapeKind::taperedCylinder:
    case ShapeKind::cylinder:
    case ShapeKind::cone:
    case ShapeKind::taperedTube:
    case ShapeKind::torus:
    case ShapeKind::teapot:
    case ShapeKind::tetrahedron:
    case ShapeKind::octahedron:
    case ShapeKind::dodecahedron:
    case ShapeKind::icosahedron:
    case ShapeKind::buckyball:
    case ShapeKind::diamond:
    case ShapeKind::polyhedron:
    case ShapeKind::mesh:  // a mesh file's surface is taken as closed (csg.hpp's winding count)
    case ShapeKind::extrude:  // closed by construction (extrusion.hpp)
      return SolidKind::solid;
  }
  return SolidKind::solid;
}

// Whether a shape of this kind is a TriangleMesh (render/shapes/triangle_mesh.hpp): the kinds
// whose surface is a list of triangles traced through Embree, whatever made them.
constexpr bool isTriangleMesh(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::teapot:
    case ShapeKind::mesh:
    case ShapeKind::extrude:
      return true;
    case ShapeKind::cube:
    case ShapeKind::sphere:
    case ShapeKind::taperedCylinder:
    case ShapeKind::cylinder:
    case ShapeKind::cone:
    case ShapeKind::taperedTube:
    case ShapeKind::square:
    case ShapeKind::plane:
    case ShapeKind::torus:
    case ShapeKind::tetrahedron:
    case ShapeKind::octahedron:
    case ShapeKind::dodecahedron:
    case ShapeKind::icosahedron:
    case ShapeKind::buckyball:
    case ShapeKind::diamond:
    case ShapeKind::polyhedron:
      return false;
  }
  return false;
}

// The nearest intersection of an object-space ray with a shape.
struct ShapeHit {
  double t = infinity;  // ray parameter (shared with the world ray)
  Point3 point{0.0};    // object-space hit point, projected onto the surface where exact
  Vec3 pointError{0.0}; // absolute bound on the error of each coordinate of `point`
  Vec3 normal{0.0};     // object-space outward (shading) normal, not necessarily unit length
  // The outward normal of the surface actually hit, not necessarily unit length: equal to
  // `normal` for every shape but a smooth triangle mesh, whose `normal` is interpolated.
  // Every shape sets it next to `normal`; rays are spawned along it (render/intersection.hpp)
  // and Booleans tell entering from leaving by its sign against the ray (render/csg.hpp).
  Vec3 geometricNormal{0.0};
};

class Shape {
 public:
  virtual ~Shape() = default;

  ShapeKind kind() const { return kind_; }

  // The nearest hit with tMin < t < tMax, if any. `ray` is in object space; its direction
  // need not be unit length.
  virtual bool intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const = 0;

  // Whether there is any hit with tMin < t < tMax (a shadow feeler's question). Shapes that
  // can answer it faster than the nearest hit (a mesh: any triangle will do) override it.
  virtual bool occludes(const Ray& ray, double tMin, double tMax) const {
    ShapeHit hit;
    return intersect(ray, tMin, tMax, hit);
  }

  // The hits a Boolean gathers along a ray (render/csg.hpp): those that intersect(ray, t,
  // infinity, ...) gives when asked again and again, t being tMin first and then each hit's t,
  // until it finds none; at most hits.size() of them, written to hits in that order, bit for
  // bit what those calls give on one ShapeHit that starts as hits[0], and their number
  // returned. Fewer than hits.size() means there are no more; a full span may have more
  // beyond the last one's t. Shapes that find all their crossings in one solve (a tapered
  // tube: its walls' roots and annuli) override it.
  virtual std::size_t hitsInOrder(const Ray& ray, double tMin, std::span<ShapeHit> hits) const {
    std::size_t count = 0;
    while (count < hits.size()) {
      // The same ShapeHit the calls would reuse: each starts as the one before.
      if (count > 0) hits[count] = hits[count - 1];
      if (!intersect(ray, tMin, infinity, hits[count])) break;
      tMin = hits[count].t;
      ++count;
    }
    return count;
  }

  // The nearest hits of a packet of object-space rays (neighbouring camera rays), those of
  // `lanes` (bit i: rays[i], i < 32; tMax[i] its limit): hits[i] and bit i of the answer are,
  // bit for bit, what intersect(rays[i], tMin, tMax[i], hits[i]) gives and returns; the other
  // entries of `hits` may be changed. Shapes that trace a packet faster than ray by ray (a
  // mesh: Embree's packets) override it.
  virtual std::uint32_t intersectPacket(std::span<const Ray> rays, double tMin,
                                        std::span<const double> tMax, std::uint32_t lanes,
                                        std::span<ShapeHit> hits) const {
    std::uint32_t found = 0;
    for (std::uint32_t left = lanes; left != 0; left &= left - 1) {
      const int i = std::countr_zero(left);
      if (intersect(rays[std::size_t(i)], tMin, tMax[std::size_t(i)], hits[std::size_t(i)])) found |= 1u << i;
    }
    return found;
  }

  // The any-hit form for a packet of object-space rays (shadow feelers of neighbouring hits
  // towards one light), those of `lanes`: bit i of the answer is occludes(rays[i], tMin,
  // tMax[i]). Shapes that answer a packet faster than ray by ray (a mesh: Embree's packets)
  // override it.
  virtual std::uint32_t occludesPacket(std::span<const Ray> rays, double tMin,
                                       std::span<const double> tMax, std::uint32_t lanes) const {
    std::uint32_t blocked = 0;
    for (std::uint32_t left = lanes; left != 0; left &= left - 1) {
      const int i = std::countr_zero(left);
      if (occludes(rays[std::size_t(i)], tMin, tMax[std::size_t(i)])) blocked |= 1u << i;
    }
    return blocked;
  }

  virtual Bounds3 objectBounds() const = 0;

 protected:
  explicit Shape(ShapeKind kind) : kind_(kind) {}

 private:
  ShapeKind kind_;
};

inline SolidKind solidKindOf(const Shape& shape) { return solidKindOf(shape.kind()); }

// The object-space box of the shape as a solid: the half-space's box for a plane, empty for a
// square, the shape's bounds otherwise.
inline Bounds3 solidObjectBounds(const Shape& shape) {
  switch (solidKindOf(shape)) {
    case SolidKind::halfSpace: return Bounds3{Point3(-infinity), Point3(infinity, infinity, 0.0)};
    case SolidKind::patch: return Bounds3{};
    case SolidKind::solid: break;
  }
  return shape.objectBounds();
}

}  // namespace hillray
