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
#include "tests/support/same_bits.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <random>
#include <utility>
#include <string>
#include <vector>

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

// A ray along a line in the seam's plane (spanned by the unit vectors a and b, through the
// origin) through a point within 0.6 of the origin, at any angle, from 5 before that point to 5
// past it; taken through `turn`.
Ray rayAlongTheSeam(const Vec3& a, const Vec3& b, const Transform& turn, std::mt19937_64& random) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const double angle = M_PI * uniform(random);
  const Vec3 along = std::cos(angle) * a + std::sin(angle) * b;
  const Point3 through = 0.6 * uniform(random) * (std::cos(angle) * b - std::sin(angle) * a);
  const Point3 from = turn.applyToPoint(through - 5.0 * along);
  const Point3 to = turn.applyToPoint(through + 5.0 * along);
  return Ray{from, to - from};
}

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
      const Ray ray = rayAlongTheSeam(a, b, turn, random);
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

// Two meshes' seam again, the pair moved 1e10 to 1e12 from the world's origin and turned there
// (the rays near it, as a camera's near the meshes): the inverse transforms round the
// object-space rays by 1e-6 to 1e-4, and their own error bounds (which the triangles are closed
// under) reach past what the margin of the meshes' Embree boxes covers (embree_bvh.hpp): such
// rays are tested against every triangle. No ray slips through the seam or meets nothing,
// alone, and traced 16 to a packet each lane is its lone ray, bit for bit. (These rays run
// through the middle of the meshes' boxes, so this held before too: the next test is the one
// that failed.)
TEST(SharedFacesFarOut, MeshesLetNoRayThroughTheSeamAloneOrInPackets) {
  const auto mesh = boxMesh();
  std::mt19937_64 random(43);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const Vec3 seamNormal(1, 0, 0);
  const Vec3 a = glm::normalize(glm::cross(seamNormal, Vec3(0.1, 1, 0.2)));
  const Vec3 b = glm::cross(seamNormal, a);
  int rays = 0, slipped = 0, missed = 0, packets = 0;
  for (const double distance : {1e10, 1e11, 1e12}) {
    for (int k = 0; k < 4; ++k) {
      Vec3 axis(0.0);
      while (glm::dot(axis, axis) < 0.01) axis = Vec3(uniform(random), uniform(random), uniform(random));
      const Transform turn = Transform::translate(distance * Vec3(1.0, 0.3, -0.2)) *
                             Transform::rotate(180.0 * uniform(random), axis);
      const Scene scene = sceneOf({placed(mesh, turn * Transform::translate({-1, 0, 0})),
                                   placed(mesh, turn * Transform::translate({1, 0, 0}))});
      const SceneIntersector intersector(scene);
      std::vector<Ray> packet;
      for (int i = 0; i < 320; ++i) {
        const Ray ray = rayAlongTheSeam(a, b, turn, random);
        ++rays;
        if (!intersector.occluded(ray, 1.0)) ++slipped;
        SurfaceInteraction hit;
        if (!intersector.intersect(ray, infinity, hit)) ++missed;
        packet.push_back(ray);
        if (packet.size() == 16) {
          std::vector<SurfaceInteraction> single;
          std::uint32_t hitLanes = 0;
          ASSERT_TRUE(testing_support::packetIsEachRaysOwn(intersector, packet, single, hitLanes))
              << "distance " << distance << " turn " << k << " packet " << packets;
          packet.clear();
          ++packets;
        }
      }
    }
  }
  EXPECT_EQ(slipped, 0) << "shadow rays through the seam, of " << rays;
  EXPECT_EQ(missed, 0) << "rays along the seam meeting nothing, of " << rays;
  EXPECT_EQ(packets, rays / 16);
}

// A soup of triangles moved 1e12 from the world's origin, rays from an eye near it aimed just
// outside a triangle's edge or corner (within what the object-space ray's own bound closes):
// the scene's hit is what testing every triangle with the object-space ray gives, and in
// packets of 16 each lane is its lone ray, bit for bit. (Before the rays past the margin were
// tested against every triangle, Embree's runs missed such triangles.)
TEST(SharedFacesFarOut, FarMeshMeetsWhatTestingEveryTriangleMeetsAloneOrInPackets) {
  std::mt19937_64 random(47);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  MeshData soup;
  for (std::uint32_t i = 0; i < 300; ++i) {
    const Vec3 c = 10.0 * Vec3(uniform(random), uniform(random), uniform(random));
    for (int k = 0; k < 3; ++k)
      soup.positions.emplace_back(c + Vec3(uniform(random), uniform(random), uniform(random)));
    soup.triangles.push_back({{3 * i, 3 * i + 1, 3 * i + 2}, {-1, -1, -1}});
  }
  const auto mesh = std::make_shared<const TriangleMesh>(std::move(soup), ShapeKind::mesh);
  int hits = 0, packets = 0;
  for (int k = 0; k < 4; ++k) {
    const Transform where = Transform::translate(1e12 * Vec3(1.0, 0.3, -0.2)) *
                            Transform::rotate(180.0 * uniform(random), Vec3(0.3, 1.0, uniform(random)));
    const Scene scene = sceneOf({placed(mesh, where)});
    const SceneObject& object = scene.objects.front();
    const SceneIntersector intersector(scene);
    for (int p = 0; p < 40; ++p) {
      const Point3 eye = 30.0 * Vec3(uniform(random), uniform(random), uniform(random));
      std::vector<Ray> packet;
      for (int i = 0; i < 16; ++i) {
        const MeshData::Triangle& t = mesh->triangles()[std::size_t(random() % mesh->triangleCount())];
        const Vec3 p0(mesh->positions()[t.vertex[0]]), p1(mesh->positions()[t.vertex[1]]),
            p2(mesh->positions()[t.vertex[2]]);
        const Vec3 corner = i % 2 == 0 ? 0.5 * (p0 + p1) : p0;
        const Vec3 outward = glm::normalize(corner - (p0 + p1 + p2) / 3.0);
        const Point3 aim = corner + outward * (1e-4 * (0.05 + std::abs(uniform(random))));
        packet.push_back(Ray{where.applyToPoint(eye), where.applyToPoint(aim) - where.applyToPoint(eye)});
      }
      std::vector<SurfaceInteraction> single;
      std::uint32_t hitLanes = 0;
      ASSERT_TRUE(testing_support::packetIsEachRaysOwn(intersector, packet, single, hitLanes))
          << "placement " << k << " packet " << p;
      for (std::size_t i = 0; i < packet.size(); ++i) {
        const Ray objectRay = object.worldFromObject.applyInverseToRay(packet[i]);
        double best = infinity;
        for (std::uint32_t t = 0; t < mesh->triangleCount(); ++t) {
          MeshHit h;
          if (mesh->intersectTriangle(t, objectRay, 0.0, best, h)) best = h.hit.t;
        }
        const bool alone = (hitLanes >> i & 1u) != 0;
        ASSERT_EQ(alone, best < infinity) << "placement " << k << " packet " << p << " ray " << i;
        if (!alone) continue;
        ++hits;
        ASSERT_EQ(single[i].t, best) << "placement " << k << " packet " << p << " ray " << i;
      }
      ++packets;
    }
  }
  EXPECT_GT(hits, packets * 4);
}

}  // namespace
}  // namespace hillray::hard_cases
