// The Newell teapot at GLUT's size and place.

#include "render/shapes/teapot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <tuple>

namespace hillray {
namespace {

TEST(Teapot, DataSetIsSymmetricAsNewellsTeapotIs) {
  // A transcription check: the spout, the handle and everything else are symmetric about the
  // y = 0 plane of the data; rim, body, lid and bottom also about x = 0.
  std::set<std::tuple<double, double, double>> all;
  for (const auto& p : teapot_data::points) all.emplace(p[0], p[1], p[2]);
  EXPECT_EQ(all.size(), 294u);  // the data set repeats 12 points (patch seams listed twice)
  for (int i = 0; i < teapot_data::pointCount; ++i) {
    const auto& p = teapot_data::points[i];
    EXPECT_TRUE(all.count({p[0], -p[1] + 0.0, p[2]})) << "point " << i;
    const bool handleOrSpout = i >= 120 && i <= 202;
    if (!handleOrSpout) {
      EXPECT_TRUE(all.count({-p[0] + 0.0, p[1], p[2]})) << "point " << i;
    }
  }
  for (const auto& patch : teapot_data::patches)
    for (int index : patch) {
      EXPECT_GE(index, 0);
      EXPECT_LT(index, teapot_data::pointCount);
    }
}

TEST(Teapot, TriangleCountFollowsTheTessellation) {
  for (int t : {2, 3, 4, 8, 12}) {
    const auto teapot = makeTeapot(t);
    // 32 patches of t x t quads; the first row of quads of the 4 lid-knob and 4 bottom patches
    // has one corner collapsed, so one triangle of each of its quads is dropped.
    EXPECT_EQ(teapot->triangleCount(), std::size_t(32 * t * t * 2 - 8 * t)) << "tessellation " << t;
    EXPECT_EQ(teapot->droppedTriangleCount(), std::size_t(8 * t));
    EXPECT_EQ(teapot->kind(), ShapeKind::teapot);
  }
  EXPECT_EQ(makeTeapot(8), makeTeapot(8));  // built once, shared
  EXPECT_EQ(makeTeapot().get(), makeTeapot(8).get());
  EXPECT_THROW(makeTeapot(0), std::invalid_argument);
  EXPECT_THROW(makeTeapot(maxTeapotTessellation + 1), std::invalid_argument);
}

TEST(Teapot, PatchBoundariesAreWelded) {
  const int t = 8;
  const auto teapot = makeTeapot(t);
  // Without welding there would be 32 (t+1)^2 vertices, and the copies of a seam vertex would
  // differ in their last bits where the two patches run along the seam in opposite directions.
  const auto& p = teapot->positions();
  EXPECT_LT(p.size(), std::size_t(32 * (t + 1) * (t + 1)));
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      ASSERT_GT(glm::distance(p[i], p[j]), 1e-5f) << "unwelded vertices " << i << " and " << j;
}

TEST(Teapot, BoundsAreGlutsTeapot) {
  // glutSolidTeapot(1): 0.5 (x, z - 1.5, -y) of the data: the handle's end at data x = -3, the
  // bottom at z = 0, the knob at z = 3.15, the body's widest circle radius 2 (all patch corners,
  // so exact in the mesh); the spout's tip is inside a patch, found here on the exact surface.
  double spoutTip = -infinity;
  for (int patch = 16; patch < 20; ++patch)
    for (int i = 0; i <= 400; ++i)
      for (int j = 0; j <= 400; ++j) spoutTip = std::max(spoutTip, teapotSurface(patch, i / 400.0, j / 400.0).point.x);
  EXPECT_NEAR(spoutTip, 1.7175, 0.001);  // ~3.435 in the data's units
  const Bounds3 b = makeTeapot(32)->objectBounds();
  EXPECT_EQ(b.lower.x, -1.5);
  EXPECT_EQ(b.lower.y, -0.75);
  EXPECT_EQ(b.upper.y, double(float(0.5 * (3.15 - 1.5))));
  EXPECT_EQ(b.lower.z, -1.0);
  EXPECT_EQ(b.upper.z, 1.0);
  EXPECT_LE(b.upper.x, spoutTip + 1e-6);
  EXPECT_NEAR(b.upper.x, spoutTip, 2e-3);
}

TEST(Teapot, NormalsAreTheSurfaceNormalsAndPointOutward) {
  const auto teapot = makeTeapot(8);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  int hits = 0, frontFacing = 0, coherent = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 from = 10.0 * glm::normalize(Vec3(g(rng), g(rng), g(rng)));
    const Point3 target(u(rng), u(rng), u(rng));
    const Vec3 d = target - from;
    MeshHit hit;
    if (!teapot->intersect(Ray{from, d}, 0.0, infinity, hit)) continue;
    ++hits;
    if (glm::dot(hit.hit.normal, -d) > 0.0) ++frontFacing;
    if (glm::dot(hit.hit.normal, hit.geometricNormal) > 0.0) ++coherent;
  }
  EXPECT_GT(hits, 19000);  // aimed at the middle of the body
  // Only rays that reach the inside of the spout through its opening see a back face.
  EXPECT_GT(frontFacing, hits * 995 / 1000);
  EXPECT_EQ(coherent, hits);

  // At the grid points the shading normal is the analytic one.
  for (int patch : {0, 5, 13, 18, 21, 30})
    for (double uv : {0.25, 0.5, 0.75}) {
      const TeapotSample s = teapotSurface(patch, uv, uv);
      const Vec3 n = glm::normalize(s.normal);
      const Vec3 outside = s.point + 1e-3 * n;
      MeshHit hit;
      ASSERT_TRUE(teapot->intersect(Ray{outside, -n}, 0.0, infinity, hit)) << patch;
      EXPECT_NEAR(hit.hit.t, 1e-3, 1e-4);
      EXPECT_GT(glm::dot(hit.hit.normal, n), 0.9999) << "patch " << patch << " at " << uv;
    }
}

TEST(Teapot, LidKnobAndBottomCentreHaveAxisNormals) {
  const TeapotSample top = teapotSurface(20, 0.0, 0.3);
  EXPECT_NEAR(glm::normalize(top.normal).y, 1.0, 1e-12);
  const TeapotSample bottom = teapotSurface(28, 0.0, 0.7);
  EXPECT_NEAR(glm::normalize(bottom.normal).y, -1.0, 1e-12);
  MeshHit hit;
  const auto teapot = makeTeapot(8);
  ASSERT_TRUE(teapot->intersect(Ray{{0.001, 5.0, 0.001}, {0, -1, 0}}, 0.0, infinity, hit));
  EXPECT_NEAR(hit.hit.point.y, 0.825, 1e-3);  // the chord near the knob
  EXPECT_GT(hit.hit.normal.y, 0.999);
  ASSERT_TRUE(teapot->intersect(Ray{{0.001, -5.0, 0.001}, {0, 1, 0}}, 0.0, infinity, hit));
  EXPECT_NEAR(hit.hit.point.y, -0.75, 1e-4);
  EXPECT_LT(hit.hit.normal.y, -0.999);
}

}  // namespace
}  // namespace hillray
