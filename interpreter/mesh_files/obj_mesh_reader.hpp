#pragma once
// Wavefront OBJ meshes: vertices (v), normals (vn) and faces (f), all groups and objects merged
// into one mesh, in file order. Everything else (comments, texture coordinates, o, g, s,
// usemtl, mtllib, l, p, curves) draws nothing and is skipped. Vertex data is float32 (parsed
// in double and rounded, as Hill's reader does: mesh_numbers.hpp), as POV-Ray stores meshes.
//
//   v x y z        optionally followed by w, or by r g b (vertex colours), which are ignored
//   vn x y z
//   f c1 c2 c3 ... each corner v, v/vt, v//vn or v/vt/vn; indices count from 1, a negative
//                  one counts back from the last vertex (or normal) before its line
//
// A face becomes triangles: a quad is split along its shorter diagonal, a larger polygon is a
// fan from its first corner. A triangle with a corner lacking a normal is flat. A statement
// ends at a line end (LF, CRLF or CR) or at a '#' that starts a word (a comment).
//
// Errors throw SourceError located in the file (line:column of the offending word or number)
// and keep the SourceFile alive: a malformed number or corner, an index of 0 or beyond the
// limits, a face of fewer than 3 corners, a count beyond the limits (mesh_limits.hpp). An
// index may name a vertex defined later in the file, so indices are checked against the
// whole file once it is read: a malformed line anywhere is reported before an index that is
// out of range.
//
// The text is parsed in chunks cut at line ends, on all cores (text_chunks.hpp); each chunk
// keeps its vertices, normals and faces, with indices it cannot resolve alone (negative ones)
// relative to its own counts; the merge places the chunks in order and fixes those up. The
// mesh and the errors are the same wherever the chunks are cut.

#include "grammar/diagnostic.hpp"
#include "interpreter/mesh_files/mesh_limits.hpp"
#include "interpreter/mesh_files/mesh_text.hpp"
#include "interpreter/mesh_files/text_chunks.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <filesystem>
#include <memory>

namespace hillray {

MeshData readObjMesh(const MeshText& text, const MeshChunking& chunking = {}, const MeshLimits& limits = {});
MeshData readObjMesh(std::shared_ptr<const SourceFile> file, const MeshChunking& chunking = {},
                     const MeshLimits& limits = {});

// Reads the file (MeshText::read: unlocated errors naming it) and parses it.
MeshData readObjMesh(const std::filesystem::path& path);

}  // namespace hillray
