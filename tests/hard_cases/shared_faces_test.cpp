// Hard cases, family "shared faces": two solids that share a face, each placed by its own
// transform, the pair turned by a set of rotations (41 degrees about y, as the scene,
// and random ones), rays running in the seam's plane across the shared face. Each solid sees
// the world ray through its own inverse transform, and the two roundings differ; a ray along
// the seam must meet one or both, never slip between (flat faces and triangles are closed under
// the ray's own error bound: Ray::originError). Boxes, convex polyhedra and closed meshes, each
// pair side by side and as the operands of a `union { }` (a Boolean gathers its operands'
// crossings under the same bound, render/csg.cpp).
// Issue 15 defect 2: light through the seam of two boxes turned 41 degrees about y.

#include "tests/hard_cases/hard_case_support.hpp"
#include "render/shapes/cube.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <array>
#include <ostream>
#include <random>
#include <utility>
#include <string>

namespace hillray::hard_cases {
namespace {

struct SeamPair {
  std::string name;
  std::vector<SceneObject> solids;  // before the pair is turned
  Vec3 seamNormal;                  // the shared face's plane, through the origin
};

// A box [-1, 1]^3 whose face towards `side` (+1: +x) is the plane m.(p - side x) = 0 instead.
std::shared_ptr<const Shape> slantedBox(const Vec3& m, double side) {
  std::vector<HalfSpace> faces;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      if (axis == 0 && sign == side) continue;
      faces.push_back(HalfSpace{sign * worldAxis(axis), 1.0});
    }
  }
  const Vec3 outwards = side * m;
  faces.push_back(HalfSpace{outwards, glm::dot(outwards, Point3(side, 0, 0))});
  return std::make_shared<const ConvexPolyhedron>(ShapeKind::polyhedron, std::move(faces));
}

void PrintTo(const SeamPair& pair, std::ostream* out) { *out << pair.name; }

