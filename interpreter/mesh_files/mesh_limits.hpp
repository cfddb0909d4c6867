#pragma once
// Bounds on what one mesh file may make hillray allocate, so that no file (a 3 GB download, a
// header that lies, a face of a billion corners) exhausts the machine's memory. Each is far
// above what a real scene needs and is checked before the memory is spent: the file size
// before the file is read, the counts before an element beyond them is stored. Exceeding one
// is a located error (docs/language.md, Errors and warnings).

#include <cstddef>

namespace hillray::limits {

// Mesh files larger than this are refused before they are read (1 GiB: an OBJ of about
// 14 million triangles with normals, Hill's format of about 19 million).
inline constexpr std::size_t maxMeshFileBytes = std::size_t{1} << 30;

// Elements of one mesh. A triangle costs about 68 bytes once built (with its BVH), a vertex
// or normal 12, so a mesh at these limits takes about 1.9 GB.
inline constexpr std::size_t maxMeshVertices = 20'000'000;
inline constexpr std::size_t maxMeshNormals = 20'000'000;
inline constexpr std::size_t maxMeshTriangles = 20'000'000;

}  // namespace hillray::limits

namespace hillray {

// The element limits a reader applies: the ones above, or smaller ones in the tests (which
// cannot afford files at the real limits). The messages name the limit applied.
struct MeshLimits {
  std::size_t vertices = limits::maxMeshVertices;
  std::size_t normals = limits::maxMeshNormals;
  std::size_t triangles = limits::maxMeshTriangles;
};

}  // namespace hillray
