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
// the end of the file for a truncated one) and keep the SourceFile alive. Text after the last
// face is not an error (Hill's reader stops reading there): it is reported as a warning into
// `warnings` when given.
//
// The counts in the header are checked against what the file can hold before anything is
// reserved: every number takes at least one byte and one separator, so a file of S bytes holds
// at most (S + 1) / 2 numbers; a header that claims more is an error, not an allocation.

#include "grammar/diagnostic.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <memory>
#include <vector>

namespace hillray {

MeshData readHillMesh(std::shared_ptr<const SourceFile> file,
                      std::vector<Diagnostic>* warnings = nullptr);

}  // namespace hillray
