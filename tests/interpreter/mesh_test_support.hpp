#pragma once
// What reading a mesh text gives (the mesh, or the error, and the warnings) in a form the
// tests compare exactly: the readers must give the same wherever the chunks are cut.

#include "interpreter/mesh_files/hill_mesh_reader.hpp"
#include "interpreter/mesh_files/obj_mesh_reader.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace hillray::testing_support {

inline std::shared_ptr<const SourceFile> meshText(std::string text, std::string name) {
  auto f = std::make_shared<SourceFile>();
  f->name = std::move(name);
  f->text = std::move(text);
  return f;
}

inline std::string describe(const Diagnostic& d) {
  std::string s = std::to_string(d.location.line) + ":" + std::to_string(d.location.column) + ": " + d.message;
  for (const std::string& note : d.notes) s += " [" + note + "]";
  return s;
}

struct MeshOutcome {
  bool ok = false;
  MeshData mesh;
  std::string error;  // describe() of the error
  std::vector<std::string> warnings;
};

enum class MeshFormatUnderTest { obj, hill };

inline MeshOutcome readMeshText(MeshFormatUnderTest format, const std::string& text, const MeshChunking& chunking = {},
                                const MeshLimits& limits = {}) {
  MeshOutcome out;
  std::vector<Diagnostic> warnings;
  try {
    const auto file = meshText(text, format == MeshFormatUnderTest::obj ? "test.obj" : "test.3vn");
    out.mesh = format == MeshFormatUnderTest::obj ? readObjMesh(file, chunking, limits)
                                                  : readHillMesh(file, &warnings, chunking, limits);
    out.ok = true;
  } catch (const SourceError& e) {
    out.error = describe(e.diagnostic());
    if (!e.diagnostic().location.file) out.error += " (no file)";
  }
  for (const Diagnostic& w : warnings) out.warnings.push_back(describe(w));
  return out;
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

inline bool sameMesh(const MeshData& a, const MeshData& b) {
  return sameBytes(a.positions, b.positions) && sameBytes(a.normals, b.normals) && sameBytes(a.triangles, b.triangles);
}

inline ::testing::AssertionResult sameOutcome(const MeshOutcome& expected, const MeshOutcome& got) {
  if (expected.ok != got.ok || expected.error != got.error)
    return ::testing::AssertionFailure() << "expected " << (expected.ok ? "a mesh" : expected.error) << ", got "
                                         << (got.ok ? "a mesh" : got.error);
  if (expected.warnings != got.warnings) return ::testing::AssertionFailure() << "the warnings differ";
  if (expected.ok && !sameMesh(expected.mesh, got.mesh)) return ::testing::AssertionFailure() << "the meshes differ";
  return ::testing::AssertionSuccess();
}

inline MeshChunking cutsAt(std::vector<std::size_t> cuts, unsigned threads = 2) {
  MeshChunking chunking;
  chunking.cuts = std::move(cuts);
  chunking.threads = threads;
  return chunking;
}

}  // namespace hillray::testing_support
