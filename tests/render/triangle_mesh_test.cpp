// TriangleMesh: the watertight ray-triangle test, Embree's candidates re-tested exactly,
// normals, memory.

#include "render/shapes/triangle_mesh.hpp"

#include "tests/support/same_bits.hpp"
#include "tests/support/uv_sphere.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <random>
#include <span>
#include <utility>
#include <vector>

namespace hillray {
namespace {

using testing_support::uvSphere;

MeshData oneTriangle(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  MeshData m;
  m.positions = {a, b, c};
  m.triangles.push_back({{0, 1, 2}, {-1, -1, -1}});
  return m;
}

Ray ray(Point3 o, Vec3 d) { return Ray{o, d}; }

// The tests every member of the accelerators' family faces (triangle_accelerator.hpp): Embree's
// BVH and the small meshes' run list, each asked of every mesh whatever its size.
class TriangleMeshBothAccelerators : public testing::TestWithParam<TriangleAcceleratorChoice> {
 protected:
  TriangleMesh build(MeshData data) const { return TriangleMesh(std::move(data), ShapeKind::mesh, GetParam()); }
};

INSTANTIATE_TEST_SUITE_P(EmbreeAndRunList, TriangleMeshBothAccelerators,
                         testing::Values(TriangleAcceleratorChoice::embree, TriangleAcceleratorChoice::runList),
                         [](const testing::TestParamInfo<TriangleAcceleratorChoice>& info) {
                           return info.param == TriangleAcceleratorChoice::embree ? "Embree" : "RunList";
                         });

TEST_P(TriangleMeshBothAccelerators, SingleTriangleHitsAndMisses) {
  const TriangleMesh mesh = build(oneTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  ASSERT_EQ(mesh.triangleCount(), 1u);
  EXPECT_EQ(mesh.kind(), ShapeKind::mesh);

  MeshHit hit;
  ASSERT_TRUE(mesh.intersect(ray({0.25, 0.25, 1}, {0, 0, -1}), 0.0, infinity, hit));
  EXPECT_EQ(hit.hit.t, 1.0);
  EXPECT_EQ(hit.hit.point, Point3(0.25, 0.25, 0.0));
  EXPECT_EQ(hit.hit.normal, Vec3(0, 0, 1));  // (p1 - p0) x (p2 - p0): counter-clockwise
  EXPECT_EQ(hit.geometricNormal, Vec3(0, 0, 1));
  EXPECT_DOUBLE_EQ(hit.barycentric[0], 0.5);
  EXPECT_DOUBLE_EQ(hit.barycentric[1], 0.25);
  EXPECT_DOUBLE_EQ(hit.barycentric[2], 0.25);

  // From below, the same hit (two-sided), the same outward normal.
  ASSERT_TRUE(mesh.intersect(ray({0.25, 0.25, -2}, {0, 0, 2}), 0.0, infinity, hit));
  EXPECT_EQ(hit.hit.t, 1.0);
  EXPECT_EQ(hit.hit.normal, Vec3(0, 0, 1));

  // Edges and corners belong to the triangle.
  EXPECT_TRUE(mesh.intersect(ray({0.5, 0.0, 1}, {0, 0, -1}), 0.0, infinity, hit));
  EXPECT_TRUE(mesh.intersect(ray({0.5, 0.5, 1}, {0, 0, -1}), 0.0, infinity, hit));
  EXPECT_TRUE(mesh.intersect(ray({0.0, 0.0, 1}, {0, 0, -1}), 0.0, infinity, hit));
  EXPECT_TRUE(mesh.intersect(ray({1.0, 0.0, 1}, {0, 0, -1}), 0.0, infinity, hit));

  EXPECT_FALSE(mesh.intersect(ray({0.6, 0.6, 1}, {0, 0, -1}), 0.0, infinity, hit));
  EXPECT_FALSE(mesh.intersect(ray({-0.001, 0.5, 1}, {0, 0, -1}), 0.0, infinity, hit));
  EXPECT_FALSE(mesh.intersect(ray({0.25, 0.25, 1}, {0, 0, 1}), 0.0, infinity, hit));     // away
  EXPECT_FALSE(mesh.intersect(ray({0.25, 0.25, 1}, {0, 0, -1}), 0.0, 0.5, hit));       // beyond tMax
  EXPECT_FALSE(mesh.intersect(ray({0.25, 0.25, 1}, {0, 0, -1}), 1.5, infinity, hit));  // before tMin
  EXPECT_FALSE(mesh.intersect(ray({-1, 0.25, 0}, {1, 0, 0}), 0.0, infinity, hit));     // in its plane
  EXPECT_FALSE(mesh.intersect(ray({0.25, 0.25, 1}, {0, 0, 0}), 0.0, infinity, hit));   // no direction
  // A ray starting on the triangle does not hit it again (pbrt-v4's conservative t > 0).
  EXPECT_FALSE(mesh.intersect(ray({0.25, 0.25, 0}, {0.3, 0.2, 1}), 0.0, infinity, hit));

  const Bounds3 b = mesh.objectBounds();
  EXPECT_EQ(b.lower, Point3(0, 0, 0));
  EXPECT_EQ(b.upper, Point3(1, 1, 0));
}

TEST(TriangleMesh, ShapeInterfaceMatchesDetailedHit) {
  const TriangleMesh mesh(oneTriangle({0, 0, 5}, {2, 0, 5}, {0, 2, 5}));
  ShapeHit shapeHit;
  MeshHit meshHit;
  const Ray r = ray({0.5, 0.5, 0}, {0, 0, 2});
  ASSERT_TRUE(mesh.intersect(r, 0.0, infinity, shapeHit));
  ASSERT_TRUE(mesh.intersect(r, 0.0, infinity, meshHit));
  EXPECT_EQ(shapeHit.t, meshHit.hit.t);
  EXPECT_EQ(shapeHit.t, 2.5);
  EXPECT_EQ(shapeHit.point, meshHit.hit.point);
}

TEST(TriangleMesh, DegenerateTrianglesAreDropped) {
  MeshData m;
  m.positions = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {0, 1, 0}, {1, 0, 0}};
  m.triangles.push_back({{0, 1, 2}, {-1, -1, -1}});  // collinear
  m.triangles.push_back({{0, 0, 3}, {-1, -1, -1}});  // a repeated corner
  m.triangles.push_back({{0, 4, 3}, {-1, -1, -1}});  // fine
  m.triangles.push_back({{3, 4, 1}, {-1, -1, -1}});  // fine
  m.triangles.push_back({{2, 1, 0}, {-1, -1, -1}});  // collinear
  m.triangles.push_back({{4, 3, 0}, {-1, -1, -1}});  // fine
  const TriangleMesh mesh(std::move(m));
  EXPECT_EQ(mesh.triangleCount(), 3u);
  EXPECT_EQ(mesh.droppedTriangleCount(), 3u);
  // The ones kept, each once (compacted in the array they came in: in whatever order the
  // grouping chose).
  std::vector<std::vector<std::uint32_t>> kept;
  for (const MeshData::Triangle& t : mesh.triangles()) kept.push_back({t.vertex[0], t.vertex[1], t.vertex[2]});
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(kept, (std::vector<std::vector<std::uint32_t>>{{0, 4, 3}, {3, 4, 1}, {4, 3, 0}}));

  const TriangleMesh empty(MeshData{});
  MeshHit hit;
  EXPECT_EQ(empty.triangleCount(), 0u);
  EXPECT_TRUE(empty.objectBounds().empty());
  EXPECT_FALSE(empty.intersect(ray({0, 0, 1}, {0, 0, -1}), 0.0, infinity, hit));
}

TEST(TriangleMesh, BadIndicesAreRejected) {
  MeshData m = oneTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  m.triangles[0].vertex[2] = 3;
  EXPECT_THROW(TriangleMesh{m}, std::invalid_argument);
  m = oneTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  m.triangles[0].normal[1] = 0;  // there are no normals
  EXPECT_THROW(TriangleMesh{m}, std::invalid_argument);
}

TEST(TriangleMesh, SmoothNormalsInterpolateBarycentrically) {
  MeshData m = oneTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  m.normals = {{0, 0, 2}, {1, 0, 1}, {0, 1, 1}};  // normalised at build
  m.triangles[0].normal[0] = 0;
  m.triangles[0].normal[1] = 1;
  m.triangles[0].normal[2] = 2;
  const TriangleMesh mesh(std::move(m));
  ASSERT_EQ(mesh.triangles()[0].normal[0], 0);
  for (const glm::vec3& n : mesh.normals()) EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);

