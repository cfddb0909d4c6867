// The mesh-file targets. Each reads the bytes twice, in one chunk and cut into many small
// chunks at places the bytes choose, and requires the same mesh or the same error and
// warnings (the readers promise it: text_chunks.hpp); then builds the TriangleMesh as
// `mesh FILE` does and traces a few rays through it, requiring the BVH to find what testing
// every triangle finds.

#include "fuzz/diagnostic_checks.hpp"
#include "fuzz/fuzz_target.hpp"
#include "interpreter/mesh_files/hill_mesh_reader.hpp"
#include "interpreter/mesh_files/obj_mesh_reader.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <cmath>
#include <cstring>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <typeinfo>
#include <vector>

namespace hillray::fuzz {
namespace {

enum class MeshFormat { hill, obj };

struct Outcome {
  std::optional<MeshData> mesh;
  std::string error;  // location, message and notes of the error, when there is one
  std::vector<std::string> warnings;
};

std::string describe(const Diagnostic& d) {
  std::string text = std::to_string(d.location.line) + ":" + std::to_string(d.location.column) + ": " + d.message;
  for (const std::string& note : d.notes) text += " [" + note + "]";
  return text;
}

Outcome read(MeshFormat format, const std::shared_ptr<const SourceFile>& file, const MeshChunking& chunking) {
  Outcome outcome;
  std::vector<Diagnostic> warnings;
  try {
    outcome.mesh = format == MeshFormat::obj ? readObjMesh(file, chunking) : readHillMesh(file, &warnings, chunking);
  } catch (const SourceError& error) {
    checkDiagnostic(error.diagnostic(), "mesh reader");
    outcome.error = describe(error.diagnostic());
  } catch (const std::exception& error) {
    fail(std::string("the mesh reader threw ") + typeid(error).name() + " instead of a SourceError: " + error.what());
  }
  for (const Diagnostic& warning : warnings) {
    checkDiagnostic(warning, "mesh reader warning");
    outcome.warnings.push_back(describe(warning));
  }
  return outcome;
}

template <typename T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool same(const Outcome& a, const Outcome& b) {
  if (a.error != b.error || a.warnings != b.warnings || a.mesh.has_value() != b.mesh.has_value()) return false;
  if (!a.mesh) return true;
  return sameBytes(a.mesh->positions, b.mesh->positions) && sameBytes(a.mesh->normals, b.mesh->normals) &&
         a.mesh->triangles.size() == b.mesh->triangles.size() &&
         (a.mesh->triangles.empty() || std::memcmp(a.mesh->triangles.data(), b.mesh->triangles.data(),
                                                   a.mesh->triangles.size() * sizeof(MeshData::Triangle)) == 0);
}

std::string summary(const Outcome& outcome) {
  if (!outcome.mesh) return "error " + outcome.error;
  return std::to_string(outcome.mesh->positions.size()) + " vertices, " +
         std::to_string(outcome.mesh->normals.size()) + " normals, " +
         std::to_string(outcome.mesh->triangles.size()) + " triangles, " +
         std::to_string(outcome.warnings.size()) + " warnings";
}

// Cuts every `step` bytes, `step` from 1 to 64 as the bytes choose (FNV-1a), at most 256
// chunks: small chunks put boundaries inside numbers, words and line ends.
MeshChunking smallChunks(std::string_view text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : text) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  std::size_t step = 1 + hash % 64;
  if (text.size() / step > 256) step = text.size() / 256 + 1;
  MeshChunking chunking;
  chunking.threads = 1;
  for (std::size_t cut = step; cut < text.size(); cut += step) chunking.cuts.push_back(cut);
  return chunking;
}

// The nearest hit, through the BVH and by testing every triangle, must agree.
void traceRays(const TriangleMesh& mesh) {
  const Bounds3 bounds = mesh.objectBounds();
  if (mesh.triangleCount() == 0 || bounds.empty()) return;
  const Vec3 extent = bounds.upper - bounds.lower;
  const double reach = 2.0 * std::max({extent.x, extent.y, extent.z}) + 1.0;
  if (!std::isfinite(reach)) return;
  const Vec3 directions[] = {{1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0.48, 0.6, -0.64}, {-0.36, 0.48, 0.8}};
  for (const Vec3& direction : directions) {
    const Ray ray{bounds.centre() - reach * direction, direction};
    MeshHit throughBvh;
    const bool hit = mesh.intersect(ray, 0.0, infinity, throughBvh);
    double nearest = infinity;
    for (std::uint32_t t = 0; t < mesh.triangleCount(); ++t) {
      MeshHit one;
      if (mesh.intersectTriangle(t, ray, 0.0, nearest, one)) nearest = one.hit.t;
    }
    if (hit != (nearest < infinity) || (hit && throughBvh.hit.t != nearest)) {
      fail("mesh: the BVH finds " + (hit ? "t = " + std::to_string(throughBvh.hit.t) : std::string("no hit")) +
           ", testing every triangle finds " +
           (nearest < infinity ? "t = " + std::to_string(nearest) : std::string("no hit")));
    }
    if (hit && !(std::isfinite(throughBvh.hit.normal.x) && std::isfinite(throughBvh.hit.normal.y) &&
                 std::isfinite(throughBvh.hit.normal.z))) {
      fail("mesh: a hit's normal is not finite");
    }
  }
}

void runMesh(MeshFormat format, Bytes input) {
  auto file = std::make_shared<SourceFile>();
  file->name = format == MeshFormat::obj ? "fuzz.obj" : "fuzz.3vn";
  file->text.assign(reinterpret_cast<const char*>(input.data()), input.size());
  MeshChunking whole;
  whole.threads = 1;
  const Outcome inOne = read(format, file, whole);
  const Outcome inChunks = read(format, file, smallChunks(file->text));
  if (!same(inOne, inChunks)) {
    fail("mesh: read in one chunk: " + summary(inOne) + "; in small chunks: " + summary(inChunks));
  }
  if (!inOne.mesh) return;
  std::unique_ptr<TriangleMesh> mesh;
  try {
    mesh = std::make_unique<TriangleMesh>(*inOne.mesh);
  } catch (const std::exception& error) {
    fail(std::string("building the mesh threw ") + typeid(error).name() + ": " + error.what());
  }
  traceRays(*mesh);
}

}  // namespace

void runHillMesh(Bytes input) { runMesh(MeshFormat::hill, input); }
void runObjMesh(Bytes input) { runMesh(MeshFormat::obj, input); }

}  // namespace hillray::fuzz
