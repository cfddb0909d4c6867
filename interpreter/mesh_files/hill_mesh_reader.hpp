#pragma once
// Hill's mesh format ("Computer Graphics Using OpenGL", ch. 6; ../shared/corpus/hill/PROVENANCE.md):
//
//     numVerts numNorms numFaces
//     x y z                          (numVerts times)
//     nx ny nz                       (numNorms times)
//     n  v0 .. v(n-1)  m0 .. m(n-1)  (numFaces times: n vertex indices, then n normal indices)
//
// Free-format whitespace (spaces, tabs, CR, LF), indices from 0. A face of n >= 3 corners is a
// planar convex polygon and becomes a fan of n - 2 triangles (v0, vi, vi+1). The normal index
// of each corner says which normal it uses, so per-face and per-vertex normals are the same
// thing here; TriangleMesh makes a triangle whose three normals agree flat.
//
// Errors throw SourceError located in the mesh file (line:column of the offending token, or of
// the end of the file for a truncated one) and keep its SourceFile (MeshText::sourceFile)
// alive. Text after the last face is not an error (Hill's reader stops reading there): it is
// reported as a warning into `warnings` when given.
//
// The counts in the header are checked against the limits (mesh_limits.hpp: vertices, normals,
// and faces, each of which makes at least one triangle) and against what the file can hold
// before anything is allocated: every number takes at least one byte and one separator, so a
// file of S bytes holds at most (S + 1) / 2 numbers; a header that claims more is an error,
// not an allocation. A face that would take the mesh past the triangle limit is an error at
// its corner count.
//
// The text is read in chunks on all cores (text_chunks.hpp): the tokens of each chunk are
// counted, which tells every chunk which of its tokens are coordinates and which face data;
// the chunks then parse the coordinates into place and the face numbers into an array, which
// one pass turns into faces, in order, with the checks above. The mesh, the errors and the
// warning are the same wherever the chunks are cut.

#include "grammar/diagnostic.hpp"
#include "interpreter/mesh_files/mesh_limits.hpp"
#include "interpreter/mesh_files/mesh_text.hpp"
#include "interpreter/mesh_files/text_chunks.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <memory>
#include <vector>

namespace hillray {

MeshData readHillMesh(const MeshText& text, std::vector<Diagnostic>* warnings = nullptr,
                      const MeshChunking& chunking = {}, const MeshLimits& limits = {});
MeshData readHillMesh(std::shared_ptr<const SourceFile> file, std::vector<Diagnostic>* warnings = nullptr,
                      const MeshChunking& chunking = {}, const MeshLimits& limits = {});

}  // namespace hillray
