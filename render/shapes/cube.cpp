#include "render/shapes/cube.hpp"

#include "render/float_error.hpp"
#include "render/shapes/shape_hit_store.hpp"

#include <algorithm>
#include <cmath>

namespace hillray {
namespace {

// Face i of the cube lies on the plane m_i . p = 1 with outward normal m_i: faces 0..5 are
// top (+y), bottom (-y), right (+x), left (-x), front (+z), back (-z), as in the lecture.
struct FacePlane {
  int axis;     // 0 = x, 1 = y, 2 = z
  double sign;  // +1 or -1: the outward normal is sign * e_axis
};
constexpr FacePlane facePlanes[6] = {{1, +1.0}, {1, -1.0}, {0, +1.0},
                                     {0, -1.0}, {2, +1.0}, {2, -1.0}};

// Where the ray crosses face `face`'s own plane (without the closing bound), kept within the
// closed interval [tIn, tOut] the faces chop, and beyond tMin; `closed` (the closed plane's t)
// where the plane's own crossing is not (a ray parallel to it) or falls at or before tMin.
double plainCrossing(const Ray& ray, int face, double closed, double tIn, double tOut, double tMin) {
  const FacePlane& plane = facePlanes[face];
  const double denom = plane.sign * ray.direction[plane.axis];
  if (denom == 0.0) return closed;
  const double t = std::clamp((1.0 - plane.sign * ray.origin[plane.axis]) / denom, tIn, tOut);
  return t > tMin ? t : closed;
}

// The nearest crossing with tMin < t < tMax, if any: its t and its face.
bool nearestCrossing(const Ray& ray, double tMin, double tMax, double& tHit, int& faceHit) {
  // Candidate interval (tIn, tOut) of the ray inside all six half-spaces, chopped plane by
  // plane. For plane m.p = 1 the lecture's numer = m.(B - S) = 1 - sign*S[axis] and
  // denom = m.c = sign*c[axis]; the ray crosses the plane at t = numer / denom.
  //
  // Closed under rounding: the ray's point at t >= 0 is known to within
  // ray.errorAt(t) = originError + t directionError per coordinate (render/geometry.hpp), and a
  // point that close to a face plane counts as on it. So each half-space is
  // sign*S[axis] + t sign*c[axis] <= 1 + originError[axis] + t directionError[axis], the plane
  // with numer + originError[axis] and denom - directionError[axis]. Two cubes sharing a face,
  // each seeing the world ray through its own inverse transform, then overlap by their bounds,
  // and a ray along the seam meets one or both (docs/robustness.md). For a world ray (no error)
  // this is the plain test. The closing decides which faces the ray meets; the crossing
  // reported is the face plane's own (plainCrossing), within the closed interval, so a hit is
  // not moved along the ray by the bound (a Boolean compares crossings of different operands
  // where their surfaces meet, render/csg.cpp).
  double tIn = -infinity;
  double tOut = infinity;
  int faceIn = -1;
  int faceOut = -1;
  for (int face = 0; face < 6; ++face) {
    const FacePlane& plane = facePlanes[face];
    const double numer = 1.0 - plane.sign * ray.origin[plane.axis] + ray.originError[plane.axis];
    const double denom = plane.sign * ray.direction[plane.axis] - ray.directionError[plane.axis];
    if (denom == 0.0) {
      // Parallel to the plane: wholly outside when the origin is outside (numer < 0).
      // An origin exactly on the plane (numer == 0) grazes the face: no entering or leaving
      // happens through it, so the other planes decide, as for a ray inside.
      if (numer < 0.0) return false;
      continue;
    }
    const double t = numer / denom;
    if (denom > 0.0) {  // passing into the outside half-space: leaving
      if (t < tOut) {
        tOut = t;
        faceOut = face;
      }
    } else {  // passing into the inside half-space: entering
      if (t > tIn) {
        tIn = t;
        faceIn = face;
      }
    }
    if (tOut < tIn) return false;
  }
  // The nearest crossing inside (tMin, tMax): the entry if it is ahead, else the exit.
  double t;
  int face;
  if (tIn > tMin && faceIn >= 0) {
    t = tIn;
    face = faceIn;
  } else if (tOut > tMin && faceOut >= 0) {
    t = tOut;
    face = faceOut;
  } else {
    return false;
  }
  t = plainCrossing(ray, face, t, tIn, tOut, tMin);
  if (!(t < tMax)) return false;
  tHit = t;
  faceHit = face;
  return true;
}

}  // namespace

bool Cube::occludes(const Ray& ray, double tMin, double tMax) const {
  double t;
  int face;
  return nearestCrossing(ray, tMin, tMax, t, face);
}

bool Cube::intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const {
  double t;
  int face;
  if (!nearestCrossing(ray, tMin, tMax, t, face)) return false;

  const FacePlane& plane = facePlanes[face];
  Point3 p = ray.at(t);
  // The hit lies on the face plane exactly; the other coordinates may round a hair past the
  // face's edge, and are clamped back onto the face.
  Vec3 error(0.0);
  Vec3 normal(0.0);
  for (int axis = 0; axis < 3; ++axis) {
    if (axis == plane.axis) {
      p[axis] = plane.sign;
      normal[axis] = plane.sign;
    } else {
      p[axis] = std::clamp(p[axis], -1.0, 1.0);
      // o + t d, with t = numer / denom from two roundings: a few ulps of the coordinate.
      error[axis] = gamma(5) * (std::abs(ray.origin[axis]) + std::abs(t * ray.direction[axis]));
    }
  }
  storeShapeHit(hit, t, p, error, normal, normal);
  return true;
}

}  // namespace hillray