  const Vec3 n0(mesh.normals()[0]), n1(mesh.normals()[1]), n2(mesh.normals()[2]);
  const double b1 = 0.2, b2 = 0.3, b0 = 0.5;
  MeshHit hit;
  ASSERT_TRUE(mesh.intersect(ray({b1, b2, 1}, {0, 0, -1}), 0.0, infinity, hit));
  const Vec3 expected = glm::normalize(b0 * n0 + b1 * n1 + b2 * n2);
  EXPECT_NEAR(hit.hit.normal.x, expected.x, 1e-12);
  EXPECT_NEAR(hit.hit.normal.y, expected.y, 1e-12);
  EXPECT_NEAR(hit.hit.normal.z, expected.z, 1e-12);
  EXPECT_EQ(hit.geometricNormal, Vec3(0, 0, 1));

  // At a corner the normal is that corner's normal.
  ASSERT_TRUE(mesh.intersect(ray({1, 0, 1}, {0, 0, -1}), 0.0, infinity, hit));
  EXPECT_NEAR(glm::distance(hit.hit.normal, glm::normalize(n1)), 0.0, 1e-12);
}

TEST(TriangleMesh, EqualNormalsMakeAFlatTriangleFacingThem) {
  // Counter-clockwise seen from +z, but the file's normal says -z: the winding is turned.
  MeshData m = oneTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  m.normals = {{0, 0, -3}};
  m.triangles[0].normal[0] = m.triangles[0].normal[1] = m.triangles[0].normal[2] = 0;
  const TriangleMesh mesh(std::move(m));
  EXPECT_EQ(mesh.triangles()[0].normal[0], -1);  // flat
  MeshHit hit;
  ASSERT_TRUE(mesh.intersect(ray({0.25, 0.25, 1}, {0, 0, -1}), 0.0, infinity, hit));
  EXPECT_EQ(hit.hit.normal, Vec3(0, 0, -1));
  EXPECT_EQ(hit.geometricNormal, Vec3(0, 0, -1));
}

TEST(TriangleMesh, PointErrorBoundsTheDistanceToThePlane) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const glm::vec3 a(1000.1f, -3.7f, 12.3f), b(1003.9f, 0.2f, 11.1f), c(999.3f, 2.9f, 17.7f);
  const TriangleMesh mesh(oneTriangle(a, b, c));
  const long double ax = a.x, ay = a.y, az = a.z;
  const long double ux = b.x - ax, uy = b.y - ay, uz = b.z - az, vx = c.x - ax, vy = c.y - ay, vz = c.z - az;
  const long double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const double s = u(rng), t = u(rng) * (1 - s);
    const Point3 target = Vec3(a) + s * (Vec3(b) - Vec3(a)) + t * (Vec3(c) - Vec3(a));
    const Vec3 d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    MeshHit hit;
    if (!mesh.intersect(ray(target - 7.0 * d, d), 0.0, infinity, hit)) continue;
    ++hits;
    const Point3& p = hit.hit.point;
    const long double distance = std::abs(nx * (p.x - ax) + ny * (p.y - ay) + nz * (p.z - az));
    const long double bound = std::abs(nx) * hit.hit.pointError.x + std::abs(ny) * hit.hit.pointError.y +
                              std::abs(nz) * hit.hit.pointError.z;
    EXPECT_LE(distance, bound);
  }
  EXPECT_GT(hits, 1900);
}

// A closed convex mesh: the octahedron, each face split `levels` times, vertices pushed onto a
// sphere of radius r about c and rounded to float.
MeshData sphereMesh(int levels, Vec3 centre, double radius) {
  std::vector<Vec3> unit = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<std::array<std::uint32_t, 3>> faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                                     {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      unit.push_back(glm::normalize(unit[a] + unit[b]));
      return mid[key] = std::uint32_t(unit.size() - 1);
    };
    std::vector<std::array<std::uint32_t, 3>> next;
    for (auto [a, b, c] : faces) {
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.push_back({a, ab, ca});
      next.push_back({ab, b, bc});
      next.push_back({ca, bc, c});
      next.push_back({ab, bc, ca});
    }
    faces = std::move(next);
  }
  MeshData m;
  for (const Vec3& p : unit) m.positions.emplace_back(centre + radius * p);
  for (auto [a, b, c] : faces) m.triangles.push_back({{a, b, c}, {-1, -1, -1}});
  return m;
}

