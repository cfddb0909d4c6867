// Loading large meshes: a 1,000,000-triangle OBJ through readObjMesh (tinyobjloader) and the
// TriangleMesh build (BVH), and a Hill-format file of the same grid through readHillMesh.
// The files are generated once, in the system temporary directory, and removed at exit.
//
//   build/bench/mesh_load_bench --benchmark_min_time=1

#include "interpreter/mesh_files/hill_mesh_reader.hpp"
#include "interpreter/mesh_files/obj_mesh_reader.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using namespace hillray;

// A 1000 x 500 quad grid (501,501 vertices, 1,000,000 triangles) on a gentle wave, with
// per-vertex normals, so the files look like a scanned surface.
constexpr int gridX = 1000, gridY = 500;

struct GridVertex {
  double x, y, z, nx, ny, nz;
};
GridVertex gridVertex(int i, int j) {
  const double x = i * 0.01, y = j * 0.01, z = 0.05 * std::sin(3.0 * x) * std::cos(2.0 * y);
  const double dzdx = 0.15 * std::cos(3.0 * x) * std::cos(2.0 * y), dzdy = -0.1 * std::sin(3.0 * x) * std::sin(2.0 * y);
  const double l = std::sqrt(dzdx * dzdx + dzdy * dzdy + 1.0);
  return {x, y, z, -dzdx / l, -dzdy / l, 1.0 / l};
}

class TempFile {
 public:
  explicit TempFile(const std::string& suffix) {
    path_ = fs::temp_directory_path() / ("hillray-bench-" + std::to_string(::getpid()) + suffix);
  }
  ~TempFile() {
    std::error_code ignored;
    fs::remove(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

const TempFile& objFile() {
  static const TempFile file = [] {
    TempFile f(".obj");
    std::FILE* out = std::fopen(f.path().c_str(), "wb");
    std::fprintf(out, "# %d x %d grid, %d triangles\no grid\n", gridX, gridY, 2 * gridX * gridY);
    for (int j = 0; j <= gridY; ++j)
      for (int i = 0; i <= gridX; ++i) {
        const GridVertex v = gridVertex(i, j);
        std::fprintf(out, "v %.6f %.6f %.6f\n", v.x, v.y, v.z);
      }
    for (int j = 0; j <= gridY; ++j)
      for (int i = 0; i <= gridX; ++i) {
        const GridVertex v = gridVertex(i, j);
        std::fprintf(out, "vn %.6f %.6f %.6f\n", v.nx, v.ny, v.nz);
      }
    for (int j = 0; j < gridY; ++j)
      for (int i = 0; i < gridX; ++i) {
        const int a = j * (gridX + 1) + i + 1, b = a + 1, c = a + gridX + 2, d = a + gridX + 1;
        std::fprintf(out, "f %d//%d %d//%d %d//%d\nf %d//%d %d//%d %d//%d\n", a, a, b, b, c, c, a, a, c, c, d, d);
      }
    std::fclose(out);
    return f;
  }();
  return file;
}

const TempFile& hillFile() {
  static const TempFile file = [] {
    TempFile f(".3vn");
    std::FILE* out = std::fopen(f.path().c_str(), "wb");
    const int vertices = (gridX + 1) * (gridY + 1);
    std::fprintf(out, "%d %d %d\n", vertices, vertices, gridX * gridY);
    for (int j = 0; j <= gridY; ++j)
      for (int i = 0; i <= gridX; ++i) {
        const GridVertex v = gridVertex(i, j);
        std::fprintf(out, "%.6f %.6f %.6f\n", v.x, v.y, v.z);
      }
    for (int j = 0; j <= gridY; ++j)
      for (int i = 0; i <= gridX; ++i) {
        const GridVertex v = gridVertex(i, j);
        std::fprintf(out, "%.6f %.6f %.6f\n", v.nx, v.ny, v.nz);
      }
    for (int j = 0; j < gridY; ++j)
      for (int i = 0; i < gridX; ++i) {
        const int a = j * (gridX + 1) + i, b = a + 1, c = a + gridX + 2, d = a + gridX + 1;
        std::fprintf(out, "4 %d %d %d %d %d %d %d %d\n", a, b, c, d, a, b, c, d);
      }
    std::fclose(out);
    return f;
  }();
  return file;
}

void reportFile(benchmark::State& state, const fs::path& path, std::size_t triangles) {
  state.counters["MB"] = double(fs::file_size(path)) / 1e6;
  state.counters["triangles"] = double(triangles);
}

void BM_ObjRead(benchmark::State& state) {
  const fs::path& path = objFile().path();
  std::size_t triangles = 0;
  for (auto _ : state) {
    MeshData data = readObjMesh(path);
    triangles = data.triangles.size();
    benchmark::DoNotOptimize(data.positions.data());
  }
  reportFile(state, path, triangles);
}

void BM_ObjReadAndBuild(benchmark::State& state) {
  const fs::path& path = objFile().path();
  std::size_t triangles = 0, bytes = 0;
  for (auto _ : state) {
    TriangleMesh mesh(readObjMesh(path));
    triangles = mesh.triangleCount();
    bytes = mesh.memoryBytes();
    benchmark::DoNotOptimize(mesh.objectBounds());
  }
  reportFile(state, path, triangles);
  state.counters["bytes/triangle"] = double(bytes) / double(triangles);
}

void BM_BuildOnly(benchmark::State& state) {
  const MeshData data = readObjMesh(objFile().path());
  for (auto _ : state) {
    TriangleMesh mesh(data);
    benchmark::DoNotOptimize(mesh.objectBounds());
  }
  state.counters["triangles"] = double(data.triangles.size());
}

void BM_HillReadAndBuild(benchmark::State& state) {
  const fs::path& path = hillFile().path();
  std::size_t triangles = 0;
  for (auto _ : state) {
    // As MeshLibrary does it: the whole file as a SourceFile, then the reader.
    auto file = std::make_shared<SourceFile>();
    file->name = path.string();
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    file->text = std::move(text).str();
    TriangleMesh mesh(readHillMesh(file));
    triangles = mesh.triangleCount();
    benchmark::DoNotOptimize(mesh.objectBounds());
  }
  reportFile(state, path, triangles);
}

BENCHMARK(BM_ObjRead)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ObjReadAndBuild)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BuildOnly)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_HillReadAndBuild)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
