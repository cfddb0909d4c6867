#pragma once
// Wavefront OBJ meshes through tinyobjloader: faces triangulated, normals used where the file
// gives them (a triangle with a corner lacking a normal is flat), all groups and objects merged
// into one mesh; texture coordinates and materials are ignored. Vertex data is float32, as
// tinyobjloader's real_t is (and as POV-Ray stores meshes).
//
// Errors throw SourceError without a location; the message names the file and carries
// tinyobjloader's own message (which usually includes the line number).

#include "grammar/diagnostic.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <filesystem>
#include <string>

namespace hillray {

MeshData readObjMesh(const std::filesystem::path& path);

// The same from text already in memory; `name` is used in messages only.
MeshData readObjMeshFromText(const std::string& text, const std::string& name);

}  // namespace hillray