void expectNoLeaks(TriangleAcceleratorChoice accelerator, const MeshData& data, Vec3 centre, double radius) {
  const TriangleMesh mesh(data, ShapeKind::mesh, accelerator);
  ASSERT_EQ(mesh.triangleCount(), data.triangles.size());
  std::mt19937_64 rng(42);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Interior points: a line through one of them and a surface point crosses the surface there
  // and nowhere else on that side, so no ray below can be a grazing miss.
  std::vector<Point3> interior = {centre};
  for (int i = 0; i < 12; ++i)
    interior.push_back(centre + 0.7 * radius * std::cbrt(u(rng)) * glm::normalize(Vec3(g(rng), g(rng), g(rng))));

  // Aim points exactly on the surface: every vertex, and points of every edge (p0 + k/8 (p1 - p0)
  // is exact in double for float corners of similar magnitude).
  std::vector<Point3> aims;
  for (const glm::vec3& p : data.positions) aims.emplace_back(p);
  std::map<std::pair<std::uint32_t, std::uint32_t>, bool> edges;
  for (const auto& t : data.triangles)
    for (int e = 0; e < 3; ++e) edges[std::minmax(t.vertex[e], t.vertex[(e + 1) % 3])] = true;
  for (const auto& [edge, unused] : edges) {
    const Vec3 p0(data.positions[edge.first]), p1(data.positions[edge.second]);
    for (int k : {1, 3, 4}) aims.push_back(p0 + (p1 - p0) * (k / 8.0));
  }

  long rays = 0, leaks = 0;
  std::vector<Ray> shot;  // every ray, for packets below
  auto shoot = [&](const Ray& r, const Point3& aim, const char* from) {
    MeshHit hit;
    ++rays;
    shot.push_back(r);
    // The ray reaches `aim` at t = 1; the hit may differ from it by rounding only. A shadow
    // feeler along it is blocked before t = 1 + 1e-9.
    if (!mesh.intersect(r, 0.0, infinity, hit) || std::abs(hit.hit.t - 1.0) > 1e-9 ||
        !mesh.occludes(r, 0.0, 1.0 + 1e-9)) {
      if (++leaks <= 5)
        ADD_FAILURE() << "ray from " << from << " leaked at (" << aim.x << ", " << aim.y << ", " << aim.z
                      << ") direction (" << r.direction.x << ", " << r.direction.y << ", " << r.direction.z << ")";
    }
  };
  for (const Point3& aim : aims) {
    for (const Point3& q : interior) {
      shoot(ray(aim - (q - aim), q - aim), aim, "outside");
      shoot(ray(q, aim - q), aim, "inside");
    }
    // Parallel to an axis (the box test's 0 * inf case): along the axis of the largest offset.
    const Vec3 offset = aim - centre;
    int k = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(offset[a]) > std::abs(offset[k])) k = a;
    Vec3 d(0.0);
    d[k] = offset[k] > 0 ? -radius : radius;
    shoot(ray(aim - d, d), aim, "outside, axis-parallel");
  }
  EXPECT_EQ(leaks, 0) << "of " << rays << " rays";
  // The same rays in packets of 16 (Embree's packets: the neighbours of a packet aim at the
  // same point or the next), each to reach its aim at t = 1.
  long packetLeaks = 0;
  constexpr std::size_t width = 16;
  const std::vector<double> unlimited(width, infinity);
  std::vector<ShapeHit> hits(width);
  for (std::size_t first = 0; first < shot.size(); first += width) {
    const std::size_t n = std::min(width, shot.size() - first);
    const std::uint32_t lanes = (1u << n) - 1u;
    const std::uint32_t found = mesh.intersectPacket(std::span(shot).subspan(first, n), 0.0,
                                                     std::span(unlimited).first(n), lanes, hits);
    for (std::size_t i = 0; i < n; ++i)
      if (((found >> i) & 1u) == 0 || std::abs(hits[i].t - 1.0) > 1e-9) ++packetLeaks;
  }
  EXPECT_EQ(packetLeaks, 0) << "of " << rays << " rays in packets";
  // And as shadow feelers in packets of 16 (Embree's occlusion packets), each blocked before
  // t = 1 + 1e-9.
  long feelerLeaks = 0;
  const std::vector<double> justPast(width, 1.0 + 1e-9);
  for (std::size_t first = 0; first < shot.size(); first += width) {
    const std::size_t n = std::min(width, shot.size() - first);
    const std::uint32_t lanes = (1u << n) - 1u;
    const std::uint32_t blocked =
        mesh.occludesPacket(std::span(shot).subspan(first, n), 0.0, std::span(justPast).first(n), lanes);
    feelerLeaks += std::popcount(lanes & ~blocked);
  }
  EXPECT_EQ(feelerLeaks, 0) << "of " << rays << " feelers in packets";
}

TEST_P(TriangleMeshBothAccelerators, ClosedMeshLeaksNoRayAtEdgesAndVertices) {
  expectNoLeaks(GetParam(), sphereMesh(4, Vec3(0.0), 1.0), Vec3(0.0), 1.0);
}

TEST_P(TriangleMeshBothAccelerators, ClosedMeshFarFromTheOriginLeaksNoRay) {
  const Vec3 centre(1234.5, -678.25, 0.125);
  expectNoLeaks(GetParam(), sphereMesh(3, centre, 0.01), centre, 0.01);
  expectNoLeaks(GetParam(), sphereMesh(3, Vec3(0.0), 3e4), Vec3(0.0), 3e4);
}

