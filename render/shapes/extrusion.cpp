#include "render/shapes/extrusion.hpp"

#include "render/shapes/exact_sign.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <span>
#include <stdexcept>
#include <utility>

namespace hillray {
namespace {

using Point2 = glm::dvec2;  // a float point, exactly

// The sign of the signed area of the triangle abc (positive: counter-clockwise), exactly.
int orientation(const Point2& a, const Point2& b, const Point2& c) {
  return exact::signOfSumOfProducts<6>({{{a.x, b.y}, {-a.y, b.x}, {b.x, c.y}, {-b.y, c.x},
                                         {c.x, a.y}, {-c.y, a.x}}});
}

// The sign of the signed area of the quadrilateral v0 v1 v2 v3 (the shoelace sum), exactly.
int orientation(const std::array<Point2, 4>& v) {
  std::array<std::array<double, 2>, 8> products{};
  for (int k = 0; k < 4; ++k) {
    const Point2& p = v[k];
    const Point2& q = v[(k + 1) % 4];
    products[2 * k] = {p.x, q.y};
    products[2 * k + 1] = {-q.x, p.y};
  }
  return exact::signOfSumOfProducts<8>(products);
}

// p, collinear with a and b, lies on the closed segment ab.
bool withinSegment(const Point2& a, const Point2& b, const Point2& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// The closed segments ab and cd have a point in common.
bool segmentsMeet(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int abc = orientation(a, b, c), abd = orientation(a, b, d);
  const int cda = orientation(c, d, a), cdb = orientation(c, d, b);
  if (abc * abd < 0 && cda * cdb < 0) return true;
  return (abc == 0 && withinSegment(a, b, c)) || (abd == 0 && withinSegment(a, b, d)) ||
         (cda == 0 && withinSegment(c, d, a)) || (cdb == 0 && withinSegment(c, d, b));
}

std::string pointName(std::size_t index) { return "point " + std::to_string(index + 1); }

// A face's piece, never split between the mesh's runs: a segment's one or two triangles on an
// end face, or a wall rectangle's two.
class Piece {
 public:
  static constexpr std::size_t capacity = 2;
  void add(const MeshData::Triangle& triangle) {
    if (count_ == capacity) throw std::logic_error("internal: an extrusion's piece holds at most two triangles");
    triangles_[count_++] = triangle;
  }
  std::span<const MeshData::Triangle> triangles() const { return {triangles_.data(), count_}; }

 private:
  std::array<MeshData::Triangle, capacity> triangles_{};
  std::size_t count_ = 0;
};

// Neighbouring pieces of one face, consecutive in the mesh: one of its runs of triangles
// (render/accel/embree_triangles.hpp) when full, at most groupSize triangles.
class Chunk {
 public:
  static constexpr std::size_t capacity = EmbreeTriangles::groupSize;
  static_assert(Piece::capacity <= capacity, "a piece fits in an empty chunk");
  bool fits(const Piece& piece) const { return count_ + piece.triangles().size() <= capacity; }
  void add(const Piece& piece) {
    if (!fits(piece)) throw std::logic_error("internal: an extrusion's chunk overflows");
    for (const MeshData::Triangle& triangle : piece.triangles()) triangles_[count_++] = triangle;
  }
  bool full() const { return count_ == capacity; }
  void appendTo(std::vector<MeshData::Triangle>& triangles) const {
    triangles.insert(triangles.end(), triangles_.begin(), triangles_.begin() + std::ptrdiff_t(count_));
  }

 private:
  std::array<MeshData::Triangle, capacity> triangles_{};
  std::size_t count_ = 0;
};

// A closed polygon through some of the strip's points, each corner named by its index, with
// corners that repeat their predecessor's position dropped.
std::vector<std::size_t> withoutRepeats(const std::vector<std::size_t>& corners,
                                        const std::vector<Point2>& p) {
  std::vector<std::size_t> kept;
  for (const std::size_t corner : corners) {
    if (kept.empty() || p[kept.back()] != p[corner]) kept.push_back(corner);
  }
  while (kept.size() > 1 && p[kept.back()] == p[kept.front()]) kept.pop_back();
  return kept;
}

// Checks the segments (each simple, of non-zero area, all wound alike) and returns their
// common winding, +1 or -1, with each segment's corners as withoutRepeats leaves them.
int checkSegments(const std::vector<Point2>& p, std::vector<std::vector<std::size_t>>& segments) {
  const std::size_t waists = p.size() / 2;
  int winding = 0;
  for (std::size_t i = 0; i + 1 < waists; ++i) {
    const std::vector<std::size_t> written{2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1};
    const std::vector<std::size_t> reportAt{2 * i + 3, 2 * i, 2 * i + 1, 2 * i + 2};
    const std::string name = "segment " + std::to_string(i + 1) + " (points " +
                             std::to_string(2 * i + 1) + " to " + std::to_string(2 * i + 4) + ")";
    std::vector<std::size_t> corners = withoutRepeats(written, p);
    int sign = 0;
    if (corners.size() == 4) {
      sign = orientation({p[corners[0]], p[corners[1]], p[corners[2]], p[corners[3]]});
      if (segmentsMeet(p[corners[0]], p[corners[1]], p[corners[2]], p[corners[3]]) ||
          segmentsMeet(p[corners[1]], p[corners[2]], p[corners[3]], p[corners[0]])) {
        throw ExtrusionError(name + " crosses itself: its sides or its waists meet (is a waist's "
                             "pair of points swapped?)", reportAt);
      }
    } else if (corners.size() == 3) {
      sign = orientation(p[corners[0]], p[corners[1]], p[corners[2]]);
    }
    if (sign == 0) throw ExtrusionError(name + " has no area", reportAt);
    if (winding == 0) {
      winding = sign;
    } else if (sign != winding) {
      throw ExtrusionError(name + " is wound the other way from segment 1: the strip folds "
                           "back over itself", reportAt);
    }
    segments.push_back(std::move(corners));
  }
  return winding;
}

// Checks that the outline (corners as withoutRepeats leaves them) is a simple polygon: no two
// edges meet but neighbours at their common corner, and no corner turns straight back.
void checkOutline(const std::vector<Point2>& p, const std::vector<std::size_t>& outline) {
  const std::size_t n = outline.size();
  if (n < 3) throw ExtrusionError("the strip encloses no area", {outline.empty() ? 0 : outline[0]});
  const auto corner = [&](std::size_t j) -> const Point2& { return p[outline[j % n]]; };
  // Neighbouring edges u v and v w meet only at v unless they overlap along a line.
  for (std::size_t j = 0; j < n; ++j) {
    const Point2 &u = corner(j), &v = corner(j + 1), &w = corner(j + 2);
    if (orientation(u, v, w) == 0 && (withinSegment(u, v, w) || withinSegment(v, w, u))) {
      throw ExtrusionError("the strip's outline turns straight back on itself at " +
                               pointName(outline[(j + 1) % n]),
                           {outline[(j + 1) % n], outline[j], outline[(j + 2) % n]});
    }
  }
  // Every other pair of edges: apart. Edges sorted by their lowest x; a pair is tested only
  // when their x ranges overlap.
  struct Edge {
    std::size_t j;  // from corner j to corner j + 1
    double lowX, highX, lowY, highY;
  };
  std::vector<Edge> edges;
  for (std::size_t j = 0; j < n; ++j) {
    const Point2 &a = corner(j), &b = corner(j + 1);
    edges.push_back({j, std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y),
                     std::max(a.y, b.y)});
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) {
    return a.lowX < b.lowX || (a.lowX == b.lowX && a.j < b.j);
  });
  for (std::size_t e = 0; e < edges.size(); ++e) {
    for (std::size_t f = e + 1; f < edges.size() && edges[f].lowX <= edges[e].highX; ++f) {
      const Edge& a = edges[e];
      const Edge& b = edges[f];
      if (a.highY < b.lowY || b.highY < a.lowY) continue;
      const std::size_t gap = (std::max(a.j, b.j) - std::min(a.j, b.j));
      if (gap == 1 || gap == n - 1) continue;  // neighbours: checked above
      if (!segmentsMeet(corner(a.j), corner(a.j + 1), corner(b.j), corner(b.j + 1))) continue;
      std::vector<std::size_t> points{outline[a.j], outline[(a.j + 1) % n], outline[b.j],
                                      outline[(b.j + 1) % n]};
      std::vector<std::size_t> ordered = points;
      std::sort(ordered.begin(), ordered.end());
      points.insert(points.begin(), ordered.back());
      // The message first: the points are moved into the error after.
      const std::string message = "the strip's outline meets itself: the edge from " +
                                  pointName(points[1]) + " to " + pointName(points[2]) +
                                  " and the edge from " + pointName(points[3]) + " to " +
                                  pointName(points[4]) + " have a point in common";
      throw ExtrusionError(message, std::move(points));
    }
  }
}

}  // namespace

