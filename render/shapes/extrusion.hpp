#pragma once
// Hill's extruded quad-strip (book, section 6.4; the course code's `extrude FILE`): points
// P0 .. P(n-1) in the plane z = 0, taken in pairs (P0 P1), (P2 P3), ... as the waists of a
// strip of quadrilaterals, segment i being P(2i) P(2i+2) P(2i+3) P(2i+1); the strip swept
// along (0, 0, 3) into a closed prism. Its surface: per segment, the strip's quadrilateral at
// z = 0 and at z = 3 and the walls swept by its two sides (P(2i) P(2i+2) and P(2i+1) P(2i+3)),
// and the walls swept by the first and last waists: n/2 - 1 segments of four quadrilaterals,
// plus two end faces.
//
// The solid is the prism over the strip's outline, the polygon P0 P2 P4 .. P(n-2) P(n-1)
// P(n-3) .. P3 P1. It is built when that is a solid, decided exactly (render/shapes/
// exact_sign.hpp) on the single-precision points:
//   - the outline is a simple polygon: no two edges meet but neighbours at their common
//     corner (a waist at either end may be a single point: a pointed end), and it encloses
//     an area;
//   - each segment is a simple quadrilateral (or, where two of its corners coincide, a
//     triangle) of non-zero area, and all are wound the same way.
// Then the segments tile the outline without overlap (their winding numbers add up to the
// outline's), so the quadrilaterals above are exactly the prism's boundary. Either winding of
// the strip is accepted: the faces are turned so their normals point out of the solid.
//
// It is a TriangleMesh of kind `extrude` (float32 vertices, as meshes are stored; the mesh's
// watertight test, so no ray slips between two faces that share an edge). Every face is
// planar; each quadrilateral is split along a diagonal inside it (the segments need not be
// convex, nor the solid). The triangles come in chunks of four along the strip, each of one
// face (two neighbouring segments of an end face, two neighbouring walls), those that are not
// full last, so that the mesh's runs of four consecutive triangles are compact (extrusion.cpp).

#include "render/shapes/triangle_mesh.hpp"

#include <glm/vec2.hpp>

#include <cstddef>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace hillray {

// The sweep of the course code: along +z by this much.
inline constexpr float extrusionDepth = 3.0f;

// Why a strip is no solid, and the points (indices into the strip's points, the first the one
// to report it at) it concerns. The message names points as "point N", counting from 1.
class ExtrusionError : public std::invalid_argument {
 public:
  ExtrusionError(const std::string& message, std::vector<std::size_t> points)
      : std::invalid_argument(message), points_(std::move(points)) {}
  const std::vector<std::size_t>& points() const { return points_; }

 private:
  std::vector<std::size_t> points_;
};

// The extruded strip's faces as triangles (flat: no normals), outward. Throws ExtrusionError
// as above, also for fewer than 4 points or an odd count.
MeshData extrudedStripMesh(std::span<const glm::vec2> points);

// The strip as a shape of kind `extrude`.
std::shared_ptr<const TriangleMesh> makeExtrusion(std::span<const glm::vec2> points);

}  // namespace hillray