MeshData triangleSoup(std::mt19937_64& rng, std::uint32_t count) {
  std::uniform_real_distribution<float> coordinate(-10.0f, 10.0f);
  std::uniform_real_distribution<float> offset(-1.0f, 1.0f);
  MeshData soup;
  for (std::uint32_t i = 0; i < count; ++i) {
    const glm::vec3 c(coordinate(rng), coordinate(rng), coordinate(rng));
    for (int k = 0; k < 3; ++k) soup.positions.push_back(c + glm::vec3(offset(rng), offset(rng), offset(rng)));
    soup.triangles.push_back({{3 * i, 3 * i + 1, 3 * i + 2}, {-1, -1, -1}});
  }
  return soup;
}

// Rays of every kind for a mesh: random, axis-parallel, with tMin > 0, and aimed from random
// points at its vertices, at points of its edges and a few ulps beside them.
struct TestRay {
  Ray ray;
  double tMin;
};
std::vector<TestRay> testRays(const TriangleMesh& mesh, std::mt19937_64& rng, int count) {
  const Bounds3 box = mesh.objectBounds();
  const Vec3 centre = box.centre();
  const double size = glm::length(box.upper - box.lower);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, mesh.triangleCount() - 1);
  std::vector<TestRay> rays;
  for (int i = 0; i < count; ++i) {
    const Point3 origin = centre + 1.5 * size * Vec3(u(rng), u(rng), u(rng));
    Ray r{origin, Vec3(u(rng), u(rng), u(rng))};
    const MeshData::Triangle& t = mesh.triangles()[pick(rng)];
    const Vec3 p0(mesh.positions()[t.vertex[0]]), p1(mesh.positions()[t.vertex[1]]);
    switch (i % 5) {
      case 0: break;                                     // anywhere
      case 1: r.direction = p0 - origin; break;          // at a vertex
      case 2: r.direction = p0 + (p1 - p0) * (double(1 + i % 7) / 8.0) - origin; break;  // an edge
      case 3: {                                          // beside an edge by a few ulps
        Point3 aim = p0 + (p1 - p0) * 0.375;
        for (int a = 0; a < 3; ++a)
          for (int k = 0; k < i % 4; ++k) aim[a] = std::nextafter(aim[a], u(rng) > 0 ? infinity : -infinity);
        r.direction = aim - origin;
        break;
      }
      default: r.direction[i / 5 % 3] = 0.0; break;      // parallel to a box face
    }
    rays.push_back({r, i % 7 == 0 ? 0.5 : 0.0});
  }
  return rays;
}

// The nearest hit by testing every triangle: the least t, and of equal t the lowest index.
bool bruteForce(const TriangleMesh& mesh, const Ray& r, double tMin, MeshHit& best) {
  double bestT = infinity;
  bool found = false;
  for (std::uint32_t t = 0; t < mesh.triangleCount(); ++t) {
    MeshHit h;
    if (mesh.intersectTriangle(t, r, tMin, bestT, h)) {
      bestT = h.hit.t;
      best = h;
      found = true;
    }
  }
  return found;
}

TEST_P(TriangleMeshBothAccelerators, AcceleratorWithExactReTestsAgreesWithBruteForce) {
  std::mt19937_64 rng(1);
  const Vec3 far(1234.5, -678.25, 0.125);
  const std::vector<MeshData> meshes = {triangleSoup(rng, 2000), sphereMesh(4, Vec3(0.5, -0.25, 2.0), 7.0),
                                        sphereMesh(3, far, 0.01), uvSphere(60, 30)};
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const TriangleMesh mesh = build(meshes[m]);
    int hits = 0;
    for (const TestRay& test : testRays(mesh, rng, 2000)) {
      const Ray& r = test.ray;
      MeshHit viaEmbree, brute;
      const bool found = mesh.intersect(r, test.tMin, infinity, viaEmbree);
      ASSERT_EQ(found, bruteForce(mesh, r, test.tMin, brute)) << "mesh " << m;
      ASSERT_EQ(mesh.occludes(r, test.tMin, infinity), found) << "mesh " << m;
      if (!found) continue;
      ++hits;
      ASSERT_EQ(viaEmbree.hit.t, brute.hit.t) << "mesh " << m;
      ASSERT_EQ(viaEmbree.triangle, brute.triangle) << "mesh " << m;
      ASSERT_EQ(viaEmbree.hit.point, brute.hit.point) << "mesh " << m;
      // Nothing before the nearest hit; the nearest itself within an ulp more.
      EXPECT_FALSE(mesh.occludes(r, test.tMin, brute.hit.t)) << "mesh " << m;
      EXPECT_TRUE(mesh.occludes(r, test.tMin, std::nextafter(brute.hit.t, infinity))) << "mesh " << m;
    }
    EXPECT_GT(hits, 500) << "mesh " << m;
  }
}

// The float copy scales the direction by a power of two near its largest component's inverse
// before normalising it (or by that inverse itself outside double's normal range at either
// end): rays of any direction magnitude agree with testing every triangle.
TEST_P(TriangleMeshBothAccelerators, DirectionsOfAnyMagnitudeAgreeWithBruteForce) {
  std::mt19937_64 rng(5);
  const TriangleMesh mesh = build(uvSphere(40, 20));
  // (At 2^-1021 t itself, some 2^1021 or more, overflows: there only agreement is asked.)
  for (const double scale : {1e-300, 0x1p-1021, 1e-20, 3.0, 1e20, 1e300, 0x1.8p1023}) {
    int hits = 0;
    for (const TestRay& test : testRays(mesh, rng, 400)) {
      Ray r = test.ray;
      const double largest = std::max({std::abs(r.direction.x), std::abs(r.direction.y), std::abs(r.direction.z)});
      if (!(largest > 0.0)) continue;
      r.direction *= scale / largest;  // the largest component about `scale`
      const double tMin = test.tMin * largest / scale;
      MeshHit viaEmbree, brute;
      const bool found = mesh.intersect(r, tMin, infinity, viaEmbree);
      ASSERT_EQ(found, bruteForce(mesh, r, tMin, brute)) << "scale " << scale;
      ASSERT_EQ(mesh.occludes(r, tMin, infinity), found) << "scale " << scale;
      if (!found) continue;
      ++hits;
      ASSERT_EQ(viaEmbree.hit.t, brute.hit.t) << "scale " << scale;
      ASSERT_EQ(viaEmbree.triangle, brute.triangle) << "scale " << scale;
    }
    if (scale != 0x1p-1021) {
      EXPECT_GT(hits, 100) << "scale " << scale;
    }
  }
}

