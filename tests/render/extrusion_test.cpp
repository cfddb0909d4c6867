// The extruded quad-strip: a closed, outward prism over the strip's outline for either winding
// and a pointed end; strips that make no solid are refused, naming the points, decided exactly.
#include "render/shapes/extrusion.hpp"

#include "render/shapes/exact_sign.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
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