// The cube [-1, 1]^3 as a closed mesh of 12 triangles, wound outwards.
std::shared_ptr<const Shape> boxMesh() {
  MeshData data;
  for (int corner = 0; corner < 8; ++corner) {
    data.positions.emplace_back((corner & 1) ? 1.0f : -1.0f, (corner & 2) ? 1.0f : -1.0f, (corner & 4) ? 1.0f : -1.0f);
  }
  // Each face's corners in order round it; each triangle is turned to face outwards.
  const std::uint32_t faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                     {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  const auto corner = [&](std::uint32_t i) { return Vec3(data.positions[i]); };
  for (const auto& face : faces) {
    for (const std::array<std::uint32_t, 3> triangle : {std::array{face[0], face[1], face[2]}, std::array{face[0], face[2], face[3]}}) {
      MeshData::Triangle t{{triangle[0], triangle[1], triangle[2]}, {-1, -1, -1}};
      const Vec3 normal = glm::cross(corner(t.vertex[1]) - corner(t.vertex[0]), corner(t.vertex[2]) - corner(t.vertex[0]));
      if (glm::dot(normal, corner(t.vertex[0]) + corner(t.vertex[1]) + corner(t.vertex[2])) < 0.0) std::swap(t.vertex[1], t.vertex[2]);
      data.triangles.push_back(t);
    }
  }
  return std::make_shared<const TriangleMesh>(std::move(data), ShapeKind::mesh);
}

std::vector<SeamPair> seamPairs() {
  const auto cube = std::make_shared<const Cube>();
  const Vec3 m = glm::normalize(Vec3(1, 0.3, 0.2));
  std::vector<SeamPair> pairs{
      {"boxes", {placed(cube, Transform::translate({-1, 0, 0})), placed(cube, Transform::translate({1, 0, 0}))}, {1, 0, 0}},
      {"unequalBoxes",
       {placed(cube, Transform::translate({-0.5, 0, 0}) * Transform::scale({0.5, 1, 1})),
        placed(cube, Transform::translate({0.3, 0, 0}) * Transform::scale({0.3, 1, 1}))},
       {1, 0, 0}},
      {"polyhedra",
       {placed(slantedBox(m, 1), Transform::translate({-1, 0, 0})), placed(slantedBox(m, -1), Transform::translate({1, 0, 0}))},
       m},
  };
  const auto mesh = boxMesh();
  pairs.push_back({"meshes", {placed(mesh, Transform::translate({-1, 0, 0})), placed(mesh, Transform::translate({1, 0, 0}))}, {1, 0, 0}});
  pairs.push_back({"unequalMeshes",
                   {placed(mesh, Transform::translate({-0.5, 0, 0}) * Transform::scale({0.5, 1, 1})),
                    placed(mesh, Transform::translate({0.3, 0, 0}) * Transform::scale({0.3, 1, 1}))},
                   {1, 0, 0}});
  pairs.push_back({"boxAndMesh", {placed(cube, Transform::translate({-1, 0, 0})), placed(mesh, Transform::translate({1, 0, 0}))}, {1, 0, 0}});
  // Each pair again as the two operands of a union (before: 377 of these 6400 rays slipped
  // through the boxes' seam and 849 through the unequal boxes', the operands being intersected
  // as plain rays).
  const std::size_t sideBySide = pairs.size();
  for (std::size_t i = 0; i < sideBySide; ++i) {
    SceneObject both;
    both.operation = BooleanOperation::unionOf;
    both.operands = pairs[i].solids;
    pairs.push_back({pairs[i].name + "InAUnion", {both}, pairs[i].seamNormal});
  }
  return pairs;
}

// The object and, for a Boolean, its operands, moved by `turn`.
void turnObject(SceneObject& object, const Transform& turn) {
  if (object.isBoolean()) {
    for (SceneObject& operand : object.operands) turnObject(operand, turn);
  } else {
    object.worldFromObject = turn * object.worldFromObject;
  }
}

class SharedFaces : public ::testing::TestWithParam<SeamPair> {};

TEST_P(SharedFaces, LetNoRayThroughTheSeam) {
  const SeamPair& pair = GetParam();
  std::mt19937_64 random(41);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<Transform> turns{Transform::rotate(41, {0, 1, 0})};
  while (turns.size() < 16) {
    const Vec3 axis(uniform(random), uniform(random), uniform(random));
    if (glm::dot(axis, axis) > 0.01) turns.push_back(Transform::rotate(180.0 * uniform(random), axis));
  }
  // Two unit vectors spanning the seam's plane.
  const Vec3 a = glm::normalize(glm::cross(pair.seamNormal, Vec3(0.1, 1, 0.2)));
  const Vec3 b = glm::cross(pair.seamNormal, a);
  int rays = 0, slipped = 0, missed = 0;
  for (const Transform& turn : turns) {
    std::vector<SceneObject> solids = pair.solids;
    for (SceneObject& solid : solids) turnObject(solid, turn);
    const Scene scene = sceneOf(solids);
    const SceneIntersector intersector(scene);
    for (int i = 0; i < 400; ++i) {
      // A line in the seam's plane through a point within 0.6 of its centre, at any angle.
      const double angle = M_PI * uniform(random);
      const Vec3 along = std::cos(angle) * a + std::sin(angle) * b;
      const Point3 through = 0.6 * uniform(random) * (std::cos(angle) * b - std::sin(angle) * a);
      const Point3 from = turn.applyToPoint(through - 5.0 * along);
      const Point3 to = turn.applyToPoint(through + 5.0 * along);
      const Ray ray{from, to - from};
      ++rays;
      if (!intersector.occluded(ray, 1.0)) ++slipped;
      SurfaceInteraction hit;
      if (!intersector.intersect(ray, infinity, hit)) ++missed;
    }
  }
  EXPECT_EQ(slipped, 0) << "shadow rays through the seam, of " << rays;
  EXPECT_EQ(missed, 0) << "rays along the seam meeting nothing, of " << rays;
}

INSTANTIATE_TEST_SUITE_P(BoxesPolyhedraMeshes, SharedFaces, ::testing::ValuesIn(seamPairs()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace hillray::hard_cases