// The exact test's bound on t's error (pbrt-v4's) takes the direction to be about unit
// length; a direction of any other length is rescaled by a power of two first and t scaled
// back, both exactly. So a direction 2^k times as long gives t exactly 2^-k times the unit
// direction's, and any other length the same hit to within rounding. (Before, every hit of a
// direction of length 1e-20 was rejected: a mesh scaled by 1e20 vanished.)
TEST_P(TriangleMeshBothAccelerators, DirectionLengthScalesTheHitExactly) {
  const TriangleMesh mesh = build(oneTriangle({0.1f, -0.2f, 5.0f}, {2.3f, 0.1f, 5.5f}, {-0.4f, 1.9f, 4.7f}));
  const Point3 origin(0.3, 0.4, -1.0);
  const Vec3 direction(0.1, 0.05, 1.0);
  MeshHit unit;
  ASSERT_TRUE(mesh.intersect(ray(origin, direction), 0.0, infinity, unit));
  for (const int k : {-1000, -200, -100, -66, -33, -17, -16, -15, -1, 1, 15, 16, 17, 33, 66, 100, 200, 1000}) {
    const Ray r = ray(origin, std::ldexp(1.0, k) * direction);
    MeshHit hit;
    ASSERT_TRUE(mesh.intersect(r, 0.0, infinity, hit)) << "2^" << k;
    EXPECT_EQ(hit.hit.t, std::ldexp(unit.hit.t, -k)) << "2^" << k;
    EXPECT_EQ(hit.hit.point, unit.hit.point) << "2^" << k;
    EXPECT_EQ(hit.barycentric[0], unit.barycentric[0]) << "2^" << k;
    EXPECT_TRUE(mesh.intersectTriangle(0, r, 0.0, infinity, hit)) << "2^" << k;  // brute force
    EXPECT_TRUE(mesh.occludes(r, 0.0, infinity)) << "2^" << k;
    EXPECT_FALSE(mesh.occludes(r, 0.0, hit.hit.t)) << "2^" << k;
  }
  for (const double length : {1e-300, 1e-30, 1e-20, 3e-7, 7e6, 1e20, 1e30, 1e300}) {
    const Ray r = ray(origin, length * direction);
    MeshHit hit;
    ASSERT_TRUE(mesh.intersect(r, 0.0, infinity, hit)) << length;
    EXPECT_NEAR(hit.hit.t * length / unit.hit.t, 1.0, 1e-14) << length;
    EXPECT_NEAR(glm::length(hit.hit.point - unit.hit.point), 0.0, 1e-14) << length;
  }
  // A ray leaving the triangle does not meet it again, however long its direction.
  for (const double length : {1e-300, 1e-30, 1e-20, 1.0, 1e20, 1e30, 1e300}) {
    MeshHit again;
    EXPECT_FALSE(mesh.intersect(ray(unit.hit.point, length * Vec3(0.3, 0.2, -1.0)), 0.0, infinity, again))
        << length;
  }
}

// Embree stops on an assertion for a ray whose origin lies past its FLT_LARGE (1.8e18) and
// leaves out of its BVH a box that reaches past it: triangles past EmbreeBvh::embreeRange are
// tested for every ray instead, with the answer testing every triangle gives (found by the
// obj_mesh fuzzer: a vertex at 1e21).
TEST_P(TriangleMeshBothAccelerators, TrianglesPastEmbreesRangeAreTestedForEveryRay) {
  std::mt19937_64 rng(5);
  MeshData mesh = triangleSoup(rng, 400);
  const auto add = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), {a, b, c});
    mesh.triangles.push_back({{first, first + 1, first + 2}, {-1, -1, -1}});
  };
  add({-12, 0.5f, -3}, {12, 0.5f, -3}, {0, 0.5f, 1e21f});  // through the soup, out to 1e21
  add({1e25f, 0, 0}, {1e25f, 1e24f, 0}, {1e25f, 0, 1e24f});  // all of it far away
  const TriangleMesh far = build(mesh);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<TestRay> rays = testRays(far, rng, 1000);  // from as far as 1e25
  for (int i = 0; i < 3000; ++i)
    rays.push_back({Ray{Point3(30 * u(rng), 30 * u(rng), 30 * u(rng)), Vec3(u(rng), u(rng), u(rng))}, 0.0});
  rays.push_back({Ray{Point3(2e25, 1e23, 1e23), Vec3(-1, 0, 0)}, 0.0});  // meets the far one
  int hits = 0, onTheLongOne = 0, onTheFarOne = 0;
  for (const TestRay& test : rays) {
    MeshHit viaEmbree, brute;
    const bool found = far.intersect(test.ray, test.tMin, infinity, viaEmbree);
    ASSERT_EQ(found, bruteForce(far, test.ray, test.tMin, brute));
    ASSERT_EQ(far.occludes(test.ray, test.tMin, infinity), found);
    // As a packet of one feeler: answered by the triangles outside Embree, or brute force,
    // or Embree's lone ray.
    const double unlimited = infinity;
    ASSERT_EQ(far.occludesPacket(std::span(&test.ray, 1), test.tMin, std::span(&unlimited, 1), 1u), found ? 1u : 0u);
    if (!found) continue;
    ++hits;
    ASSERT_EQ(viaEmbree.hit.t, brute.hit.t);
    ASSERT_EQ(viaEmbree.triangle, brute.triangle);
    const MeshData::Triangle& t = far.triangles()[brute.triangle];
    float reach = 0.0f;
    for (const std::uint32_t v : t.vertex) reach = std::max({reach, std::abs(far.positions()[v].x), std::abs(far.positions()[v].z)});
    onTheLongOne += reach == 1e21f;
    onTheFarOne += reach == 1e25f;
  }
  EXPECT_GT(hits, 100) << onTheLongOne << " on the long one";
  EXPECT_GT(onTheLongOne, 20);
  EXPECT_GE(onTheFarOne, 1);
}