MeshData extrudedStripMesh(std::span<const glm::vec2> points) {
  if (points.size() < 4 || points.size() % 2 != 0) {
    throw ExtrusionError("a strip needs an even number of points, at least 4 (two waists), not " +
                             std::to_string(points.size()),
                         {});
  }
  std::vector<Point2> p;
  p.reserve(points.size());
  for (const glm::vec2& point : points) p.emplace_back(point.x, point.y);

  std::vector<std::vector<std::size_t>> segments;
  const int winding = checkSegments(p, segments);
  // The outline: one side forwards, the other back.
  std::vector<std::size_t> outline;
  for (std::size_t i = 0; i < p.size(); i += 2) outline.push_back(i);
  for (std::size_t i = p.size(); i >= 2; i -= 2) outline.push_back(i - 1);
  outline = withoutRepeats(outline, p);
  checkOutline(p, outline);
  // The segments' winding numbers add up to the outline's, which is +-1 inside it: the same.

  // One pair of vertices (z = 0 and z = depth) per distinct position.
  MeshData mesh;
  std::map<std::pair<double, double>, std::uint32_t> vertexOf;
  std::vector<std::uint32_t> bottom(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto [found, added] =
        vertexOf.try_emplace({p[i].x, p[i].y}, static_cast<std::uint32_t>(mesh.positions.size()));
    if (added) {
      mesh.positions.emplace_back(points[i].x, points[i].y, 0.0f);
      mesh.positions.emplace_back(points[i].x, points[i].y, extrusionDepth);
    }
    bottom[i] = found->second;
  }
  const auto top = [&](std::size_t i) { return bottom[i] + 1; };
  // Each segment's triangles, their 2-D corners a b c wound as the outline (outward on the top
  // face, and on the bottom one when reversed).
  std::vector<std::vector<std::array<std::size_t, 3>>> segmentTriangles;
  const auto addFaces = [&](std::size_t a, std::size_t b, std::size_t c) {
    if (orientation(p[a], p[b], p[c]) != winding) {
      throw ExtrusionError("internal: a segment's triangle is not wound as the strip",
                           {std::max({a, b, c})});
    }
    segmentTriangles.back().push_back({a, b, c});
  };
  for (const std::vector<std::size_t>& s : segments) {
    segmentTriangles.emplace_back();
    if (s.size() == 3) {
      addFaces(s[0], s[1], s[2]);
    } else if (orientation(p[s[0]], p[s[1]], p[s[2]]) == winding &&
               orientation(p[s[2]], p[s[3]], p[s[0]]) == winding) {
      // The diagonal s0 s2 lies inside (a simple quadrilateral has at most one corner that
      // is reflex or straight, and then the other diagonal does).
      addFaces(s[0], s[1], s[2]);
      addFaces(s[0], s[2], s[3]);
    } else {
      addFaces(s[1], s[2], s[3]);
      addFaces(s[1], s[3], s[0]);
    }
  }
  // The faces in pieces: each segment's triangles on the top face and on the bottom face
  // (outward: the bottom's reversed), and each wall rectangle's two: the rectangle over the
  // outline edge u v, (u, 0) (v, 0) (v, depth) and (u, depth), faces to the right of u -> v,
  // which is out of a counter-clockwise outline.
  const auto triangle = [](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    return MeshData::Triangle{{a, b, c}, {-1, -1, -1}};
  };
  std::vector<Piece> topPieces, bottomPieces, wallPieces;
  for (const auto& triangles : segmentTriangles) {
    Piece& onTop = topPieces.emplace_back();
    Piece& onBottom = bottomPieces.emplace_back();
    for (const auto& [a, b, c] : triangles) {
      onTop.add(winding > 0 ? triangle(top(a), top(b), top(c)) : triangle(top(a), top(c), top(b)));
      onBottom.add(winding > 0 ? triangle(bottom[a], bottom[c], bottom[b])
                               : triangle(bottom[a], bottom[b], bottom[c]));
    }
  }
  // Along the outline from the second side's first corner (P(n-1), or the one after the point
  // of a pointed end), so that the last wall, whose chunk may not be full, is at the strip's
  // end, beside the end faces' chunks that may not be full (the last segments').
  const std::size_t first =
      std::size_t(std::find_if(outline.begin(), outline.end(), [](std::size_t i) { return i % 2 == 1; }) -
                  outline.begin()) % outline.size();
  for (std::size_t k = 0; k < outline.size(); ++k) {
    const std::size_t j = (first + k) % outline.size();
    const std::size_t u = outline[j], v = outline[(j + 1) % outline.size()];
    Piece& wall = wallPieces.emplace_back();
    if (winding > 0) {
      wall.add(triangle(bottom[u], bottom[v], top(v)));
      wall.add(triangle(bottom[u], top(v), top(u)));
    } else {
      wall.add(triangle(bottom[u], top(v), bottom[v]));
      wall.add(triangle(bottom[u], top(u), top(v)));
    }
  }
  // The order makes the mesh's runs of consecutive triangles (its groups for Embree, four at a
  // time: render/accel/embree_triangles.hpp) compact. Each face's pieces along the strip (or
  // the outline) are packed into chunks of up to four triangles, a piece never split: two
  // neighbouring segments of one end face, or two neighbouring wall rectangles. The full
  // chunks come first, so each is one run whatever the mesh's cutting of runs decides, then
  // the few that are not full (where a segment is a triangle, or a face's count is odd), the
  // top's and the bottom's of the same segments side by side. (Each segment's top and bottom
  // in turn gave runs that spanned the depth; the mesh then sorted them along a Morton curve,
  // whose runs jumped across the strip: a ray of examples/course_shapes.sdl met 2.5 times as
  // many.)
  // Each chunk holds at least one piece: a new one is opened only for a piece that does not fit.
  const auto chunksOf = [](const std::vector<Piece>& pieces) {
    std::vector<Chunk> chunks;
    for (const Piece& piece : pieces) {
      if (chunks.empty() || !chunks.back().fits(piece)) chunks.emplace_back();
      chunks.back().add(piece);
    }
    return chunks;
  };
  std::vector<Chunk> partial;
  const auto addChunks = [&](const std::vector<Chunk>& chunks, bool backwards) {
    std::vector<const Chunk*> notFull;
    for (const Chunk& chunk : chunks) {
      if (chunk.full()) {
        chunk.appendTo(mesh.triangles);
      } else {
        notFull.push_back(&chunk);
      }
    }
    if (backwards) std::reverse(notFull.begin(), notFull.end());
    for (const Chunk* chunk : notFull) partial.push_back(*chunk);
  };
  addChunks(chunksOf(topPieces), false);
  addChunks(chunksOf(bottomPieces), true);
  addChunks(chunksOf(wallPieces), false);
  for (const Chunk& chunk : partial) chunk.appendTo(mesh.triangles);
  return mesh;
}

std::shared_ptr<const TriangleMesh> makeExtrusion(std::span<const glm::vec2> points) {
  return std::make_shared<const TriangleMesh>(extrudedStripMesh(points), ShapeKind::extrude);
}

}  // namespace hillray
