#include "render/shapes/convex_polyhedron.hpp"

#include "render/float_error.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace hillray {
namespace {

// Relative slack with which a point computed from three planes counts as lying in a
// half-space, and two such points as one corner. The three-plane solve rounds to a few ulps of
// the point's magnitude times the triple's condition number, so 1e-9 accepts every true corner
// of any polyhedron whose corners are not within a millionth of degenerate; a point it wrongly
// accepts lies within 1e-9 of the solid, and the bounds are widened by as much, so they stay
// conservative either way.
constexpr double vertexTolerance = 1e-9;

// Unit directions whose cosine with a face normal is at most this count as running along the
// face plane when deciding whether the solid is unbounded; it is far above rounding (a few
// ulps) and far below any angle a real face pair makes.
constexpr double directionTolerance = 1e-12;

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

// Unbounded when some direction v has n.v <= 0 for every face: then the solid, if not empty,
// contains a ray. If such directions exist, an extreme one lies on two independent face
// planes, i.e. along the cross product of two non-parallel normals; and if all normals are
// parallel the solid is an infinite slab.
bool unbounded(const std::vector<HalfSpace>& faces) {
  bool anyPair = false;
  for (std::size_t j = 0; j < faces.size(); ++j) {
    for (std::size_t k = j + 1; k < faces.size(); ++k) {
      const Vec3 c = glm::cross(faces[j].normal, faces[k].normal);
      const double length = glm::length(c);
      if (length <= directionTolerance) continue;
      anyPair = true;
      for (const double sign : {1.0, -1.0}) {
        const Vec3 v = (sign / length) * c;
        bool escapes = true;
        for (const HalfSpace& face : faces) {
          if (glm::dot(face.normal, v) > directionTolerance) {
            escapes = false;
            break;
          }
        }
        if (escapes) return true;
      }
    }
  }
  return !anyPair;
}

bool inside(const std::vector<HalfSpace>& faces, const Point3& p) {
  const double size = glm::length(p);
  for (const HalfSpace& face : faces) {
    if (glm::dot(face.normal, p) - face.offset > vertexTolerance * (size + std::abs(face.offset))) {
      return false;
    }
  }
  return true;
}

// The corners: every point where three face planes meet and which lies in all half-spaces.
std::vector<Point3> cornersOf(const std::vector<HalfSpace>& faces) {
  std::vector<Point3> corners;
  const std::size_t n = faces.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec3 ab = glm::cross(faces[i].normal, faces[j].normal);
      for (std::size_t k = j + 1; k < n; ++k) {
        const Vec3& a = faces[i].normal;
        const Vec3& b = faces[j].normal;
        const Vec3& c = faces[k].normal;
        const double det = glm::dot(ab, c);
        if (det == 0.0) continue;  // the three planes share no single point
        // Cramer's rule in the cross-product form: p = (d_a b x c + d_b c x a + d_c a x b) / det.
        const Point3 p = (faces[i].offset * glm::cross(b, c) + faces[j].offset * glm::cross(c, a) +
                          faces[k].offset * ab) /
                         det;
        if (!inside(faces, p)) continue;
        bool known = false;
        for (const Point3& q : corners) {
          if (glm::length(p - q) <= vertexTolerance * (glm::length(p) + glm::length(q))) {
            known = true;
            break;
          }
        }
        if (!known) corners.push_back(p);
      }
    }
  }
  return corners;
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
  if (unbounded(faces_)) {
    throw std::invalid_argument(
        "the faces do not enclose a bounded solid: it extends to infinity in some direction");
  }
  vertices_ = cornersOf(faces_);
  if (vertices_.empty()) {
    throw std::invalid_argument("the faces enclose nothing: no point lies inside all of them");
  }
  // The average of a solid's corners lies strictly inside it; on a face plane, the solid is
  // flat (or a point).
  Point3 centroid(0.0);
  double radius = 0.0;
  for (const Point3& v : vertices_) {
    centroid += v;
    bounds_.include(v);
  }
  centroid /= static_cast<double>(vertices_.size());
  for (const Point3& v : vertices_) radius = std::max(radius, glm::length(v - centroid));
  const double scale = radius + glm::length(centroid);
  for (std::size_t i = 0; i < faces_.size(); ++i) {
    const double depth = faces_[i].offset - glm::dot(faces_[i].normal, centroid);
    if (depth <= vertexTolerance * scale) {
      throw std::invalid_argument("the faces enclose no volume: the solid is flat against " +
                                  faceName(i));
    }
  }
  const Vec3 pad(vertexTolerance * scale);
  bounds_.lower -= pad;
  bounds_.upper += pad;
}

bool ConvexPolyhedron::intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const {
  // Cyrus-Beck, as for the cube: for face plane m.p = offset, numer = offset - m.S and
  // denom = m.c; the ray crosses the plane at t = numer / denom, entering where denom < 0 and
  // leaving where denom > 0. The candidate interval (tIn, tOut) is chopped plane by plane.
  double tIn = -infinity;
  double tOut = infinity;
  std::size_t faceIn = faces_.size();
  std::size_t faceOut = faces_.size();
  for (std::size_t face = 0; face < faces_.size(); ++face) {
    const HalfSpace& plane = faces_[face];
    const double numer = plane.offset - glm::dot(plane.normal, ray.origin);
    const double denom = glm::dot(plane.normal, ray.direction);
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
