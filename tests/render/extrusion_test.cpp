// The extruded quad-strip: a closed, outward prism over the strip's outline for either winding
// and a pointed end; strips that make no solid are refused, naming the points, decided exactly.
#include "render/shapes/extrusion.hpp"

#include "render/shapes/exact_sign.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <bit>
#include <map>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

namespace hillray {
namespace {

using Points = std::vector<glm::vec2>;

// A U of three segments, wound clockwise: waists (inner, outer).
const Points uShape{{1, 0}, {2, 0}, {1, 1}, {2, 2}, {-1, 1}, {-2, 2}, {-1, 0}, {-2, 0}};

double signedArea(const Points& polygon) {
  double area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    area += double(a.x) * b.y - double(b.x) * a.y;
  }
  return 0.5 * area;
}

// The outline P0 P2 ... P(n-2) P(n-1) ... P3 P1.
Points outlineOf(const Points& p) {
  Points outline;
  for (std::size_t i = 0; i < p.size(); i += 2) outline.push_back(p[i]);
  for (std::size_t i = p.size(); i >= 2; i -= 2) outline.push_back(p[i - 1]);
  return outline;
}

// The volume the triangles enclose (positive when they face out) and whether every edge is
// shared by exactly two triangles that run along it in opposite directions (closed, oriented).
std::pair<double, bool> volumeAndClosed(const MeshData& mesh) {
  double volume = 0.0;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const MeshData::Triangle& t : mesh.triangles) {
    const glm::dvec3 a = mesh.positions[t.vertex[0]], b = mesh.positions[t.vertex[1]],
                     c = mesh.positions[t.vertex[2]];
    volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    for (int k = 0; k < 3; ++k) ++edges[{t.vertex[k], t.vertex[(k + 1) % 3]}];
  }
  bool closed = true;
  for (const auto& [edge, count] : edges) {
    const auto back = edges.find({edge.second, edge.first});
    closed = closed && count == 1 && back != edges.end() && back->second == 1;
  }
  return {volume, closed};
}

TEST(ExactSign, SumsOfProductsWithoutRounding) {
  using exact::signOfSumOfProducts;
  EXPECT_EQ((signOfSumOfProducts<2>({{{1.0, 1.0}, {-1.0, 1.0}}})), 0);
  // 0.1 * 0.1 - 0.01 rounds to 1.7e-19 in doubles; exactly, with the doubles nearest 0.1 and
  // 0.01, it is 0.1^2 - 0.01 where 0.1 > 1/10 and 0.01 < 1/100 as doubles: positive.
  EXPECT_EQ((signOfSumOfProducts<2>({{{0.1, 0.1}, {-0.01, 1.0}}})), 1);
  // (1 + 2^-52)^2 - 1 - 2^-51 = 2^-104, far below the rounding of the first product.
  const double e = std::ldexp(1.0, -52);
  EXPECT_EQ((signOfSumOfProducts<3>({{{1 + e, 1 + e}, {-1.0, 1.0}, {-2 * e, 1.0}}})), 1);
  EXPECT_EQ((signOfSumOfProducts<4>({{{1 + e, 1 + e}, {-1.0, 1.0}, {-2 * e, 1.0}, {-e, e}}})), 0);
}

TEST(Extrusion, AClosedOutwardPrismOverTheOutline) {
  const MeshData mesh = extrudedStripMesh(uShape);
  // 3 segments x 4 quadrilaterals + 2 end faces = 14 rectangles.
  EXPECT_EQ(mesh.triangles.size(), 28u);
  EXPECT_EQ(mesh.positions.size(), 16u);
  const auto [volume, closed] = volumeAndClosed(mesh);
  EXPECT_TRUE(closed);
  EXPECT_NEAR(volume, std::abs(signedArea(outlineOf(uShape))) * extrusionDepth, 1e-12);
  EXPECT_GT(volume, 0.0);
  for (const glm::vec3& p : mesh.positions) EXPECT_TRUE(p.z == 0.0f || p.z == extrusionDepth);
}

TEST(Extrusion, EitherWindingFacesOut) {
  Points mirrored = uShape;
  for (glm::vec2& p : mirrored) p.x = -p.x;  // clockwise now
  const auto [volume, closed] = volumeAndClosed(extrudedStripMesh(mirrored));
  EXPECT_TRUE(closed);
  EXPECT_NEAR(volume, std::abs(signedArea(outlineOf(mirrored))) * extrusionDepth, 1e-12);
}

