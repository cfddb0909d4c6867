#include "render/shapes/convex_polyhedron.hpp"

#include "render/float_error.hpp"
#include "render/shapes/half_space_intersection.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace hillray {
namespace {

std::string faceName(std::size_t index) { return "face " + std::to_string(index + 1); }

std::vector<HalfSpace> normalised(std::vector<HalfSpace> faces) {
  if (faces.size() < 4) {
    throw std::invalid_argument("a polyhedron needs at least 4 faces to enclose a volume, got " +
                                std::to_string(faces.size()));
  }
  for (std::size_t i = 0; i < faces.size(); ++i) {
    HalfSpace& face = faces[i];
    const double length = glm::length(face.normal);
    if (!std::isfinite(length) || !std::isfinite(face.offset)) {
      throw std::invalid_argument(faceName(i) + " has a non-finite normal or offset");
    }
    if (length == 0.0) throw std::invalid_argument(faceName(i) + " has a zero normal");
    face.normal /= length;
    face.offset /= length;
  }
  return faces;
}

}  // namespace

ConvexPolyhedron::ConvexPolyhedron(ShapeKind kind, std::vector<HalfSpace> faces)
    : Shape(kind), faces_(normalised(std::move(faces))) {
  const bool ownKind = kind == ShapeKind::tetrahedron || kind == ShapeKind::octahedron ||
                       kind == ShapeKind::dodecahedron || kind == ShapeKind::icosahedron ||
                       kind == ShapeKind::buckyball || kind == ShapeKind::diamond ||
                       kind == ShapeKind::polyhedron;
  if (!ownKind) {
    throw std::invalid_argument("a convex polyhedron cannot be a " + std::string(shapeKindName(kind)));
  }
  const HalfSpaceIntersection solid = intersectHalfSpaces(faces_);
  switch (solid.outcome) {
    case HalfSpaceIntersection::Outcome::unbounded:
      throw std::invalid_argument(
          "the faces do not enclose a bounded solid: it extends to infinity in some direction");
    case HalfSpaceIntersection::Outcome::empty:
      throw std::invalid_argument("the faces enclose nothing: no point lies inside all of them");
    case HalfSpaceIntersection::Outcome::flat: {
      std::ostringstream message;
      message << "the faces enclose no volume: the solid is flat against " << faceName(solid.flatAgainst)
              << " (at most " << solid.thickness << " thick there, within the rounding of its corners, "
              << solid.thicknessError << ")";
      throw std::invalid_argument(message.str());
    }
    case HalfSpaceIntersection::Outcome::solid: break;
  }
  vertices_ = solid.corners;
  for (const Point3& v : vertices_) bounds_.include(v);
  // The corners are known to within cornerError: widen the box by as much.
  const Vec3 pad = solid.cornerError;
  bounds_.lower -= pad;
  bounds_.upper += pad;
}

bool ConvexPolyhedron::intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const {
  // Cyrus-Beck, as for the cube: for face plane m.p = offset, numer = offset - m.S and
  // denom = m.c; the ray crosses the plane at t = numer / denom, entering where denom < 0 and
  // leaving where denom > 0. The candidate interval (tIn, tOut) is chopped plane by plane.
  //
  // Closed under rounding, as the cube (render/shapes/cube.cpp): a point within the ray's own
  // error bound (Ray::errorAt(t), the rounding of the inverse transform) of a face plane counts
  // as on it, so two solids sharing a face overlap by their bounds and no ray slips between.
  // For a ray without error (a world ray, as the tests give) this is the plain test. As for the
  // cube, the crossing reported is the face plane's own, kept within the closed interval.
  double tIn = -infinity;
  double tOut = infinity;
  std::size_t faceIn = faces_.size();
  std::size_t faceOut = faces_.size();
  for (std::size_t face = 0; face < faces_.size(); ++face) {
    const HalfSpace& plane = faces_[face];
    const Vec3 magnitude = glm::abs(plane.normal);
    const double numer =
        plane.offset - glm::dot(plane.normal, ray.origin) + glm::dot(magnitude, ray.originError);
    const double denom =
        glm::dot(plane.normal, ray.direction) - glm::dot(magnitude, ray.directionError);
    if (denom == 0.0) {
      // Parallel: wholly outside when the origin is (numer < 0); inside or exactly in the
      // plane, this plane does not clip (the solid is closed, so a ray running in a face
      // plane meets it where the other planes let it in).
      if (numer < 0.0) return false;
      continue;
    }
    const double t = numer / denom;
    if (denom > 0.0) {
      if (t < tOut) {
        tOut = t;
        faceOut = face;
      }
    } else if (t > tIn) {
      tIn = t;
      faceIn = face;
    }
    if (tOut < tIn) return false;
  }
  double t;
  std::size_t face;
  if (tIn > tMin && faceIn < faces_.size()) {
    t = tIn;
    face = faceIn;
  } else if (tOut > tMin && faceOut < faces_.size()) {
    t = tOut;
    face = faceOut;
  } else {
    return false;
  }
  {
    const HalfSpace& plane = faces_[face];
    const double denom = glm::dot(plane.normal, ray.direction);
    if (denom != 0.0) {
      const double own = std::clamp((plane.offset - glm::dot(plane.normal, ray.origin)) / denom, tIn, tOut);
      if (own > tMin) t = own;
    }
  }
  if (!(t < tMax)) return false;

  // Put the point on its face plane: one projection along the unit normal. What is left is
  // the rounding of that projection, a few ulps of the terms of m.p - offset; the point may
  // still be off along the plane (t's own rounding) but that keeps it on the surface, which
  // is what spawning a ray needs.
  const HalfSpace& plane = faces_[face];
  Point3 p = ray.at(t);
  p -= (glm::dot(plane.normal, p) - plane.offset) * plane.normal;
  const double residual =
      gamma(6) * (glm::dot(glm::abs(plane.normal), glm::abs(p)) + std::abs(plane.offset));
  hit.t = t;
  hit.point = p;
  hit.pointError = Vec3(residual);
  hit.normal = plane.normal;
  hit.geometricNormal = hit.normal;
  return true;
}

}  // namespace hillray
