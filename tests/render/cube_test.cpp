// Cyrus-Beck against the generic cube: every face, edges, corners, parallel rays outside,
// inside and exactly on a face plane, origins inside, the cube behind the ray.
#include "render/shapes/cube.hpp"

#include "tests/support/same_bits.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <random>
#include <string>
#include <vector>

namespace hillray {
namespace {

struct FaceCase {
  const char* face;
  Point3 origin;
  Vec3 direction;
  Vec3 expectedNormal;
};

void PrintTo(const FaceCase& c, std::ostream* out) { *out << c.face; }

class CubeFaceTest : public ::testing::TestWithParam<FaceCase> {};

TEST_P(CubeFaceTest, HitsEachFaceAtDistanceFourWithItsNormal) {
  const FaceCase& c = GetParam();
  ShapeHit hit;
  ASSERT_TRUE(Cube().intersect(Ray{c.origin, c.direction}, 0.0, infinity, hit));
  EXPECT_DOUBLE_EQ(hit.t, 4.0);
  EXPECT_EQ(hit.normal, c.expectedNormal);
  EXPECT_EQ(hit.point, c.expectedNormal);  // the centre of that face, exactly
}

INSTANTIATE_TEST_SUITE_P(
    AllSixFaces, CubeFaceTest,
    ::testing::Values(FaceCase{"top", {0, 5, 0}, {0, -1, 0}, {0, 1, 0}},
                      FaceCase{"bottom", {0, -5, 0}, {0, 1, 0}, {0, -1, 0}},
                      FaceCase{"right", {5, 0, 0}, {-1, 0, 0}, {1, 0, 0}},
                      FaceCase{"left", {-5, 0, 0}, {1, 0, 0}, {-1, 0, 0}},
                      FaceCase{"front", {0, 0, 5}, {0, 0, -1}, {0, 0, 1}},
                      FaceCase{"back", {0, 0, -5}, {0, 0, 1}, {0, 0, -1}}),
    [](const auto& info) { return std::string(info.param.face); });

TEST(CubeTest, LongerDirectionKeepsRayParameter) {
  ShapeHit hit;
  ASSERT_TRUE(Cube().intersect(Ray{{0, 0, 5}, {0, 0, -2}}, 0.0, infinity, hit));
  EXPECT_DOUBLE_EQ(hit.t, 2.0);
}

TEST(CubeTest, RayThroughAnEdgeHitsTheEdge) {
  // Diagonal in the xy plane aimed at the edge x = 1, y = 1.
  ShapeHit hit;
  ASSERT_TRUE(Cube().intersect(Ray{{3, 3, 0.25}, {-1, -1, 0}}, 0.0, infinity, hit));
  EXPECT_DOUBLE_EQ(hit.t, 2.0);
  EXPECT_DOUBLE_EQ(hit.point.x, 1.0);
  EXPECT_DOUBLE_EQ(hit.point.y, 1.0);
  EXPECT_DOUBLE_EQ(hit.point.z, 0.25);
}

TEST(CubeTest, RayThroughACornerHitsTheCorner) {
  ShapeHit hit;
  ASSERT_TRUE(Cube().intersect(Ray{{4, 4, 4}, {-1, -1, -1}}, 0.0, infinity, hit));
  EXPECT_DOUBLE_EQ(hit.t, 3.0);
  EXPECT_EQ(hit.point, Point3(1.0));
}

TEST(CubeTest, RayGrazingPastAnEdgeMissesAndOneThroughItHits) {
  // Across the edge x = 1, y = 1 at right angles to the diagonal: by 1e-7 outside it misses,
  // through the edge itself it touches it.
  ShapeHit hit;
  EXPECT_FALSE(Cube().intersect(Ray{{4 + 1e-7, -2 + 1e-7, 0}, {-1, 1, 0}}, 0.0, infinity, hit));
  ASSERT_TRUE(Cube().intersect(Ray{{4, -2, 0}, {-1, 1, 0}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.point, Point3(1, 1, 0));
}

TEST(CubeTest, ParallelRayOutsideAFacePlaneMisses) {
  ShapeHit hit;
  EXPECT_FALSE(Cube().intersect(Ray{{-5, 1.5, 0}, {1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_FALSE(Cube().intersect(Ray{{-5, 0, -1.0000001}, {1, 0, 0}}, 0.0, infinity, hit));
}

TEST(CubeTest, ParallelRayBetweenFacePlanesHitsTheFaceAhead) {
  ShapeHit hit;
  ASSERT_TRUE(Cube().intersect(Ray{{-5, 0.5, -0.5}, {1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_DOUBLE_EQ(hit.t, 4.0);
  EXPECT_EQ(hit.normal, Vec3(-1, 0, 0));
}

TEST(CubeTest, ParallelRayExactlyOnAFacePlaneHitsTheClosedCubeAtItsEdge) {
  // The ray runs in the plane y = 1 of the top face: the cube is closed, so the ray meets it
  // where it enters through the left face, at the edge x = -1, y = 1.
  ShapeHit hit;
  ASSERT_TRUE(Cube().intersect(Ray{{-5, 1, 0}, {1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_DOUBLE_EQ(hit.t, 4.0);
  EXPECT_EQ(hit.point, Point3(-1, 1, 0));
}

TEST(CubeTest, OriginInsideHitsTheExitFace) {
  ShapeHit hit;
  ASSERT_TRUE(Cube().intersect(Ray{{0.5, 0, 0}, {1, 0, 0}}, 0.0, infinity, hit));
  EXPECT_DOUBLE_EQ(hit.t, 0.5);
  EXPECT_EQ(hit.normal, Vec3(1, 0, 0));
}

TEST(CubeTest, CubeBehindTheRayMisses) {
  ShapeHit hit;
  EXPECT_FALSE(Cube().intersect(Ray{{0, 0, 5}, {0, 0, 1}}, 0.0, infinity, hit));
}

TEST(CubeTest, HitBeyondTMaxIsIgnored) {
  ShapeHit hit;
  EXPECT_FALSE(Cube().intersect(Ray{{0, 0, 5}, {0, 0, -1}}, 0.0, 3.5, hit));
  EXPECT_TRUE(Cube().intersect(Ray{{0, 0, 5}, {0, 0, -1}}, 0.0, 4.5, hit));
}

TEST(CubeTest, HitPointLiesExactlyOnTheFacePlaneForObliqueRays) {
  ShapeHit hit;
  ASSERT_TRUE(Cube().intersect(Ray{{0.1, 0.2, 7.3}, {0.013, -0.021, -0.9}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.point.z, 1.0);
  EXPECT_GT(hit.pointError.x, 0.0);
  EXPECT_EQ(hit.pointError.z, 0.0);
}


// The hits a Boolean gathers from one chopping (Cube::hitsInOrder) against asking intersect
// again from each hit (Shape::hitsInOrder, the base class's loop): the same hits, bit for bit,
// for random rays from afar and from inside, through edges and corners, parallel to faces (in
// their planes too), with and without the ray's own error bound (the closed faces), from
// random tMin, in spans of one, two and three.
TEST(CubeTest, HitsInOrderAreThoseOfRepeatedIntersectBitForBit) {
  using testing_support::sameBits;
  const Cube cube;
  std::mt19937_64 random(23);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 6);
  const auto snap = [&](double v) { return unit(random) < 0.0 ? std::copysign(1.0, v) : v; };
  int compared = 0, two = 0;
  for (int i = 0; i < 120000; ++i) {
    Ray ray;
    const Vec3 from = glm::normalize(Vec3(unit(random), unit(random), unit(random)));
    Point3 towards(unit(random) * 1.1, unit(random) * 1.1, unit(random) * 1.1);
    switch (pick(random)) {
      case 0: ray = Ray{towards + 6.0 * from, -from}; break;
      case 1: ray = Ray{towards, from}; break;  // from inside or near
      case 2:  // through an edge or a corner: coordinates snapped onto the faces
        towards = Point3(snap(towards.x), snap(towards.y), towards.z);
        if (i % 2) towards.z = snap(towards.z);
        ray = Ray{towards + 5.0 * from, -from};
        break;
      case 3: {  // parallel to a face plane, in it on some
        Vec3 d = -from;
        d[i % 3] = 0.0;
        if (d == Vec3(0.0)) d[(i + 1) % 3] = 1.0;
        Point3 o = towards - 4.0 * d;
        if (i % 2) o[i % 3] = (i % 4 == 1) ? 1.0 : -1.0;
        ray = Ray{o, d};
        break;
      }
      case 4: ray = Ray{towards + 3.0 * from, -from * 1e-3}; break;  // short direction
      case 5: ray = Ray{Point3(0.0), Vec3(0.0)}; break;  // no direction at all
      default: ray = Ray{towards + 2.0 * from, -from + Vec3(0, 0, unit(random) * 1e-9)}; break;
    }
    if (i % 2 == 0) {
      // The error bound of a ray taken into object space: the faces are closed under it.
      ray.originError = Vec3(std::abs(unit(random)), std::abs(unit(random)), std::abs(unit(random))) * 1e-9;
      ray.directionError = Vec3(std::abs(unit(random)), std::abs(unit(random)), std::abs(unit(random))) * 1e-12;
    }
    const double tMin = (i % 3 == 0) ? unit(random) * 3.0 : 0.0;
    const std::size_t size = std::size_t(1 + i % 3);
    std::vector<ShapeHit> fast(size), slow(size);
    const std::size_t nFast = cube.hitsInOrder(ray, tMin, fast);
    const std::size_t nSlow = cube.Shape::hitsInOrder(ray, tMin, slow);
    ASSERT_EQ(nFast, nSlow) << "ray " << i;
    for (std::size_t j = 0; j < nFast; ++j) ASSERT_TRUE(sameBits(fast[j], slow[j])) << "ray " << i << " hit " << j;
    ++compared;
    if (nFast == 2) ++two;
  }
  EXPECT_EQ(compared, 120000);
  EXPECT_GT(two, 20000);  // many rays enter and leave
}

}  // namespace
}  // namespace hillray
