#pragma once
// The solid where half-spaces dot(n, p) <= offset overlap, found by clipping: a box far larger
// than any bounded answer is cut by one plane after the other, its faces kept as loops of
// corners with the face across each edge. Each clip visits the current solid once, so n planes
// cost O(n^2) (the triple loop over planes it replaces was O(n^4) with its inside test).
//
// Exact constructions: a corner is always the meeting point of three of the given planes (or
// the box's), solved from those planes by Cramer's rule, never interpolated along an edge, so it
// carries the error of one three-plane solve however many clips it survived; and each corner
// carries a bound on that error, so which side of a plane it lies on is decided against the
// bound (within it: on the plane), with no tolerance fixed in advance. The solid is then flat
// when every corner lies within its bound of some face plane: a test relative to the corners'
// own rounding, so a solid 1e-9 thick at size 1 or 1e-20 thick at size 1e-11 is a solid.
//
// The one constant: the starting box's half size is 2^40 times the planes' largest distance
// from the origin. A bounded solid's corner lies at most that far out only if three of its
// planes are within about 2^-40 radians of meeting in a line; such a solid is reported as
// unbounded, as it would be to within the rounding of its corners (docs/language.md).

#include "render/shapes/convex_polyhedron.hpp"

#include <vector>

namespace hillray {

struct HalfSpaceIntersection {
  enum class Outcome { solid, empty, flat, unbounded };
  Outcome outcome = Outcome::empty;
  std::vector<Point3> corners;      // each corner of the solid once
  Vec3 cornerError{0.0};            // bound on the error of every corner's coordinates
  std::size_t flatAgainst = 0;      // Outcome::flat: a face (index) the solid lies flat against
  double thickness = 0.0;           //   its thickness there, and
  double thicknessError = 0.0;      //   the corners' rounding it is within
};

// `faces` with unit normals (ConvexPolyhedron normalises them).
HalfSpaceIntersection intersectHalfSpaces(const std::vector<HalfSpace>& faces);

}  // namespace hillray
