// The built-in solids: counts, vertices on the unit sphere, faces through their vertices,
// hits along face normals at the face's distance, through vertices and edges, grazing misses.
#include "render/shapes/platonic_solids.hpp"

#include "render/float_error.hpp"

#include <gtest/gtest.h>

#include <ostream>
#include <random>
#include <string>

namespace hillray {
namespace {

struct SolidCase {
  const char* kind;
  std::shared_ptr<const ConvexPolyhedron> (*make)();
  std::size_t vertices;
  std::size_t faces;
};

void PrintTo(const SolidCase& c, std::ostream* out) { *out << c.kind; }

class SolidTest : public ::testing::TestWithParam<SolidCase> {};

// Vertices of `solid` on its face `face`.
std::vector<Point3> faceVertices(const ConvexPolyhedron& solid, const HalfSpace& face) {
  std::vector<Point3> on;
  for (const Point3& v : solid.vertices()) {
    if (std::abs(glm::dot(face.normal, v) - face.offset) <= 1e-14) on.push_back(v);
  }
  return on;
}

TEST_P(SolidTest, HasItsKindCountsAndUnitCircumradius) {
  const SolidCase& c = GetParam();
  const auto solid = c.make();
  EXPECT_EQ(shapeKindName(solid->kind()), c.kind);
  EXPECT_EQ(solid->vertices().size(), c.vertices);
  EXPECT_EQ(solid->faces().size(), c.faces);
  EXPECT_EQ(c.make(), solid);  // one shared instance
  double farthest = 0.0;
  int onSphere = 0;
  for (const Point3& v : solid->vertices()) {
    const double r = glm::length(v);
    EXPECT_LE(r, 1.0 + 1e-15);
    farthest = std::max(farthest, r);
    if (std::abs(r - 1.0) <= 1e-15) ++onSphere;
  }
  EXPECT_NEAR(farthest, 1.0, 1e-15);
  // All vertices are on the sphere, except the diamond's table and culet (8 + 1).
  EXPECT_EQ(onSphere, static_cast<int>(c.vertices) - (std::string(c.kind) == "diamond" ? 9 : 0));
  const Bounds3 bounds = solid->objectBounds();
  EXPECT_GE(bounds.lower.x, -1.0 - 1e-8);
  EXPECT_LE(bounds.upper.x, 1.0 + 1e-8);
}

TEST_P(SolidTest, EveryFaceIsOutwardAndPassesThroughAtLeastThreeVertices) {
  const auto solid = GetParam().make();
  for (const HalfSpace& face : solid->faces()) {
    EXPECT_NEAR(glm::length(face.normal), 1.0, 1e-15);
    EXPECT_GT(face.offset, 0.0);  // the centre is inside, so the normal points away from it
    EXPECT_GE(faceVertices(*solid, face).size(), 3u);
    for (const Point3& v : solid->vertices()) {
      EXPECT_LE(glm::dot(face.normal, v) - face.offset, 1e-15);
    }
  }
}

TEST_P(SolidTest, RaysAgainstFaceNormalsHitAtTheFaceDistance) {
  const auto solid = GetParam().make();
  for (const HalfSpace& face : solid->faces()) {
    // Aimed at the face's centroid from `distance` out along its normal.
    Point3 centroid(0.0);
    const std::vector<Point3> corners = faceVertices(*solid, face);
    for (const Point3& v : corners) centroid += v;
    centroid /= static_cast<double>(corners.size());
    for (const double distance : {3.0, 1e6}) {
      ShapeHit hit;
      ASSERT_TRUE(solid->intersect(Ray{centroid + distance * face.normal, -face.normal}, 0.0,
                                   infinity, hit));
      EXPECT_NEAR(hit.t, distance, 4e-16 * distance);
      EXPECT_NEAR(glm::dot(hit.normal, face.normal), 1.0, 1e-15);
    }
  }
  // For the regular solids, rays along the normal through the centre hit the face at the
  // inradius, the same for every face.
  const std::string kind(GetParam().kind);
  if (kind == "buckyball" || kind == "diamond") return;
  for (const HalfSpace& face : solid->faces()) {
    EXPECT_NEAR(face.offset, solid->faces()[0].offset, 1e-15);
    ShapeHit hit;
    ASSERT_TRUE(solid->intersect(Ray{3.0 * face.normal, -face.normal}, 0.0, infinity, hit));
    EXPECT_NEAR(hit.t, 3.0 - face.offset, 1e-15);
  }
}

TEST(RegularSolidTest, InradiiMatchTheClosedForms) {
  // Inradius / circumradius of the four regular solids (the buckyball and the diamond have
  // faces at more than one distance, checked by their face and vertex tests above).
  const double phi = (1 + std::sqrt(5.0)) / 2;
  const double dodecahedralRatio = phi * phi / std::sqrt(3.0) / std::sqrt(phi * std::sqrt(5.0));
  const std::pair<std::shared_ptr<const ConvexPolyhedron>, double> cases[] = {
      {makeTetrahedron(), 1.0 / 3.0},
      {makeOctahedron(), 1.0 / std::sqrt(3.0)},
      {makeDodecahedron(), dodecahedralRatio},
      {makeIcosahedron(), dodecahedralRatio},
  };
  for (const auto& [solid, expected] : cases) {
    for (const HalfSpace& face : solid->faces()) EXPECT_NEAR(face.offset, expected, 1e-15) << shapeKindName(solid->kind());
  }
}

TEST_P(SolidTest, RaysThroughVerticesAndEdgeMidpointsHitThem) {
  const auto solid = GetParam().make();
  for (const Point3& v : solid->vertices()) {
    ShapeHit hit;
    ASSERT_TRUE(solid->intersect(Ray{4.0 * v, -v}, 0.0, infinity, hit));
    EXPECT_NEAR(hit.t, 3.0, 1e-14);
    EXPECT_NEAR(glm::length(hit.point - v), 0.0, 1e-14);
  }
  // Edge midpoints: pairs of vertices sharing two faces.
  int edges = 0;
  const auto& faces = solid->faces();
  for (std::size_t i = 0; i < faces.size(); ++i) {
    for (std::size_t j = i + 1; j < faces.size(); ++j) {
      std::vector<Point3> shared;
      for (const Point3& v : faceVertices(*solid, faces[i])) {
        if (std::abs(glm::dot(faces[j].normal, v) - faces[j].offset) <= 1e-14) shared.push_back(v);
      }
      if (shared.size() != 2) continue;
      ++edges;
      const Point3 mid = 0.5 * (shared[0] + shared[1]);
      const Vec3 out = glm::normalize(faces[i].normal + faces[j].normal);
      ShapeHit hit;
      ASSERT_TRUE(solid->intersect(Ray{mid + 2.0 * out, -out}, 0.0, infinity, hit));
      EXPECT_NEAR(hit.t, 2.0, 1e-14);
      // Just outside the edge, across it, the ray misses.
      const Vec3 along = glm::normalize(shared[1] - shared[0]);
      const Vec3 across = glm::normalize(glm::cross(along, out));
      EXPECT_FALSE(solid->intersect(Ray{mid + 1e-9 * out + 3.0 * across, -across}, 0.0, infinity,
                                    hit));
      ASSERT_TRUE(solid->intersect(Ray{mid - 1e-9 * out + 3.0 * across, -across}, 0.0, infinity,
                                   hit));
    }
  }
  // Euler: V - E + F = 2.
  EXPECT_EQ(static_cast<int>(solid->vertices().size()) - edges + static_cast<int>(faces.size()), 2);
}

TEST_P(SolidTest, GrazingRaysPastVerticesMiss) {
  const auto solid = GetParam().make();
  for (const Point3& v : solid->vertices()) {
    // The sum of the normals of the faces at v supports the solid at v: the solid lies on
    // the inner side of the plane through v with that normal. Rays in that plane pushed
    // 1e-12 outwards miss; pushed 1e-12 inwards, they hit (near v).
    Vec3 n(0.0);
    for (const HalfSpace& face : solid->faces()) {
      if (std::abs(glm::dot(face.normal, v) - face.offset) <= 1e-14) n += face.normal;
    }
    n = glm::normalize(n);
    const Vec3 tangent =
        glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
    ShapeHit hit;
    EXPECT_FALSE(solid->intersect(Ray{v + 1e-12 * n - 2.0 * tangent, tangent}, 0.0, infinity, hit));
    EXPECT_TRUE(solid->intersect(Ray{v - 1e-12 * n - 2.0 * tangent, tangent}, 0.0, infinity, hit));
  }
}

TEST_P(SolidTest, RaysSpawnedOffTheSurfaceBehave) {
  const auto solid = GetParam().make();
  std::mt19937_64 random(3);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 1000; ++i) {
    const Vec3 from = 3.0 * glm::normalize(Vec3(normal(random), normal(random), normal(random)));
    const Vec3 to = 0.5 * Vec3(normal(random), normal(random), normal(random));
    ShapeHit hit;
    if (!solid->intersect(Ray{from, to - from}, 0.0, infinity, hit)) continue;
    const Vec3 n = glm::normalize(hit.normal);
    Vec3 w(normal(random), normal(random), normal(random));
    if (glm::dot(w, n) < 0.0) w = -w;
    ShapeHit again;
    EXPECT_FALSE(solid->intersect(Ray{offsetRayOrigin(hit.point, hit.pointError, n, w), w}, 0.0,
                                  infinity, again));
    ASSERT_TRUE(solid->intersect(Ray{offsetRayOrigin(hit.point, hit.pointError, n, -w), -w}, 0.0,
                                 infinity, again));
    EXPECT_GT(again.t, 1e-12);
  }
}

TEST_P(SolidTest, ScaledRaysScaleTheHitParameter) {
  const auto solid = GetParam().make();
  const Ray base{{0.31, -0.22, 5}, {-0.01, 0.02, -1}};
  ShapeHit reference;
  ASSERT_TRUE(solid->intersect(base, 0.0, infinity, reference));
  for (const double scale : {1e-4, 1e6}) {
    ShapeHit hit;
    ASSERT_TRUE(solid->intersect(Ray{base.origin, base.direction / scale}, 0.0, infinity, hit));
    EXPECT_NEAR(hit.t, reference.t * scale, 4e-16 * reference.t * scale);
    EXPECT_EQ(hit.normal, reference.normal);
  }
}

INSTANTIATE_TEST_SUITE_P(
    BuiltIn, SolidTest,
    ::testing::Values(SolidCase{"tetrahedron", makeTetrahedron, 4, 4},
                      SolidCase{"octahedron", makeOctahedron, 6, 8},
                      SolidCase{"dodecahedron", makeDodecahedron, 20, 12},
                      SolidCase{"icosahedron", makeIcosahedron, 12, 20},
                      SolidCase{"buckyball", makeBuckyball, 60, 32},
                      SolidCase{"diamond", makeDiamond, 25, 25}),
    [](const auto& info) { return std::string(info.param.kind); });

TEST(BuckyballTest, HasTwelvePentagonsAndTwentyHexagons) {
  const auto solid = makeBuckyball();
  int pentagons = 0, hexagons = 0;
  for (const HalfSpace& face : solid->faces()) {
    const std::size_t n = faceVertices(*solid, face).size();
    pentagons += n == 5;
    hexagons += n == 6;
  }
  EXPECT_EQ(pentagons, 12);
  EXPECT_EQ(hexagons, 20);
}

TEST(DiamondTest, HasATableOnTopAndACuletBelow) {
  const auto solid = makeDiamond();
  int table = 0;
  for (const HalfSpace& face : solid->faces()) {
    if (face.normal == Vec3(0, 0, 1)) {
      ++table;
      EXPECT_EQ(faceVertices(*solid, face).size(), 8u);
    }
  }
  EXPECT_EQ(table, 1);
  ShapeHit hit;
  ASSERT_TRUE(solid->intersect(Ray{{0, 0, -5}, {0, 0, 1}}, 0.0, infinity, hit));
  EXPECT_NEAR(hit.t, 5.0 - 0.89 / std::sqrt(1.0009), 1e-15);
}

}  // namespace
}  // namespace hillray