// Groups follow the file's order when it is spatial and a Morton curve when it is not; either
// way every group is a short run of neighbours. A ray from an eye too far away for a float
// copy within the margin is answered by testing every triangle, with the same answer.
TEST_P(TriangleMeshBothAccelerators, GroupsAreShortRunsOfNeighbours) {
  std::mt19937_64 rng(3);
  const MeshData sphere = sphereMesh(4, Vec3(0.0), 1.0);
  MeshData shuffled = sphere;
  std::shuffle(shuffled.triangles.begin(), shuffled.triangles.end(), rng);
  for (const MeshData* data : {&sphere, static_cast<const MeshData*>(&shuffled)}) {
    const TriangleMesh mesh = build(*data);
    ASSERT_GT(mesh.groupCount(), 0u);
    EXPECT_LE(mesh.groupCount(), mesh.triangleCount() / 2);  // runs of 2 or more on average
    EXPECT_GE(mesh.groupCount(), mesh.triangleCount() / EmbreeTriangles::groupSize);
    EXPECT_GT(mesh.margin(), 0.0);
    EXPECT_LT(mesh.margin(), 1e-4);
  }
  const TriangleMesh mesh = build(sphere);
  const Vec3 d = glm::normalize(Vec3(0.3, -0.2, -1.0));
  for (double distance : {10.0, 1e6, 1e13}) {
    const Ray r{Point3(0.01, 0.02, 0.0) - distance * d, d};
    MeshHit viaEmbree, brute;
    ASSERT_TRUE(mesh.intersect(r, 0.0, infinity, viaEmbree)) << distance;
    ASSERT_TRUE(bruteForce(mesh, r, 0.0, brute));
    EXPECT_EQ(viaEmbree.hit.t, brute.hit.t) << distance;
    EXPECT_EQ(viaEmbree.triangle, brute.triangle) << distance;
    EXPECT_TRUE(mesh.occludes(r, 0.0, infinity));
  }
}

TEST(TriangleMesh, MillionTriangleGridStaysUnder100BytesPerTriangle) {
  const std::uint32_t nx = 1000, ny = 500;  // 1,000,000 triangles
  MeshData grid;
  grid.positions.reserve((nx + 1) * (ny + 1));
  for (std::uint32_t j = 0; j <= ny; ++j)
    for (std::uint32_t i = 0; i <= nx; ++i)
      grid.positions.emplace_back(float(i) * 0.01f, float(j) * 0.01f, 0.05f * std::sin(0.1f * float(i + j)));
  grid.triangles.reserve(2 * nx * ny);
  for (std::uint32_t j = 0; j < ny; ++j)
    for (std::uint32_t i = 0; i < nx; ++i) {
      const std::uint32_t a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
      grid.triangles.push_back({{a, b, c}, {-1, -1, -1}});
      grid.triangles.push_back({{a, c, d}, {-1, -1, -1}});
    }
  const TriangleMesh mesh(std::move(grid));
  ASSERT_EQ(mesh.triangleCount(), 1000000u);
  const double perTriangle = double(mesh.memoryBytes()) / mesh.triangleCount();
  std::printf("[ memory   ] %zu bytes for %zu triangles: %.1f bytes per triangle (%.1f of them Embree's)\n",
              mesh.memoryBytes(), mesh.triangleCount(), perTriangle,
              double(std::get<EmbreeTriangles>(mesh.accelerator()).memoryBytes()) / mesh.triangleCount());
  EXPECT_LT(perTriangle, 100.0);
  MeshHit hit;
  ASSERT_TRUE(mesh.intersect(ray({5.0, 2.5, 1.0}, {0, 0, -1}), 0.0, infinity, hit));
  EXPECT_NEAR(hit.hit.point.z, 0.05 * std::sin(0.1 * 750), 1e-3);
}

using testing_support::sameBits;

// Packets of 1 to 32 rays of one kind each: a fan from one eye (camera rays of neighbouring
// pixels, the fan now and then aimed at one vertex or edge, so that its rays meet the mesh at
// shared edges and vertices), rays of every kind from testRays, or one of those repeated with
// ever other tMax. Some lanes are masked off, some have no direction, some start too far out
// for a float copy; each lane has its own tMax: infinity, or somewhere about its hit (just
// before, at, or just past it). The eyes are within `reach` of the mesh's box centre (by
// default 1.5 times its diagonal).
void expectPacketsAsSingleRays(const TriangleMesh& mesh, std::mt19937_64& rng, int packets,
                               const char* what, double reach = 0.0) {
  const Bounds3 box = mesh.objectBounds();
  const Vec3 centre = reach > 0.0 ? Vec3(0.0) : box.centre();
  const double size = reach > 0.0 ? reach / 1.5 : glm::length(box.upper - box.lower);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> width(1, 32);
  std::uniform_int_distribution<std::size_t> pick(0, mesh.triangleCount() - 1);
  const std::vector<TestRay> pool = testRays(mesh, rng, 4000);
  std::uniform_int_distribution<std::size_t> fromPool(0, pool.size() - 1);
  long hits = 0, masked = 0, limited = 0, feelersBlocked = 0, feelersClear = 0;
  for (int p = 0; p < packets; ++p) {
    const int n = width(rng);
    const int kind = p % 3;
    const double tMin = p % 5 == 4 ? 0.5 : 0.0;
    std::vector<Ray> rays;
    const Point3 eye = centre + 1.5 * size * Vec3(u(rng), u(rng), u(rng));
    const MeshData::Triangle& t = mesh.triangles()[pick(rng)];
    const Vec3 p0(mesh.positions()[t.vertex[0]]), p1(mesh.positions()[t.vertex[1]]);
    const Vec3 aim = p % 2 == 0 ? p0 : p0 + 0.5 * (p1 - p0);
    const TestRay repeated = pool[fromPool(rng)];
    for (int i = 0; i < n; ++i) {
      if (kind == 0) {
        // Every fourth ray exactly at the aim, the others a little beside it.
        const Vec3 spread = i % 4 == 0 ? Vec3(0.0) : 0.01 * size * Vec3(u(rng), u(rng), u(rng));
        rays.push_back(Ray{eye, aim + spread - eye});
      } else if (kind == 1) {
        rays.push_back(pool[fromPool(rng)].ray);
      } else {
        rays.push_back(repeated.ray);
      }
      if (i % 11 == 5) rays.back().direction = Vec3(0.0);
      if (i % 13 == 7) rays.back().origin = centre + Vec3(1e15 * size, 0.0, 0.0);
    }
    std::vector<double> tMax(std::size_t(n), infinity);
    for (int i = 0; i < n; ++i) {
      ShapeHit alone;
      if (i % 3 == 0 || !mesh.intersect(rays[std::size_t(i)], tMin, infinity, alone)) continue;
      const double choices[] = {alone.t, std::nextafter(alone.t, infinity), std::nextafter(alone.t, 0.0),
                                0.5 * (tMin + alone.t), 2.0 * alone.t};
      tMax[std::size_t(i)] = choices[std::size_t(i) % 5];
      ++limited;
    }
    std::uint32_t lanes = n == 32 ? ~0u : (1u << n) - 1u;
    if (p % 4 == 1) {
      const std::uint32_t keep = std::uint32_t(rng());
      masked += std::popcount(lanes & ~keep);
      lanes &= keep;
    }
    std::vector<ShapeHit> viaPacket{std::size_t(n)};
    const std::uint32_t found = mesh.intersectPacket(rays, tMin, tMax, lanes, viaPacket);
    ASSERT_EQ(found & ~lanes, 0u) << what << " packet " << p;
    // The same lanes as shadow feelers (Embree's occlusion packets): occludes() lane by lane.
    const std::uint32_t blocked = mesh.occludesPacket(rays, tMin, tMax, lanes);
    ASSERT_EQ(blocked & ~lanes, 0u) << what << " packet " << p;
    for (int i = 0; i < n; ++i) {
      if (((lanes >> i) & 1u) == 0) continue;
      const bool alone = mesh.occludes(rays[std::size_t(i)], tMin, tMax[std::size_t(i)]);
      ASSERT_EQ(((blocked >> i) & 1u) != 0, alone) << what << " feeler packet " << p << " ray " << i;
      (alone ? feelersBlocked : feelersClear) += 1;
    }
    for (int i = 0; i < n; ++i) {
      if (((lanes >> i) & 1u) == 0) continue;
      ShapeHit alone;
      const bool single = mesh.intersect(rays[std::size_t(i)], tMin, tMax[std::size_t(i)], alone);
      ASSERT_EQ(((found >> i) & 1u) != 0, single) << what << " packet " << p << " ray " << i;
      if (!single) continue;
      ++hits;
      ASSERT_TRUE(sameBits(viaPacket[std::size_t(i)], alone)) << what << " packet " << p << " ray " << i;
    }
  }
  EXPECT_GT(hits, packets) << what;  // the test tests something
  EXPECT_GT(masked, packets) << what;
  EXPECT_GT(limited, packets) << what;
  EXPECT_GT(feelersBlocked, packets) << what;
  EXPECT_GT(feelersClear, packets / 4) << what;
}

