#pragma once
// A triangle mesh: float32 vertex data as POV-Ray stores it (source/core/shape/mesh.cpp), an
// accelerator over small groups of its triangles, built once in object space over those very
// arrays (render/accel/triangle_accelerator.hpp: Embree's BVH, embree_triangles.hpp, or for a
// small mesh a flat list of the groups' boxes, triangle_run_list.hpp), and the watertight
// ray-triangle test of Woop, Benthin and Wald ("Watertight Ray/Triangle Intersection", JCGT
// 2013), as pbrt-v4 does it, in double: the accelerator finds the groups a ray can meet, this
// test decides every triangle in them, so the nearest hit is exactly the one testing every
// triangle finds, and hit points keep their error bounds.
//
// Build-time rules (POV-Ray's, docs/povray-reference.md 6.4):
// - normals are normalised; a zero-length normal counts as absent;
// - a triangle is smooth when all three corners have a normal and the three are not all
//   equal (POV-Ray's test: squared difference < 1e-10); otherwise it is flat;
// - degenerate triangles (zero cross product of the edges, computed in double from the
//   float vertices: exactly collinear or coincident corners) are dropped.
// The geometric normal is made to agree with the file's normals: where a triangle has
// normals, its corners 1 and 2 are swapped if the winding disagrees with the sum of its
// normals. A triangle without normals keeps its winding: normal = (p1 - p0) x (p2 - p0).

#include "render/accel/triangle_accelerator.hpp"
#include "render/shapes/shape.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hillray {

struct MeshData {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  struct Triangle {
    std::uint32_t vertex[3];
    std::int32_t normal[3];  // -1: no normal: flat
  };
  std::vector<Triangle> triangles;
};

// A hit with everything the mesh knows about it.
struct MeshHit {
  ShapeHit hit;                 // as Shape::intersect fills it (normal = shading normal)
  Vec3 geometricNormal{0.0};    // unit normal of the triangle's plane, oriented as above
  double barycentric[3] = {};   // weights of the triangle's corners 0, 1, 2
  std::uint32_t triangle = 0;   // index into triangles()
};

class TriangleMesh final : public Shape {
 public:
  // Throws std::invalid_argument if an index is out of range (the readers check indices
  // with located errors first; this is the last line of defence), or unless `kind` is mesh,
  // teapot or extrude.
  // `accelerator`: which member of the accelerators' family (triangle_accelerator.hpp) finds
  // the groups a ray meets; by the mesh's size unless a test asks for one.
  explicit TriangleMesh(MeshData data, ShapeKind kind = ShapeKind::mesh,
                        TriangleAcceleratorChoice accelerator = TriangleAcceleratorChoice::bySize);

  bool intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const override;
  bool intersect(const Ray& ray, double tMin, double tMax, MeshHit& hit) const;
  bool occludes(const Ray& ray, double tMin, double tMax) const override;
  // Through the accelerator's packets (EmbreeTriangles::nearestPacket: Embree's), each ray
  // with its own exact tests: bit for bit intersect() ray by ray.
  std::uint32_t intersectPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                std::uint32_t lanes, std::span<ShapeHit> hits) const override;
  // Through the accelerator's occlusion packets (EmbreeTriangles::anyPacket: Embree's), each
  // ray with its own exact tests: occludes() ray by ray.
  std::uint32_t occludesPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                               std::uint32_t lanes) const override;
  Bounds3 objectBounds() const override { return bounds_; }

  std::size_t triangleCount() const { return triangles_.size(); }
  std::size_t droppedTriangleCount() const { return dropped_; }
  // Heap bytes of the vertex, normal and triangle arrays (capacity, not size) and of the
  // accelerator (Embree's structure as its memory monitor counted it, or the run list's boxes).
  std::size_t memoryBytes() const;

  // The data after the build: normals normalised, degenerate triangles gone, triangles in the
  // order given (unless it is not spatial: then along a Morton curve, embree_triangles.hpp),
  // corners possibly swapped, flat triangles with all normal indices -1. The POV-Ray exporter
  // can write these as they are (mesh2 with float-exact values).
  const std::vector<glm::vec3>& positions() const { return positions_; }
  const std::vector<glm::vec3>& normals() const { return normals_; }
  const std::vector<MeshData::Triangle>& triangles() const { return triangles_; }
  const TriangleAccelerator& accelerator() const { return accelerator_; }
  bool tracedByEmbree() const { return std::holds_alternative<EmbreeTriangles>(accelerator_); }
  // The accelerator's groups of triangles and its margin (either member's).
  std::size_t groupCount() const;
  double margin() const;

  // The watertight test of one triangle, without the BVH (tests use it as brute force).
  bool intersectTriangle(std::uint32_t triangle, const Ray& ray, double tMin, double tMax,
                         MeshHit& hit) const;

 private:
  struct RayPrecomputation;
  struct SharedRun;
  class RayTest;
  class PacketTest;
  bool testTriangle(std::uint32_t triangle, const RayPrecomputation& r, double tMin, double tMax,
                    double& t, double b[3]) const;
  static bool closedEdges(const RayPrecomputation& r, const Vec3 p[3], double e0, double e1, double e2);
  // The hit at t with barycentric coordinates b: the shape's part, or all of it.
  void fillHit(std::uint32_t triangle, double t, const double b[3], ShapeHit& hit) const;
  void fillHit(std::uint32_t triangle, double t, const double b[3], MeshHit& hit) const;

  std::vector<glm::vec3> positions_;
  std::vector<glm::vec3> normals_;
  std::vector<MeshData::Triangle> triangles_;
  TriangleAccelerator accelerator_;
  Bounds3 bounds_;
  double largestCoordinate_ = 0.0;  // max |coordinate| of the triangles' vertices
  std::size_t dropped_ = 0;
};

}  // namespace hillray
