#pragma once
// The OBJ reader hillray had before its own: tinyobjloader (bench/tinyobj_reference.cpp).

#include "render/shapes/triangle_mesh.hpp"

#include <filesystem>

namespace hillray::bench {

MeshData readObjMeshWithTinyobjloader(const std::filesystem::path& path);

}  // namespace hillray::bench
