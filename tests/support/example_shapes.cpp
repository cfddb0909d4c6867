#include "tests/support/example_shapes.hpp"

#include "render/shapes/convex_polyhedron.hpp"
#include "render/shapes/cube.hpp"
#include "render/shapes/extrusion.hpp"
#include "render/shapes/plane.hpp"
#include "render/shapes/platonic_solids.hpp"
#include "render/shapes/sphere.hpp"
#include "render/shapes/square.hpp"
#include "render/shapes/tapered_cylinder.hpp"
#include "render/shapes/tapered_tube.hpp"
#include "render/shapes/teapot.hpp"
#include "render/shapes/torus.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace hillray::testing_support {
namespace {

std::shared_ptr<const Shape> irregularPolyhedron() {
  // The box [-1, 1] x [-0.5, 0.5] x [-0.75, 0.75] with unnormalised normals, its corner near
  // (1, 0.5, 0.75) cut off, and a face that touches nothing.
  std::vector<HalfSpace> faces{{{2, 0, 0}, 2},   {{-1, 0, 0}, 1},     {{0, 3, 0}, 1.5},
                               {{0, -1, 0}, 0.5}, {{0, 0, 1}, 0.75},  {{0, 0, -0.5}, 0.375},
                               {{1, 1, 1}, 1.6},  {{0, 0, 1}, 5.0}};
  return std::make_shared<const ConvexPolyhedron>(ShapeKind::polyhedron, std::move(faces));
}

// The icosahedron's faces split four ways `levels` times, the vertices pushed out to the unit
// sphere; each vertex's normal is its position.
std::shared_ptr<const Shape> icosphere(int levels) {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> points{{-1, phi, 0}, {1, phi, 0},  {-1, -phi, 0}, {1, -phi, 0},
                           {0, -1, phi}, {0, 1, phi},  {0, -1, -phi}, {0, 1, -phi},
                           {phi, 0, -1}, {phi, 0, 1},  {-phi, 0, -1}, {-phi, 0, 1}};
  for (Vec3& p : points) p = glm::normalize(p);
  std::vector<std::array<std::uint32_t, 3>> triangles{
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      points.push_back(glm::normalize(points[a] + points[b]));
      const auto index = static_cast<std::uint32_t>(points.size() - 1);
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<std::array<std::uint32_t, 3>> finer;
    for (const auto& t : triangles) {
      const std::uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]),
                          ca = midpoint(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({t[1], bc, ab});
      finer.push_back({t[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    triangles = std::move(finer);
  }
  MeshData data;
  for (const Vec3& p : points) {
    const glm::vec3 stored(p);
    data.positions.push_back(stored);
    data.normals.push_back(stored);
  }
  for (const auto& t : triangles) {
    MeshData::Triangle triangle;
    for (int corner = 0; corner < 3; ++corner) {
      triangle.vertex[corner] = t[corner];
      triangle.normal[corner] = static_cast<std::int32_t>(t[corner]);
    }
    data.triangles.push_back(triangle);
  }
  return std::make_shared<const TriangleMesh>(std::move(data), ShapeKind::mesh);
}

// An arch of six segments, wound clockwise (the extrusion turns it), with a pointed foot: its
// last waist is a single point, so its last segment is a triangle. Not convex, down to its
// fourth segment, whose corner at (-0.2, 0.95) is reflex.
std::shared_ptr<const Shape> archExtrusion() {
  const std::vector<glm::vec2> points{{0.6f, 0.0f},   {1.0f, 0.0f},   {0.6f, 0.4f},
                                      {1.0f, 0.6f},   {0.3f, 0.7f},   {0.5f, 1.0f},
                                      {0.0f, 0.75f},  {0.0f, 1.1f},   {-0.2f, 0.95f},
                                      {-0.5f, 1.0f},  {-0.6f, 0.4f},  {-1.0f, 0.6f},
                                      {-0.8f, 0.0f},  {-0.8f, 0.0f}};
  return makeExtrusion(points);
}

}  // namespace

std::shared_ptr<const Shape> exampleShape(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::cube: return std::make_shared<const Cube>();
    case ShapeKind::sphere: return std::make_shared<const Sphere>();
    case ShapeKind::taperedCylinder: return std::make_shared<const TaperedCylinder>(0.4);
    case ShapeKind::cylinder:
      return std::make_shared<const TaperedCylinder>(1.0, ShapeKind::cylinder);
    case ShapeKind::cone: return std::make_shared<const TaperedCylinder>(0.0, ShapeKind::cone);
    case ShapeKind::taperedTube: return std::make_shared<const TaperedTube>(0.6, 0.15);
    case ShapeKind::square: return std::make_shared<const Square>();
    case ShapeKind::plane: return std::make_shared<const Plane>();
    case ShapeKind::torus: return std::make_shared<const Torus>();
    case ShapeKind::teapot: return makeTeapot();
    case ShapeKind::tetrahedron: return makeTetrahedron();
    case ShapeKind::octahedron: return makeOctahedron();
    case ShapeKind::dodecahedron: return makeDodecahedron();
    case ShapeKind::icosahedron: return makeIcosahedron();
    case ShapeKind::buckyball: return makeBuckyball();
    case ShapeKind::diamond: return makeDiamond();
    case ShapeKind::polyhedron: return irregularPolyhedron();
    case ShapeKind::mesh: return icosphere(2);
    case ShapeKind::extrude: return archExtrusion();
  }
  return nullptr;
}

}  // namespace hillray::testing_support
