// Cyrus-Beck over general half-spaces: the cube as six half-spaces agrees with Cube; parallel
// rays outside, inside and exactly in a face plane; rejected inputs; rays spawned off the
// surface; scaled rays.
#include "render/shapes/convex_polyhedron.hpp"

#include "render/float_error.hpp"
#include "render/shapes/cube.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>

namespace hillray {
namespace {

// The cube as half-spaces with deliberately unnormalised normals.
ConvexPolyhedron halfSpaceCube() {
  return ConvexPolyhedron(ShapeKind::polyhedron, {{{0, 2, 0}, 2},
                                                 {{0, -3, 0}, 3},
                                                 {{0.5, 0, 0}, 0.5},
                                                 {{-1, 0, 0}, 1},
                                                 {{0, 0, 4}, 4},
                                                 {{0, 0, -1}, 1}});
}

std::string messageOf(std::vector<HalfSpace> faces) {
  try {
    ConvexPolyhedron(ShapeKind::polyhedron, std::move(faces));
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(ConvexPolyhedronTest, NormalisesFacesAndFindsTheCorners) {
  const ConvexPolyhedron box = halfSpaceCube();
  EXPECT_EQ(box.kind(), ShapeKind::polyhedron);
  ASSERT_EQ(box.faces().size(), 6u);
  EXPECT_EQ(box.faces()[0].normal, Vec3(0, 1, 0));
  EXPECT_EQ(box.faces()[0].offset, 1.0);
  EXPECT_EQ(box.vertices().size(), 8u);
  const Bounds3 bounds = box.objectBounds();
  EXPECT_NEAR(bounds.lower.x, -1.0, 1e-8);
  EXPECT_LE(bounds.lower.x, -1.0);
  EXPECT_GE(bounds.upper.z, 1.0);
}

TEST(ConvexPolyhedronTest, AgreesWithTheCubeOnRandomRays) {
  const ConvexPolyhedron box = halfSpaceCube();
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> uniform(-3.0, 3.0);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const Ray ray{{uniform(random), uniform(random), uniform(random)},
                  {uniform(random), uniform(random), uniform(random)}};
    ShapeHit expected, actual;
    const bool cubeHit = Cube().intersect(ray, 0.0, infinity, expected);
    ASSERT_EQ(box.intersect(ray, 0.0, infinity, actual), cubeHit) << i;
    if (!cubeHit) continue;
    ++hits;
    EXPECT_NEAR(actual.t, expected.t, 1e-15 * (1 + expected.t));
    EXPECT_EQ(actual.normal, expected.normal);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(actual.point[axis], expected.point[axis], 1e-14);
    }
  }
  EXPECT_GT(hits, 150);
}

TEST(ConvexPolyhedronTest, ParallelRaysOutsideInsideAndInAFacePlane) {
  const ConvexPolyhedron box = halfSpaceCube();
  ShapeHit hit;
  EXPECT_FALSE(box.intersect(Ray{{-5, 1.5, 0}, {1, 0, 0}}, 0.0, infinity, hit));
  ASSERT_TRUE(box.intersect(Ray{{-5, 0.5, -0.5}, {1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_DOUBLE_EQ(hit.t, 4.0);
  EXPECT_EQ(hit.normal, Vec3(-1, 0, 0));
  // In the plane y = 1 of the top face: the closed solid is met at the edge.
  ASSERT_TRUE(box.intersect(Ray{{-5, 1, 0}, {1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_DOUBLE_EQ(hit.t, 4.0);
  EXPECT_EQ(hit.point, Point3(-1, 1, 0));
}

TEST(ConvexPolyhedronTest, OriginInsideBehindAndTMax) {
  const ConvexPolyhedron box = halfSpaceCube();
  ShapeHit hit;
  ASSERT_TRUE(box.intersect(Ray{{0.5, 0, 0}, {1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_DOUBLE_EQ(hit.t, 0.5);
  EXPECT_FALSE(box.intersect(Ray{{0, 0, 5}, {0, 0, 1}}, 0.0, infinity, hit));
  EXPECT_FALSE(box.intersect(Ray{{0, 0, 5}, {0, 0, -1}}, 0.0, 3.5, hit));
}

TEST(ConvexPolyhedronTest, RejectsTooFewFacesZeroNormalsAndBadNumbers) {
  EXPECT_NE(messageOf({{{1, 0, 0}, 1}, {{0, 1, 0}, 1}, {{0, 0, 1}, 1}}).find("at least 4 faces"),
            std::string::npos);
  EXPECT_NE(messageOf({{{1, 0, 0}, 1}, {{0, 1, 0}, 1}, {{0, 0, 0}, 1}, {{-1, -1, -1}, 1}})
                .find("face 3 has a zero normal"),
            std::string::npos);
  EXPECT_NE(messageOf({{{1, 0, 0}, 1}, {{0, 1, 0}, infinity}, {{0, 0, 1}, 1}, {{-1, -1, -1}, 1}})
                .find("face 2 has a non-finite"),
            std::string::npos);
}

TEST(ConvexPolyhedronTest, RejectsUnboundedSolids) {
  // An infinite square prism along z.
  EXPECT_NE(messageOf({{{1, 0, 0}, 1}, {{-1, 0, 0}, 1}, {{0, 1, 0}, 1}, {{0, -1, 0}, 1}})
                .find("bounded"),
            std::string::npos);
  // An infinite pyramid: four planes through a common apex, open downwards.
  EXPECT_NE(messageOf({{{1, 0, 1}, 0}, {{-1, 0, 1}, 0}, {{0, 1, 1}, 0}, {{0, -1, 1}, 0}})
                .find("bounded"),
            std::string::npos);
  // Parallel slabs only.
  EXPECT_NE(messageOf({{{0, 0, 1}, 1}, {{0, 0, -1}, 1}, {{0, 0, 2}, 3}, {{0, 0, -2}, 3}})
                .find("bounded"),
            std::string::npos);
}

TEST(ConvexPolyhedronTest, RejectsEmptyAndFlatSolids) {
  // x <= -1 and x >= 1 cannot both hold.
  EXPECT_NE(messageOf({{{1, 0, 0}, -1}, {{-1, 0, 0}, -1}, {{0, 1, 0}, 1}, {{0, -1, 0}, 1},
                       {{0, 0, 1}, 1}, {{0, 0, -1}, 1}})
                .find("enclose nothing"),
            std::string::npos);
  // x <= 0 and x >= 0: a flat square.
  EXPECT_NE(messageOf({{{1, 0, 0}, 0}, {{-1, 0, 0}, 0}, {{0, 1, 0}, 1}, {{0, -1, 0}, 1},
                       {{0, 0, 1}, 1}, {{0, 0, -1}, 1}})
                .find("no volume"),
            std::string::npos);
}

TEST(ConvexPolyhedronTest, RedundantFacesAreHarmless) {
  std::vector<HalfSpace> faces = halfSpaceCube().faces();
  faces.push_back({{1, 1, 1}, 10});  // far outside the cube: touches nothing
  const ConvexPolyhedron box(ShapeKind::polyhedron, faces);
  EXPECT_EQ(box.vertices().size(), 8u);
  ShapeHit hit;
  ASSERT_TRUE(box.intersect(Ray{{4, 4, 4}, {-1, -1, -1}}, 0.0, infinity, hit));
  EXPECT_DOUBLE_EQ(hit.t, 3.0);
}

TEST(ConvexPolyhedronTest, HitPointLiesOnTheFacePlaneOfAnObliqueFace) {
  // A tetrahedron with the oblique face x + y + z = 1.
  const ConvexPolyhedron corner(
      ShapeKind::polyhedron, {{{-1, 0, 0}, 0}, {{0, -1, 0}, 0}, {{0, 0, -1}, 0}, {{1, 1, 1}, 1}});
  ShapeHit hit;
  const Point3 from(3.1, 2.7, 2.3);
  ASSERT_TRUE(corner.intersect(Ray{from, Point3(0.3, 0.31, 0.33) - from}, 0.0, infinity, hit));
  const HalfSpace& face = corner.faces()[3];
  EXPECT_LE(std::abs(glm::dot(face.normal, hit.point) - face.offset), hit.pointError.x);
  EXPECT_GT(hit.pointError.x, 0.0);
  EXPECT_NEAR(glm::length(hit.normal), 1.0, 1e-15);
}

TEST(ConvexPolyhedronTest, RaysSpawnedOffTheSurfaceDoNotReHitOutwardAndCrossInward) {
  const ConvexPolyhedron corner(
      ShapeKind::polyhedron, {{{-1, 0, 0}, 0}, {{0, -1, 0}, 0}, {{0, 0, -1}, 0}, {{1, 1, 1}, 1}});
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const Ray ray{{2 + uniform(random), 2 + uniform(random), 2 + uniform(random)},
                  {-1 + 0.3 * uniform(random), -1 + 0.3 * uniform(random), -1 + 0.3 * uniform(random)}};
    ShapeHit hit;
    if (!corner.intersect(ray, 0.0, infinity, hit)) continue;
    const Vec3 n = glm::normalize(hit.normal);
    // A random direction on each side of the surface.
    Vec3 w{uniform(random), uniform(random), uniform(random)};
    if (glm::dot(w, n) < 0.0) w = -w;
    ShapeHit again;
    EXPECT_FALSE(corner.intersect(Ray{offsetRayOrigin(hit.point, hit.pointError, n, w), w}, 0.0,
                                  infinity, again))
        << i << " t " << again.t;
    const Vec3 in = -w;
    ASSERT_TRUE(corner.intersect(Ray{offsetRayOrigin(hit.point, hit.pointError, n, in), in}, 0.0,
                                 infinity, again));
    EXPECT_GT(again.t, 1e-12) << i;
  }
}

TEST(ConvexPolyhedronTest, ScaledRaysScaleTheHitParameter) {
  const ConvexPolyhedron box = halfSpaceCube();
  const Ray base{{0.3, -0.2, 5}, {0.01, 0.02, -1}};
  ShapeHit reference;
  ASSERT_TRUE(box.intersect(base, 0.0, infinity, reference));
  for (const double scale : {1e-4, 1e6}) {
    // A world ray in a frame scaled by `scale` reaches object space with direction / scale.
    ShapeHit hit;
    ASSERT_TRUE(box.intersect(Ray{base.origin, base.direction / scale}, 0.0, infinity, hit));
    EXPECT_NEAR(hit.t, reference.t * scale, 4e-16 * reference.t * scale);
    EXPECT_EQ(hit.normal, reference.normal);
  }
}

}  // namespace
}  // namespace hillray

namespace hillray {
namespace {

std::vector<HalfSpace> slab(double halfThickness, double size) {
  return {{{1, 0, 0}, size}, {{-1, 0, 0}, size}, {{0, 1, 0}, size},
          {{0, -1, 0}, size}, {{0, 0, 1}, halfThickness}, {{0, 0, -1}, halfThickness}};
}

// Issue 15 defect 3: a solid 2e-9 thick was refused as enclosing no volume (a tolerance of
// 1e-9 of its size). Flatness is now decided against the corners' own rounding, at any scale.
TEST(ConvexPolyhedronTest, ThinSolidsEncloseAVolumeAtAnyScale) {
  for (const double size : {1.0, 1e-12, 1e12}) {
    for (const double thinness : {1e-9, 1e-12, 1e-14}) {
      const ConvexPolyhedron thin(ShapeKind::polyhedron, slab(thinness * size, size));
      EXPECT_EQ(thin.vertices().size(), 8u) << size << " " << thinness;
      EXPECT_LE(thin.objectBounds().upper.z, thinness * size * (1 + 1e-12));
      ShapeHit hit;
      ASSERT_TRUE(thin.intersect(Ray{{0.3 * size, 0.2 * size, 5 * size}, {0, 0, -1}}, 0.0, infinity, hit));
      EXPECT_LE(std::abs(hit.point.z - thinness * size), hit.pointError.z);
    }
    // Flat within rounding, and the message says where and how thin.
    const std::string flat = messageOf(slab(0.0, size));
    EXPECT_NE(flat.find("no volume: the solid is flat against face 5"), std::string::npos) << flat;
    EXPECT_NE(flat.find("within the rounding of its corners"), std::string::npos) << flat;
  }
}

// A polyhedron of n faces tangent to the unit sphere at n points spread over it (a Fibonacci
// spiral): each corner is where three faces meet, so it has 2n - 4 corners, all just outside
// the sphere.
std::vector<HalfSpace> tangentFaces(int n) {
  std::vector<HalfSpace> faces;
  const double turn = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(1.0 - z * z);
    faces.push_back({{r * std::cos(turn * i), r * std::sin(turn * i), z}, 1.0});
  }
  return faces;
}

// Issue 16 item 2: the corners were found from every triple of faces, each tested against
// every face (2000 faces: over 60 s). Clipping is O(n^2); this test is the correctness half
// (the time is in the commit message and docs/language.md's limits).
TEST(ConvexPolyhedronTest, ManyFacesMakeTheirCorners) {
  for (const int n : {50, 2000}) {
    const ConvexPolyhedron solid(ShapeKind::polyhedron, tangentFaces(n));
    EXPECT_EQ(solid.vertices().size(), std::size_t(2 * n - 4)) << n;
    for (const Point3& v : solid.vertices()) {
      EXPECT_GE(glm::length(v), 1.0 - 1e-12);
      EXPECT_LT(glm::length(v), 1.2);
    }
  }
}

// The platonic solids' corners where four or more faces meet (the octahedron's) come out
// once each, and a face through an existing corner adds none.
TEST(ConvexPolyhedronTest, CornersWhereManyFacesMeetComeOutOnce) {
  std::vector<HalfSpace> octahedron;
  for (int i = 0; i < 8; ++i) octahedron.push_back({{i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0}, 1.0});
  EXPECT_EQ(ConvexPolyhedron(ShapeKind::polyhedron, octahedron).vertices().size(), 6u);
  octahedron.push_back({{1, 1, 0}, 1.0});  // through the corners (1, 0, 0) and (0, 1, 0)
  EXPECT_EQ(ConvexPolyhedron(ShapeKind::polyhedron, octahedron).vertices().size(), 6u);
}

}  // namespace
}  // namespace hillray