TEST(Extrusion, PointedEndsAndAReflexCorner) {
  // A wedge whose last waist is one point, and a dart-shaped (non-convex) first segment.
  const Points pointed{{0, 0}, {0, 2}, {1, 0.5}, {1, 1.5}, {3, 1}, {3, 1}};
  const MeshData mesh = extrudedStripMesh(pointed);
  const auto [volume, closed] = volumeAndClosed(mesh);
  EXPECT_TRUE(closed);
  EXPECT_NEAR(volume, std::abs(signedArea(outlineOf(pointed))) * extrusionDepth, 1e-12);
  const Points dart{{0, 0}, {0, 2}, {0.5, 1}, {2, 2}, {3, 1}, {3, 2.5}};
  const auto [dartVolume, dartClosed] = volumeAndClosed(extrudedStripMesh(dart));
  EXPECT_TRUE(dartClosed);
  EXPECT_NEAR(dartVolume, std::abs(signedArea(outlineOf(dart))) * extrusionDepth, 1e-12);
}

TEST(Extrusion, TheShapeIsAMeshOfKindExtrude) {
  const auto shape = makeExtrusion(uShape);
  EXPECT_EQ(shape->kind(), ShapeKind::extrude);
  EXPECT_EQ(solidKindOf(*shape), SolidKind::solid);
  ShapeHit hit;
  // Down onto the top face of the U's left arm, at z = 3.
  ASSERT_TRUE(shape->intersect(Ray{{-1.5, 0.5, 10}, {0, 0, -1}}, 0.0, infinity, hit));
  EXPECT_EQ(hit.t, 7.0);
  EXPECT_EQ(glm::normalize(hit.geometricNormal), Vec3(0, 0, 1));
  // Down through the U's gap: nothing.
  EXPECT_FALSE(shape->intersect(Ray{{0, 0.5, 10}, {0, 0, -1}}, 0.0, infinity, hit));
}

// The gate of examples/course_shapes.sdl (gate_arch.pts): a half ring on two legs, 11 waists.
const Points gateArch{{1, -1},          {1.4f, -1},         {1, 0},           {1.4f, 0},
                      {0.9239f, 0.3827f}, {1.2934f, 0.5358f}, {0.7071f, 0.7071f}, {0.9899f, 0.9899f},
                      {0.3827f, 0.9239f}, {0.5358f, 1.2934f}, {0, 1},           {0, 1.4f},
                      {-0.3827f, 0.9239f}, {-0.5358f, 1.2934f}, {-0.7071f, 0.7071f}, {-0.9899f, 0.9899f},
                      {-0.9239f, 0.3827f}, {-1.2934f, 0.5358f}, {-1, 0},          {-1.4f, 0},
                      {-1, -1},         {-1.4f, -1}};

// Which face of the prism a triangle lies on: 0 the bottom (z = 0), 1 the top (z = depth),
// 2 a wall.
int faceOf(const MeshData& mesh, const MeshData::Triangle& t) {
  const float z0 = mesh.positions[t.vertex[0]].z, z1 = mesh.positions[t.vertex[1]].z,
              z2 = mesh.positions[t.vertex[2]].z;
  if (z0 == z1 && z1 == z2) return z0 == 0.0f ? 0 : 1;
  return 2;
}

// The order the faces were made in before they came face by face: each segment's top triangle
// and the bottom one below it in turn, then the walls (the triangles are the same; only their
// order). Vertices come in pairs (z = 0, z = depth), and a bottom triangle is its top one with
// the winding reversed.
MeshData interleavedFaces(const MeshData& mesh) {
  std::vector<MeshData::Triangle> top, walls;
  std::map<std::array<std::uint32_t, 3>, int> bottoms;
  for (const MeshData::Triangle& t : mesh.triangles) {
    const int face = faceOf(mesh, t);
    if (face == 0) ++bottoms[{t.vertex[0], t.vertex[1], t.vertex[2]}];
    (face == 1 ? top : walls).push_back(t);
  }
  walls.erase(std::remove_if(walls.begin(), walls.end(),
                             [&](const MeshData::Triangle& t) { return faceOf(mesh, t) == 0; }),
              walls.end());
  MeshData interleaved = mesh;
  interleaved.triangles.clear();
  for (const MeshData::Triangle& t : top) {
    const MeshData::Triangle below{{t.vertex[0] - 1, t.vertex[2] - 1, t.vertex[1] - 1}, {-1, -1, -1}};
    const std::array<std::uint32_t, 3> corners{below.vertex[0], below.vertex[1], below.vertex[2]};
    EXPECT_EQ(--bottoms[corners], 0);
    interleaved.triangles.push_back(t);
    interleaved.triangles.push_back(below);
  }
  interleaved.triangles.insert(interleaved.triangles.end(), walls.begin(), walls.end());
  EXPECT_EQ(interleaved.triangles.size(), mesh.triangles.size());
  return interleaved;
}

