// TriangleEdgeFilter: the float pre-test of the mesh's exact triangle test never rejects a
// triangle the exact test accepts (rays at vertices, along edges and a few ulps beside them,
// at several scales and far from the origin), and it does reject clear misses; two rays at
// once (mayPassTwo) give each ray its own bits.

#include "render/shapes/triangle_edge_filter.hpp"
#include "render/cpu_features.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>

namespace hillray {
namespace {

// A fan of four triangles round one vertex, listed together as a mesh's run would be.
MeshData fanData(const Vec3& centre, double size, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MeshData m;
  m.positions.emplace_back(centre + 0.2 * size * Vec3(u(rng), u(rng), u(rng)));
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * 3.14159265358979 * k / 5.0;
    m.positions.emplace_back(centre + size * Vec3(std::cos(a), std::sin(a), 0.3 * u(rng)));
  }
  for (std::uint32_t k = 1; k <= 4; ++k) m.triangles.push_back({{0, k, k + 1}, {-1, -1, -1}});
  return m;
}

// The exact test's axis along which the ray runs fastest (its kz, triangle_mesh.cpp).
int dominantAxis(const Vec3& direction) {
  const Vec3 a = glm::abs(direction);
  return a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
}

// The exact test's set-up for a ray (triangle_mesh.cpp), and its filter, with a closing slack
// (a ray with an error bound widens its threshold by that much).
TriangleEdgeFilter filterFor(const Ray& ray, double largest, double closingSlack = 0.0) {
  const int kz = dominantAxis(ray.direction);
  const int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
  const int axes[3] = {kx, ky, kz};
  const double sz = 1.0 / ray.direction[kz];
  const double origin[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
  return TriangleEdgeFilter(origin, axes, -ray.direction[kx] * sz, -ray.direction[ky] * sz, largest, closingSlack);
}

// A fan of size `scale` round a random point within `scale` of `offset`, and the largest
// magnitude of its vertices' coordinates (the filter's scale).
struct Fan {
  Fan(const Vec3& offset, double scale, std::mt19937_64& rng)
      : scale(scale), centre(offset + scale * Vec3(u(rng), u(rng), u(rng))), mesh(fanData(centre, scale, rng)) {
    const Bounds3 box = mesh.objectBounds();
    for (int a = 0; a < 3; ++a) largest = std::max({largest, std::abs(box.lower[a]), std::abs(box.upper[a])});
  }

  // Ray `i` from up to 3 sizes away, aimed (by i % 4) anywhere near the fan, at a vertex of its
  // triangle i % 4, at a point of one of that triangle's edges, or at such a point moved
  // `ulps` ulps to one side or the other on each axis.
  Ray ray(int i, int ulps, std::mt19937_64& rng) {
    const MeshData::Triangle& t = mesh.triangles()[std::size_t(i) % 4];
    const Vec3 p0(mesh.positions()[t.vertex[0]]), p1(mesh.positions()[t.vertex[1 + i % 2]]);
    Point3 aim = centre + scale * Vec3(u(rng), u(rng), u(rng));  // anywhere near
    if (i % 4 == 1) aim = p0;                                   // a vertex
    if (i % 4 >= 2) aim = p0 + (p1 - p0) * (0.5 + 0.4 * u(rng)); // an edge
    if (i % 4 == 3) {                                           // a few ulps beside it
      for (int a = 0; a < 3; ++a)
        for (int k = 0; k < ulps; ++k) aim[a] = std::nextafter(aim[a], u(rng) > 0 ? infinity : -infinity);
    }
    const Point3 origin = aim + 3.0 * scale * Vec3(u(rng), u(rng), u(rng));
    return Ray{origin, aim - origin};
  }

  std::uniform_real_distribution<double> u{-1.0, 1.0};
  double scale;
  Vec3 centre;
  TriangleMesh mesh;
  double largest = 0.0;
};

TEST(TriangleEdgeFilter, NeverRejectsATriangleTheExactTestAccepts) {
  std::mt19937_64 rng(7);
  int accepted = 0, rejected = 0, exactRejected = 0, rays = 0;
  for (const double scale : {1e-3, 1.0, 3e4}) {
    for (const Vec3 offset : {Vec3(0.0), Vec3(1234.5, -678.25, 0.125)}) {
      const int rejectedBefore = rejected, exactRejectedBefore = exactRejected;
      for (int m = 0; m < 40; ++m) {
        Fan fan(offset, scale, rng);
        const TriangleMesh& mesh = fan.mesh;
        ASSERT_EQ(mesh.triangleCount(), 4u);
        for (int i = 0; i < 400; ++i) {
          const Ray r = fan.ray(i, 1 + i % 3, rng);
          if (r.direction == Vec3(0.0)) continue;
          ++rays;
          const unsigned mask = filterFor(r, fan.largest).mayPass(
              &mesh.positions().data()->x, mesh.triangles().data(), sizeof(MeshData::Triangle), 4);
          for (std::uint32_t k = 0; k < 4; ++k) {
            MeshHit hit;
            const bool exact = mesh.intersectTriangle(k, r, -infinity, infinity, hit);
            const bool kept = (mask >> k & 1u) != 0;
            ASSERT_TRUE(kept || !exact) << "scale " << scale << " ray " << i << " triangle " << k;
            accepted += exact;
            if (i % 4 == 0 && !exact) {  // rays aimed anywhere: what the filter should spare
              ++exactRejected;
              rejected += !kept;
            }
          }
        }
      }
      // Not vacuous: it spares the exact test nearly every triangle a ray aimed anywhere passes
      // beside (rays aimed at a corner or an edge pass within its bound of the triangles
      // sharing it, which it keeps), except for triangles small beside their distance from the
      // origin, where float's rounding of the ray origin alone is as large as they are.
      if (scale >= 1e-3 * glm::length(offset)) {
        EXPECT_GT(rejected - rejectedBefore, 0.99 * (exactRejected - exactRejectedBefore))
            << "scale " << scale << " offset " << offset.x;
      }
    }
  }
  EXPECT_GT(accepted, rays / 2);  // the rays do meet the fan
}

// mayPassTwo, the pre-test of two rays of a packet at once over the same gathered corners,
// gives each ray mayPass's own bits: rays of every direction (so the pairs' axis
// permutations differ), from near and far, aimed at vertices, along edges, a few ulps beside
// them or anywhere, with and without a closing slack, over runs of 1 to 4 triangles.
TEST(TriangleEdgeFilter, TwoRaysAtOnceGiveEachRayItsOwnBits) {
  if (!processorHasAvx()) GTEST_SKIP() << "mayPassTwo needs AVX, which this processor lacks";
  std::mt19937_64 rng(11);
  int pairs = 0, otherAxes = 0, kept = 0, rejected = 0;
  for (const double scale : {1e-3, 1.0, 3e4}) {
    for (const Vec3 offset : {Vec3(0.0), Vec3(1234.5, -678.25, 0.125)}) {
      for (int m = 0; m < 20; ++m) {
        Fan fan(offset, scale, rng);
        const TriangleMesh& mesh = fan.mesh;
        ASSERT_EQ(mesh.triangleCount(), 4u);
        const double largest = fan.largest;
        const float* positions = &mesh.positions().data()->x;
        for (int i = 0; i < 200; ++i) {
          const Ray ra = fan.ray(i, 1, rng), rb = fan.ray(i / 3 + 7 * i, 1, rng);
          if (ra.direction == Vec3(0.0) || rb.direction == Vec3(0.0)) continue;
          const double slackA = i % 5 == 0 ? 1e-3 * scale * scale : 0.0, slackB = i % 7 == 0 ? 1e-4 * scale * scale : 0.0;
          const TriangleEdgeFilter a = filterFor(ra, largest, slackA), b = filterFor(rb, largest, slackB);
          ASSERT_TRUE(a.active() && b.active());
          const unsigned count = 1 + unsigned(i) % 4;
          TriangleEdgeFilter::Corners corners;
          TriangleEdgeFilter::gather(positions, mesh.triangles().data(), sizeof(MeshData::Triangle), count, corners);
          unsigned passA = ~0u, passB = ~0u;
          TriangleEdgeFilter::mayPassTwo(corners, count, a, b, passA, passB);
          ASSERT_EQ(passA, a.mayPass(corners, count)) << "ray pair " << i << " scale " << scale;
          ASSERT_EQ(passB, b.mayPass(corners, count)) << "ray pair " << i << " scale " << scale;
          ++pairs;
          otherAxes += dominantAxis(ra.direction) != dominantAxis(rb.direction);
          for (const unsigned pass : {passA, passB}) {
            kept += std::popcount(pass);
            rejected += int(count) - std::popcount(pass);
          }
        }
      }
    }
  }
  // Not vacuous: pairs with different permutations, and both verdicts, in numbers.
  EXPECT_GT(pairs, 20000);
  EXPECT_GT(otherAxes, pairs / 4);
  EXPECT_GT(kept, 5000);
  EXPECT_GT(rejected, 5000);
}

TEST(TriangleEdgeFilter, KeepsEverythingOutsideItsRange) {
  const double origin[3] = {1e13, 0.0, 0.0};
  const int axes[3] = {1, 2, 0};
  const TriangleEdgeFilter far(origin, axes, 0.1, 0.2, 1.0);
  EXPECT_FALSE(far.active());
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::uint32_t corners[3] = {0, 1, 2};
  EXPECT_EQ(far.mayPass(positions, corners, sizeof corners, 1), 1u);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(TriangleEdgeFilter(origin, axes, nan, 0.0, 1.0).active());
}

}  // namespace
}  // namespace hillray
