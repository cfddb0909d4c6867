// Loading large meshes: 1,000,000-triangle files read into MeshData (file read + parse) and
// built into a TriangleMesh (BVH), timed apart, for OBJ and Hill's format. The readers run on
// 1 and 2 threads in the same run, after a check that both give the same mesh; the ratios are
// printed at the end. (Until tinyobjloader was dropped, the OBJ reader also ran against it
// here: docs/performance.md has those figures.) "CPU" is the process's CPU time, all threads together: on a busy machine the
// real time of the 2-thread runs says more about the other processes than about the reader.
// The files are generated once, in the system temporary directory, and removed at exit.
//
//   build/bench/mesh_load_bench --benchmark_min_time=1

#include "interpreter/mesh_files/hill_mesh_reader.hpp"
#include "interpreter/mesh_files/mesh_text.hpp"
#include "interpreter/mesh_files/obj_mesh_reader.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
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

void writeObjVertices(std::FILE* out) {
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
}

// Two triangles per grid cell.
const TempFile& objFile() {
  static const TempFile file = [] {
    TempFile f(".obj");
    std::FILE* out = std::fopen(f.path().c_str(), "wb");
    std::fprintf(out, "# %d x %d grid, %d triangles\no grid\n", gridX, gridY, 2 * gridX * gridY);
    writeObjVertices(out);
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

// One quad per grid cell (the readers split each into two triangles).
const TempFile& objQuadFile() {
  static const TempFile file = [] {
    TempFile f("-quads.obj");
    std::FILE* out = std::fopen(f.path().c_str(), "wb");
    std::fprintf(out, "# %d x %d grid of quads\n", gridX, gridY);
    writeObjVertices(out);
    for (int j = 0; j < gridY; ++j)
      for (int i = 0; i < gridX; ++i) {
        const int a = j * (gridX + 1) + i + 1, b = a + 1, c = a + gridX + 2, d = a + gridX + 1;
        std::fprintf(out, "f %d//%d %d//%d %d//%d %d//%d\n", a, a, b, b, c, c, d, d);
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

MeshChunking onThreads(int threads) {
  MeshChunking chunking;
  chunking.threads = static_cast<unsigned>(threads);
  return chunking;
}

MeshData readObj(const fs::path& path, int threads) {
  return readObjMesh(MeshText::read(path, path.string()), onThreads(threads));
}
MeshData readHill(const fs::path& path, int threads) {
  return readHillMesh(MeshText::read(path, path.string()), nullptr, onThreads(threads));
}

void report(benchmark::State& state, const fs::path& path, std::size_t triangles) {
  state.counters["MB"] = double(fs::file_size(path)) / 1e6;
  state.counters["triangles"] = double(triangles);
}

void BM_ReadFileText(benchmark::State& state) {
  const fs::path& path = objFile().path();
  for (auto _ : state) {
    const MeshText text = MeshText::read(path, path.string());
    benchmark::DoNotOptimize(text.text().data());
  }
  report(state, path, 0);
}

void BM_ObjRead(benchmark::State& state, const TempFile& (*which)()) {
  const fs::path& path = which().path();
  std::size_t triangles = 0;
  for (auto _ : state) {
    MeshData data = readObj(path, static_cast<int>(state.range(0)));
    triangles = data.triangles.size();
    benchmark::DoNotOptimize(data.positions.data());
  }
  report(state, path, triangles);
}

void BM_HillRead(benchmark::State& state) {
  const fs::path& path = hillFile().path();
  std::size_t triangles = 0;
  for (auto _ : state) {
    MeshData data = readHill(path, static_cast<int>(state.range(0)));
    triangles = data.triangles.size();
    benchmark::DoNotOptimize(data.positions.data());
  }
  report(state, path, triangles);
}

void BM_Build(benchmark::State& state, bool hill) {
  const MeshData data = hill ? readHill(hillFile().path(), 2) : readObj(objFile().path(), 2);
  std::size_t bytes = 0;
  for (auto _ : state) {
    TriangleMesh mesh(data);
    bytes = mesh.memoryBytes();
    benchmark::DoNotOptimize(mesh.objectBounds());
  }
  state.counters["triangles"] = double(data.triangles.size());
  state.counters["bytes/triangle"] = double(bytes) / double(data.triangles.size());
}

void BM_ReadAndBuild(benchmark::State& state, bool hill) {
  const fs::path& path = hill ? hillFile().path() : objFile().path();
  for (auto _ : state) {
    TriangleMesh mesh(hill ? readHill(path, 2) : readObj(path, 2));
    benchmark::DoNotOptimize(mesh.objectBounds());
  }
  report(state, path, 2 * gridX * gridY);
}

// Times in milliseconds; real time, and the CPU time of all threads.
#define MESH_BENCHMARK(registration) registration->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()

MESH_BENCHMARK(BENCHMARK(BM_ReadFileText));
MESH_BENCHMARK(BENCHMARK_CAPTURE(BM_ObjRead, triangles, objFile)->Arg(1)->Arg(2));
MESH_BENCHMARK(BENCHMARK_CAPTURE(BM_ObjRead, quads, objQuadFile)->Arg(1)->Arg(2));
MESH_BENCHMARK(BENCHMARK(BM_HillRead)->Arg(1)->Arg(2));
MESH_BENCHMARK(BENCHMARK_CAPTURE(BM_Build, obj, false));
MESH_BENCHMARK(BENCHMARK_CAPTURE(BM_Build, hill, true));
MESH_BENCHMARK(BENCHMARK_CAPTURE(BM_ReadAndBuild, obj, false));
MESH_BENCHMARK(BENCHMARK_CAPTURE(BM_ReadAndBuild, hill, true));

bool same(const MeshData& a, const MeshData& b) {
  const auto bytesEqual = [](const auto& x, const auto& y) {
    return x.size() == y.size() && (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0);
  };
  return bytesEqual(a.positions, b.positions) && bytesEqual(a.normals, b.normals) &&
         bytesEqual(a.triangles, b.triangles);
}

// Both thread counts give the same mesh, bit for bit.
bool checkReadersAgree() {
  bool ok = true;
  for (const TempFile& (*which)() : {objFile, objQuadFile}) {
    const fs::path& path = which().path();
    const bool agree = same(readObj(path, 1), readObj(path, 2));
    std::printf("%s: 1 thread %s 2 threads\n", path.filename().c_str(), agree ? "==" : "!=");
    ok = ok && agree;
  }
  const bool hill = same(readHill(hillFile().path(), 1), readHill(hillFile().path(), 2));
  std::printf("%s: 1 thread %s 2 threads\n", hillFile().path().filename().c_str(), hill ? "==" : "!=");
  return ok && hill;
}

// The console output, and the times kept by name (without the /process_time/real_time
// suffixes) for the ratios.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  RatioReporter() : ConsoleReporter(::isatty(STDOUT_FILENO) ? OO_ColorTabular : OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs)
      if (run.run_type == Run::RT_Iteration) {
        std::string name = run.benchmark_name();
        for (const std::string suffix : {"/real_time", "/process_time"})
          if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
            name.resize(name.size() - suffix.size());
        times_[name] = {run.GetAdjustedRealTime(), run.GetAdjustedCPUTime()};
      }
    ConsoleReporter::ReportRuns(runs);
  }
  void printRatio(const std::string& slower, const std::string& faster) const {
    const auto a = times_.find(slower), b = times_.find(faster);
    if (a == times_.end() || b == times_.end()) return;
    std::printf("%-34s / %-26s = %5.2f real, %5.2f CPU\n", slower.c_str(), faster.c_str(),
                a->second.first / b->second.first, a->second.second / b->second.second);
  }

 private:
  std::map<std::string, std::pair<double, double>> times_;  // real, CPU
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (!checkReadersAgree()) {
    std::fprintf(stderr, "the readers disagree\n");
    return 1;
  }
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\nratios (same run):\n");
  reporter.printRatio("BM_ObjRead/triangles/1", "BM_ObjRead/triangles/2");
  reporter.printRatio("BM_ObjRead/quads/1", "BM_ObjRead/quads/2");
  reporter.printRatio("BM_HillRead/1", "BM_HillRead/2");
  reporter.printRatio("BM_Build/obj", "BM_ObjRead/triangles/2");
  reporter.printRatio("BM_Build/hill", "BM_HillRead/2");
  benchmark::Shutdown();
  return 0;
}