TEST_P(TriangleMeshBothAccelerators, PacketsGiveEachRayItsOwnHitBitForBit) {
  std::mt19937_64 rng(11);
  expectPacketsAsSingleRays(build(triangleSoup(rng, 2000)), rng, 600, "soup");
  expectPacketsAsSingleRays(build(sphereMesh(4, Vec3(0.5, -0.25, 2.0), 7.0)), rng, 600, "closed sphere");
  expectPacketsAsSingleRays(build(sphereMesh(3, Vec3(1234.5, -678.25, 0.125), 0.01)), rng, 400,
                            "small far sphere");
  expectPacketsAsSingleRays(build(uvSphere(60, 30)), rng, 600, "UV sphere");
  // Triangles past Embree's range, tested for every ray beside the packet's.
  MeshData far = triangleSoup(rng, 300);
  const auto first = static_cast<std::uint32_t>(far.positions.size());
  far.positions.insert(far.positions.end(), {{-12, 0.5f, -3}, {12, 0.5f, -3}, {0, 0.5f, 1e21f}});
  far.triangles.push_back({{first, first + 1, first + 2}, {-1, -1, -1}});
  const TriangleMesh pastRange = build(far);
  ASSERT_EQ(pastRange.groupCount() > 0, true);
  expectPacketsAsSingleRays(pastRange, rng, 300, "past Embree's range", 30.0);
}

// n rays from `eye`, each with error bound `error` (per coordinate; its direction's error
// error / size), aimed just outside a random triangle of the mesh: across an edge midpoint or
// beyond a corner, by a fraction of the bound, so that it meets the triangle only because the
// test closes it under that bound; every fourth ray beyond the bound (it meets the triangle
// only if its error bound is wrongly large).
std::vector<Ray> raysJustOutsideTriangles(const TriangleMesh& mesh, std::mt19937_64& rng, int n,
                                          const Point3& eye, double error, double size) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, mesh.triangleCount() - 1);
  std::vector<Ray> rays;
  for (int i = 0; i < n; ++i) {
    const MeshData::Triangle& t = mesh.triangles()[pick(rng)];
    const Vec3 p0(mesh.positions()[t.vertex[0]]), p1(mesh.positions()[t.vertex[1]]),
        p2(mesh.positions()[t.vertex[2]]);
    const Vec3 centroid = (p0 + p1 + p2) / 3.0;
    const Vec3 edge = i % 2 == 0 ? 0.5 * (p0 + p1) : p0;
    const Vec3 outward = glm::normalize(edge - centroid);
    const double beside = i % 4 == 3 ? 4.0 + u(rng) : 0.05 + 0.5 * (u(rng) + 1.0);
    Ray ray{eye, edge + outward * (error * beside) - eye};
    ray.originError = Vec3(error);
    ray.directionError = Vec3(error / size);
    rays.push_back(ray);
  }
  return rays;
}

// A packet of n such rays from `eye` (raysJustOutsideTriangles) through the mesh's packet
// entries, every lane wanted and unlimited: the rays, their nearest hits, and the lanes found
// and blocked.
struct PacketJustOutsideTriangles {
  std::vector<Ray> rays;
  std::vector<ShapeHit> viaPacket;
  std::uint32_t found = 0;
  std::uint32_t blocked = 0;
};
PacketJustOutsideTriangles packetJustOutsideTriangles(const TriangleMesh& mesh, std::mt19937_64& rng, int n,
                                                      const Point3& eye, double error, double size) {
  PacketJustOutsideTriangles packet{raysJustOutsideTriangles(mesh, rng, n, eye, error, size),
                                    std::vector<ShapeHit>(std::size_t(n))};
  const std::vector<double> tMax(std::size_t(n), infinity);
  const std::uint32_t lanes = (1u << n) - 1u;
  packet.found = mesh.intersectPacket(packet.rays, 0.0, tMax, lanes, packet.viaPacket);
  packet.blocked = mesh.occludesPacket(packet.rays, 0.0, tMax, lanes);
  return packet;
}