// The mesh's groups of triangles for Embree (runs of consecutive triangles, in the order the
// mesh keeps them): how many, and their boxes' total surface area (a box is met by random
// rays in proportion to its surface, the measure a surface-area heuristic minimises).
struct Runs {
  std::size_t count = 0;
  std::size_t mixed = 0;  // runs holding triangles of two faces (top, bottom, walls)
  double totalArea = 0.0;
};
Runs runsOf(const TriangleMesh& mesh) {
  const auto& triangles = mesh.triangles();
  const auto& positions = mesh.positions();
  const TriangleGrouping grouping = EmbreeTriangles::group(TriangleArrays{
      &positions.front().x, triangles.data(), sizeof(MeshData::Triangle), triangles.size()});
  EXPECT_TRUE(grouping.order.empty()) << "the mesh keeps its triangles in an order it would keep";
  Runs runs;
  runs.count = grouping.starts.size() - 1;
  for (std::size_t r = 0; r + 1 < grouping.starts.size(); ++r) {
    glm::dvec3 lower(infinity), upper(-infinity);
    MeshData corners;
    corners.positions = positions;
    bool mixed = false;
    for (std::uint32_t t = grouping.starts[r]; t < grouping.starts[r + 1]; ++t) {
      mixed = mixed || faceOf(corners, triangles[t]) != faceOf(corners, triangles[grouping.starts[r]]);
      for (const std::uint32_t v : triangles[t].vertex) {
        lower = glm::min(lower, glm::dvec3(positions[v]));
        upper = glm::max(upper, glm::dvec3(positions[v]));
      }
    }
    runs.mixed += mixed ? 1 : 0;
    const glm::dvec3 e = upper - lower;
    runs.totalArea += 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
  }
  return runs;
}

// The faces come in chunks of four triangles along the strip, each of one face, so the mesh's
// runs of four (its groups for Embree) are compact: two neighbouring segments of one end face,
// or two neighbouring wall rectangles; what does not fill a chunk comes last (at most one run
// then mixes faces). Made as before (each segment's top and bottom in turn), the mesh sorted
// the triangles along a Morton curve, and four of the gate's 22 runs spanned both legs.
TEST(Extrusion, FacesComeInCompactRuns) {
  // tests/golden/shapes/extrude_arch.pts: an arch of 6 segments ending in a point.
  const Points pointedArch{{0.6f, 0}, {1, 0}, {0.6f, 0.4f}, {1, 0.6f}, {0.3f, 0.7f}, {0.5f, 1},
                           {0, 0.75f}, {0, 1.1f}, {-0.2f, 0.95f}, {-0.5f, 1}, {-0.6f, 0.4f},
                           {-1, 0.6f}, {-0.8f, 0}, {-0.8f, 0}};
  // The sum of the runs' boxes' surfaces against the order before: the gate's 107 against
  // 216, the pointed arch's 72 against 116; the U's segments are large beside the depth, and
  // its runs gain least (164 against 194 here, 222 with the walls in the order made before:
  // the Morton curve's ties depend on the order it is given).
  const std::tuple<const Points&, double, std::size_t> cases[] = {
      {gateArch, 0.55, 0}, {pointedArch, 0.7, 1}, {uShape, 0.9, 1}};
  for (const auto& [strip, areaRatio, mixedRuns] : cases) {
    const MeshData data = extrudedStripMesh(strip);
    const TriangleMesh mesh(data, ShapeKind::extrude);
    // Kept in the order made (not sorted along a Morton curve).
    ASSERT_EQ(mesh.triangles().size(), data.triangles.size());
    for (std::size_t i = 0; i < data.triangles.size(); ++i) {
      for (int c = 0; c < 3; ++c) EXPECT_EQ(mesh.triangles()[i].vertex[c], data.triangles[i].vertex[c]);
    }
    const Runs runs = runsOf(mesh);
    const Runs before = runsOf(TriangleMesh(interleavedFaces(data), ShapeKind::extrude));
    EXPECT_LE(runs.count, (data.triangles.size() + 3) / 4 + 2);
    EXPECT_LE(runs.mixed, mixedRuns);
    EXPECT_LT(runs.totalArea, areaRatio * before.totalArea) << runs.totalArea << " " << before.totalArea;
  }
}

