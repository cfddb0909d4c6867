#pragma once
// The shape family: one small interface, one file per generic shape (pbrt-v4's spirit).
// A shape lives in its own object space; SceneObject (render/scene.hpp) places it in the world.

#include "render/geometry.hpp"

#include <string_view>

namespace hillray {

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

  // The keyword that makes this shape in the SDL, e.g. "cube"; used in statistics and export.
  virtual std::string_view kind() const = 0;

  // The nearest hit with tMin < t < tMax, if any. `ray` is in object space; its direction
  // need not be unit length.
  virtual bool intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const = 0;

  // Whether there is any hit with tMin < t < tMax (a shadow feeler's question). Shapes that
  // can answer it faster than the nearest hit (a mesh: any triangle will do) override it.
  virtual bool occludes(const Ray& ray, double tMin, double tMax) const {
    ShapeHit hit;
    return intersect(ray, tMin, tMax, hit);
  }

  virtual Bounds3 objectBounds() const = 0;
};

}  // namespace hillray
