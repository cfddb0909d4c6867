// The OBJ reader hillray had before its own (interpreter/mesh_files/obj_mesh_reader.cpp):
// tinyobjloader, single-threaded, and its conversion to MeshData. Kept in the benchmark only,
// to time it against the chunked reader in the same run and to check both give the same mesh.

#include "bench/tinyobj_reference.hpp"

#include "grammar/diagnostic.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <tiny_obj_loader.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace hillray::bench {

namespace {
[[noreturn]] void fail(const std::string& name, const std::string& message) {
  Diagnostic d;
  d.severity = Severity::error;
  d.message = "cannot read the OBJ mesh '" + name + "': " + message;
  throw SourceError(std::move(d));
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

MeshData convert(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes,
                 const std::string& name) {
  MeshData mesh;
  static_assert(sizeof(tinyobj::real_t) == sizeof(float), "tinyobjloader built with float real_t");
  const std::size_t vertexCount = attrib.vertices.size() / 3;
  const std::size_t normalCount = attrib.normals.size() / 3;
  if (vertexCount > std::numeric_limits<std::uint32_t>::max() ||
      normalCount > std::size_t(std::numeric_limits<std::int32_t>::max()))
    fail(name, "too many vertices or normals");
  mesh.positions.resize(vertexCount);
  for (std::size_t i = 0; i < vertexCount; ++i)
    mesh.positions[i] = glm::vec3(attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]);
  mesh.normals.resize(normalCount);
  for (std::size_t i = 0; i < normalCount; ++i)
    mesh.normals[i] = glm::vec3(attrib.normals[3 * i], attrib.normals[3 * i + 1], attrib.normals[3 * i + 2]);

  std::size_t triangles = 0;
  for (const tinyobj::shape_t& shape : shapes)
    for (unsigned char n : shape.mesh.num_face_vertices)
      if (n >= 3) triangles += n - 2;
  mesh.triangles.reserve(triangles);

  for (const tinyobj::shape_t& shape : shapes) {
    const std::vector<tinyobj::index_t>& indices = shape.mesh.indices;
    std::size_t first = 0;
    for (std::size_t face = 0; face < shape.mesh.num_face_vertices.size(); ++face) {
      const std::size_t n = shape.mesh.num_face_vertices[face];
      if (first + n > indices.size()) fail(name, "tinyobjloader returned inconsistent face data");
      const std::string where = "face " + std::to_string(face + 1) +
                                (shape.name.empty() ? std::string() : " of '" + shape.name + "'");
      for (std::size_t c = 0; c < n; ++c) {
        const tinyobj::index_t& idx = indices[first + c];
        if (idx.vertex_index < 0 || std::size_t(idx.vertex_index) >= vertexCount)
          fail(name, where + " uses vertex " +
                         std::to_string(idx.vertex_index + 1) + ", but the file has " +
                         std::to_string(vertexCount) + " vertices");
        if (idx.normal_index >= 0 && std::size_t(idx.normal_index) >= normalCount)
          fail(name, where + " uses normal " +
                         std::to_string(idx.normal_index + 1) + ", but the file has " +
                         std::to_string(normalCount) + " normals");
      }
      // A fan over whatever tinyobjloader left (it triangulates; this is a fallback).
      for (std::size_t c = 1; c + 1 < n; ++c) {
        const tinyobj::index_t corner[3] = {indices[first], indices[first + c], indices[first + c + 1]};
        MeshData::Triangle t;
        bool smooth = true;
        for (int k = 0; k < 3; ++k) {
          t.vertex[k] = static_cast<std::uint32_t>(corner[k].vertex_index);
          t.normal[k] = corner[k].normal_index;
          if (corner[k].normal_index < 0) smooth = false;
        }
        if (!smooth) t.normal[0] = t.normal[1] = t.normal[2] = -1;
        mesh.triangles.push_back(t);
      }
      first += n;
    }
  }
  return mesh;
}

MeshData parse(std::istream& in, const std::string& name) {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warning, error;
  // No material reader: materials are not used, and a missing .mtl must not fail the mesh.
  const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warning, &error, &in,
                                   /*readMatFn=*/nullptr, /*triangulate=*/true, /*default_vcols_fallback=*/false);
  if (!ok) fail(name, error.empty() ? std::string("tinyobjloader failed") : trimmed(error));
  if (!error.empty() && attrib.vertices.empty() && shapes.empty()) fail(name, trimmed(error));
  return convert(attrib, shapes, name);
}

}  // namespace

MeshData readObjMeshWithTinyobjloader(const std::filesystem::path& path) {
  std::vector<char> buffer(1 << 20);
  std::ifstream in;
  in.rdbuf()->pubsetbuf(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  in.open(path, std::ios::binary);
  if (!in) fail(path.string(), "cannot open the file");
  return parse(in, path.string());
}

}  // namespace hillray::bench