// The faces in their new order are the same triangles: every ray meets the prism at the same
// t, and (away from a tie between two triangles at their common edge, where the lowest index
// wins) at the same point with the same normal, bit for bit, as in the order they had before.
TEST(Extrusion, TheFacesOrderChangesNoHit) {
  const MeshData data = extrudedStripMesh(gateArch);
  const TriangleMesh mesh(data, ShapeKind::extrude);
  const TriangleMesh before(interleavedFaces(data), ShapeKind::extrude);
  std::mt19937_64 random(23);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto randomPoint = [&](double spread) {
    return Point3(1.6 * spread * unit(random), 0.2 + 1.4 * spread * unit(random),
                  1.5 + 2.0 * spread * unit(random));
  };
  int hits = 0;
  for (int i = 0; i < 40000; ++i) {
    // From outside towards a point in or about the prism, or from a point inside it.
    const Point3 origin = i % 4 == 3 ? randomPoint(0.5) : randomPoint(4.0);
    const Ray ray{origin, randomPoint(1.0) - origin};
    MeshHit a, b;
    const bool foundA = mesh.intersect(ray, 0.0, infinity, a);
    const bool foundB = before.intersect(ray, 0.0, infinity, b);
    ASSERT_EQ(foundA, foundB) << i;
    EXPECT_EQ(mesh.occludes(ray, 0.0, infinity), foundA) << i;
    if (!foundA) continue;
    ++hits;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.hit.t), std::bit_cast<std::uint64_t>(b.hit.t)) << i;
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.hit.point[k]), std::bit_cast<std::uint64_t>(b.hit.point[k])) << i;
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.hit.normal[k]), std::bit_cast<std::uint64_t>(b.hit.normal[k])) << i;
    }
  }
  EXPECT_GT(hits, 10000);
}

std::vector<std::size_t> refusedAt(const Points& points, const std::string& piece) {
  try {
    extrudedStripMesh(points);
    ADD_FAILURE() << "accepted; expected: " << piece;
  } catch (const ExtrusionError& error) {
    EXPECT_NE(std::string(error.what()).find(piece), std::string::npos) << error.what();
    return error.points();
  }
  return {};
}

TEST(Extrusion, StripsThatMakeNoSolidAreRefusedNamingThePoints) {
  refusedAt({{0, 0}, {1, 0}, {0, 1}}, "an even number of points, at least 4");
  refusedAt({{0, 0}, {1, 0}}, "an even number of points, at least 4");
  // The second waist's points swapped: segment 1 is a bow tie.
  Points swapped = uShape;
  std::swap(swapped[2], swapped[3]);
  EXPECT_EQ(refusedAt(swapped, "segment 1 (points 1 to 4) crosses itself")[0], 3u);
  // A triangle of collinear points: no area.
  refusedAt({{0, 0}, {1, 0}, {2, 0}, {2, 0}}, "segment 1 (points 1 to 4) has no area");
  // The strip turns back over itself: segment 2 wound the other way.
  refusedAt({{0, 0}, {0, 1}, {1, 0}, {1, 1}, {0.5, 0}, {0.5, 1}}, "is wound the other way");
  // A spiral whose last segment comes back onto the first: the outline meets itself.
  const Points spiral{{0, 0}, {0, -1}, {2, 0}, {3, -1}, {2, 2}, {3, 3}, {0, 2}, {-1, 3},
                      {0, 0.5}, {-1, -0.5}, {1, 0.5}, {1, -0.5}};
  refusedAt(spiral, "the strip's outline meets itself");
  // A middle waist pinched to a point: the outline touches itself there.
  refusedAt({{0, 0}, {0, 1}, {1, 0.5}, {1, 0.5}, {2, 0}, {2, 1}}, "outline");
}

TEST(Extrusion, NoAreaIsDecidedExactly) {
  // A segment that is a triangle (its second waist one point) with its corners on the line
  // y = x: exactly collinear, whatever the floats, so it has no area. One float step off the
  // line, it is a (thin) solid: no tolerance decides either way.
  const float a = 0.1f, b = 0.7f, c = 0.3f;
  refusedAt({{a, a}, {b, b}, {c, c}, {c, c}}, "segment 1 (points 1 to 4) has no area");
  const Points thin{{a, a}, {b, std::nextafter(b, 1.0f)}, {c, c}, {c, c}};
  const auto [volume, closed] = volumeAndClosed(extrudedStripMesh(thin));
  EXPECT_TRUE(closed);
  EXPECT_GT(volume, 0.0);
}

}  // namespace
}  // namespace hillray