// Packets whose rays share one origin, each ray with an error bound (an object-space ray: the
// set-ups share the origin's terms and the closing slack's far corner, triangle_mesh.cpp), aimed
// just outside a soup triangle's edge or corner, within the bound: such a ray meets the triangle
// only because the test closes it under that bound. Each lane's hit and answer as the ray's own.
TEST_P(TriangleMeshBothAccelerators, PacketsFromOneOriginWithErrorBoundsGiveEachRayItsOwnHit) {
  std::mt19937_64 rng(23);
  const TriangleMesh mesh = build(triangleSoup(rng, 500));
  const Bounds3 box = mesh.objectBounds();
  const double size = glm::length(box.upper - box.lower);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  long hits = 0, closedOnly = 0, clear = 0;
  for (int p = 0; p < 400; ++p) {
    const int n = 2 + p % 15;
    const Point3 eye = box.centre() + 1.5 * size * Vec3(u(rng), u(rng), u(rng));
    // 1e-14 to 1e-8 sizes: far more than a transform's rounding, far less than Embree's margin
    // (2^-18 of the scene's size, embree_bvh.hpp: a ray's own bound must stay well inside it).
    const double error = size * std::pow(10.0, -14.0 + 3.0 * (u(rng) + 1.0));
    const auto [rays, viaPacket, found, blocked] = packetJustOutsideTriangles(mesh, rng, n, eye, error, size);
    for (int i = 0; i < n; ++i) {
      const Ray& ray = rays[std::size_t(i)];
      MeshHit alone, brute;
      const bool single = mesh.intersect(ray, 0.0, infinity, alone);
      ASSERT_EQ(((found >> i) & 1u) != 0, single) << "packet " << p << " ray " << i;
      ASSERT_EQ(((blocked >> i) & 1u) != 0, mesh.occludes(ray, 0.0, infinity)) << "packet " << p << " ray " << i;
      // And as testing every triangle: the closing under a bound inside the margin loses no hit.
      ASSERT_EQ(single, bruteForce(mesh, ray, 0.0, brute)) << "packet " << p << " ray " << i;
      if (!single) {
        ++clear;
        continue;
      }
      ++hits;
      ASSERT_EQ(alone.triangle, brute.triangle) << "packet " << p << " ray " << i;
      ASSERT_EQ(alone.hit.t, brute.hit.t) << "packet " << p << " ray " << i;
      ASSERT_TRUE(sameBits(viaPacket[std::size_t(i)], alone.hit)) << "packet " << p << " ray " << i;
      ShapeHit withoutBound;
      closedOnly += !mesh.intersect(Ray{ray.origin, ray.direction}, 0.0, infinity, withoutBound);
    }
  }
  EXPECT_GT(closedOnly, 1000) << hits << " " << clear;  // rays that meet a triangle only through its closing
  EXPECT_GT(clear, 100) << hits << " " << closedOnly;
  EXPECT_GT(hits, closedOnly);
}

// As above, but with error bounds of 1e-6 to 1e-3 of the mesh's size (an object-space ray of a
// mesh some 1e10 of its sizes from the world's origin): up to far past Embree's margin (2^-18
// of the scene's size), where the runs Embree offers need not include a triangle the closed
// test meets. Such rays are answered by testing every run (embree_bvh.hpp): the nearest hit
// and the any-hit answer as testing every triangle gives, and each lane of a packet as its
// lone ray.
TEST_P(TriangleMeshBothAccelerators, RaysWithErrorBoundsBeyondTheMarginLoseNoClosedHit) {
  std::mt19937_64 rng(29);
  const TriangleMesh mesh = build(triangleSoup(rng, 500));
  const Bounds3 box = mesh.objectBounds();
  const double size = glm::length(box.upper - box.lower);
  const double margin = mesh.margin();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  long hits = 0, closedOnly = 0, clear = 0, beyondMargin = 0;
  for (int p = 0; p < 300; ++p) {
    const int n = 2 + p % 15;
    const Point3 eye = box.centre() + 1.5 * size * Vec3(u(rng), u(rng), u(rng));
    const double error = size * std::pow(10.0, -6.0 + 1.5 * (u(rng) + 1.0));
    beyondMargin += error > 0.125 * margin;
    const auto [rays, viaPacket, found, blocked] = packetJustOutsideTriangles(mesh, rng, n, eye, error, size);
    for (int i = 0; i < n; ++i) {
      const Ray& ray = rays[std::size_t(i)];
      MeshHit alone, brute;
      const bool single = mesh.intersect(ray, 0.0, infinity, alone);
      const bool bruteFound = bruteForce(mesh, ray, 0.0, brute);
      ASSERT_EQ(single, bruteFound) << "packet " << p << " ray " << i << " error " << error / size;
      ASSERT_EQ(mesh.occludes(ray, 0.0, infinity), bruteFound) << "packet " << p << " ray " << i;
      ASSERT_EQ(((found >> i) & 1u) != 0, single) << "packet " << p << " ray " << i;
      ASSERT_EQ(((blocked >> i) & 1u) != 0, single) << "packet " << p << " ray " << i;
      if (!single) {
        ++clear;
        continue;
      }
      ++hits;
      ASSERT_EQ(alone.hit.t, brute.hit.t) << "packet " << p << " ray " << i;
      ASSERT_EQ(alone.triangle, brute.triangle) << "packet " << p << " ray " << i;
      ASSERT_TRUE(sameBits(viaPacket[std::size_t(i)], alone.hit)) << "packet " << p << " ray " << i;
      ShapeHit withoutBound;
      closedOnly += !mesh.intersect(Ray{ray.origin, ray.direction}, 0.0, infinity, withoutBound);
    }
  }
  EXPECT_GT(beyondMargin, 100);
  EXPECT_GT(closedOnly, 500) << hits << " " << clear;
  EXPECT_GT(clear, 100) << hits << " " << closedOnly;
  EXPECT_GT(hits, closedOnly);
}

}  // namespace
}  // namespace hillray
