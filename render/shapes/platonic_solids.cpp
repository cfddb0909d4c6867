#include "render/shapes/platonic_solids.hpp"

#include <cmath>
#include <vector>

namespace hillray {
namespace {

// Distance (on the unit-circumradius solid) within which a vertex counts as lying on a
// candidate face plane. The vertices are exact to a few ulps, while every vertex not on a
// face plane is at least 0.01 from it in all six solids: any value between works; this one is
// far from both.
constexpr double coplanarTolerance = 1e-9;

const double phi = (1.0 + std::sqrt(5.0)) / 2.0;

// (a, b, c), (b, c, a), (c, a, b) with every sign combination of the non-zero entries.
void addEvenPermutations(std::vector<Point3>& vertices, double a, double b, double c) {
  const double values[3] = {a, b, c};
  for (int shift = 0; shift < 3; ++shift) {
    for (int signs = 0; signs < 8; ++signs) {
      Point3 v;
      bool duplicate = false;
      for (int axis = 0; axis < 3; ++axis) {
        const double value = values[(axis + shift) % 3];
        const bool negative = (signs >> axis) & 1;
        if (value == 0.0 && negative) duplicate = true;  // -0 is +0: counted once
        v[axis] = negative ? -value : value;
      }
      if (!duplicate) vertices.push_back(v);
    }
  }
}

// The facets of the convex hull of `vertices` (which surround the origin), as outward unit
// half-spaces: planes through three vertices with every other vertex on the inner side,
// coplanar duplicates removed.
std::vector<HalfSpace> hullFaces(const std::vector<Point3>& vertices) {
  std::vector<HalfSpace> faces;
  const std::size_t n = vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        Vec3 normal = glm::cross(vertices[j] - vertices[i], vertices[k] - vertices[i]);
        const double length = glm::length(normal);
        if (length <= coplanarTolerance) continue;  // collinear
        normal /= length;
        double offset = glm::dot(normal, vertices[i]);
        if (offset < 0.0) {  // the origin is inside: the outward normal points away from it
          normal = -normal;
          offset = -offset;
        }
        bool facet = true;
        double sum = 0.0;
        int onPlane = 0;
        for (const Point3& v : vertices) {
          const double distance = glm::dot(normal, v) - offset;
          if (distance > coplanarTolerance) {
            facet = false;
            break;
          }
          if (distance >= -coplanarTolerance) {
            sum += glm::dot(normal, v);
            ++onPlane;
          }
        }
        if (!facet) continue;
        offset = sum / onPlane;  // the mean over the face's vertices
        bool known = false;
        for (const HalfSpace& face : faces) {
          if (glm::length(face.normal - normal) <= coplanarTolerance) known = true;
        }
        if (!known) faces.push_back({normal, offset});
      }
    }
  }
  return faces;
}

// Scales the vertices so that the farthest lies on the unit sphere. The farthest are
// normalised one by one (so each is at distance 1 to within an ulp); the others share their
// scale factor.
std::shared_ptr<const ConvexPolyhedron> build(ShapeKind kind, std::vector<Point3> vertices) {
  double radius = 0.0;
  for (const Point3& v : vertices) radius = std::max(radius, glm::length(v));
  for (Point3& v : vertices) {
    const double length = glm::length(v);
    v = length >= radius * (1.0 - coplanarTolerance) ? v / length : v / radius;
  }
  return std::make_shared<const ConvexPolyhedron>(kind, hullFaces(vertices));
}

}  // namespace

std::shared_ptr<const ConvexPolyhedron> makeTetrahedron() {
  static const auto solid =
      build(ShapeKind::tetrahedron, {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}});
  return solid;
}

std::shared_ptr<const ConvexPolyhedron> makeOctahedron() {
  static const auto solid = [] {
    std::vector<Point3> vertices;
    addEvenPermutations(vertices, 1.0, 0.0, 0.0);
    return build(ShapeKind::octahedron, vertices);
  }();
  return solid;
}

std::shared_ptr<const ConvexPolyhedron> makeDodecahedron() {
  static const auto solid = [] {
    std::vector<Point3> vertices;
    for (int signs = 0; signs < 8; ++signs) {
      vertices.push_back({signs & 1 ? -1.0 : 1.0, signs & 2 ? -1.0 : 1.0, signs & 4 ? -1.0 : 1.0});
    }
    addEvenPermutations(vertices, 0.0, phi - 1.0, phi);  // 1/phi = phi - 1, exactly here
    return build(ShapeKind::dodecahedron, vertices);
  }();
  return solid;
}

std::shared_ptr<const ConvexPolyhedron> makeIcosahedron() {
  static const auto solid = [] {
    std::vector<Point3> vertices;
    addEvenPermutations(vertices, 0.0, 1.0, phi);
    return build(ShapeKind::icosahedron, vertices);
  }();
  return solid;
}

std::shared_ptr<const ConvexPolyhedron> makeBuckyball() {
  static const auto solid = [] {
    std::vector<Point3> vertices;
    addEvenPermutations(vertices, 0.0, 1.0, 3.0 * phi);
    addEvenPermutations(vertices, 1.0, 2.0 + phi, 2.0 * phi);
    addEvenPermutations(vertices, phi, 2.0, 2.0 * phi + 1.0);
    return build(ShapeKind::buckyball, vertices);
  }();
  return solid;
}

std::shared_ptr<const ConvexPolyhedron> makeDiamond() {
  static const auto solid = [] {
    constexpr double tableRadius = 0.57;
    constexpr double tableHeight = 0.35;
    constexpr double girdleHalfThickness = 0.03;
    constexpr double culetDepth = -0.89;
    const double h = std::sqrt(0.5);
    const double cosines[8] = {1, h, 0, -h, -1, -h, 0, h};
    const double sines[8] = {0, h, 1, h, 0, -h, -1, -h};
    std::vector<Point3> vertices;
    for (int k = 0; k < 8; ++k) {
      vertices.push_back({tableRadius * cosines[k], tableRadius * sines[k], tableHeight});
      vertices.push_back({cosines[k], sines[k], girdleHalfThickness});
      vertices.push_back({cosines[k], sines[k], -girdleHalfThickness});
    }
    vertices.push_back({0.0, 0.0, culetDepth});
    return build(ShapeKind::diamond, vertices);
  }();
  return solid;
}

}  // namespace hillray
