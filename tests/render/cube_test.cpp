// Cyrus-Beck against the generic cube: every face, edges, corners, parallel rays outside,
// inside and exactly on a face plane, origins inside, the cube behind the ray.
#include "render/shapes/cube.hpp"

#include <gtest/gtest.h>

#include <ostream>
#include <string>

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

}  // namespace
}  // namespace hillray
