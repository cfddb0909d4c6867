// hillray against raw Embree on the same rays, in one run (issue 10): a 998 000-triangle UV
// sphere (1000 slices x 500 stacks, radius 1), camera eye 0 0.6 2.9 look 0 0 0 viewAngle 40,
// one light at 4 5 6, 1920 x 1080, shadows, 2 threads.
//
//   build/bench/mesh_render_bench [RUNS]      (default 3; each figure is the median)
//   build/bench/mesh_render_bench RUNS hillray (hillray's intersector only: for profiling)
//   build/bench/mesh_render_bench RUNS render  (hillray's render only: for profiling)
//
// Reported:
// - builds: hillray's TriangleMesh (its checks, grouping and Embree user-primitive BVH) and
//   Embree's own triangle BVH of the same arrays, with the bytes each costs per triangle
//   (Embree's memory monitor; hillray's figure includes its vertex and triangle arrays);
// - hillray's render (renderScene, the time it reports: tiles traced and shaded);
// - hillray's intersector alone on the render's rays: every camera ray (nearest hit) and every
//   shadow feeler the render casts (any hit), the same rays Embree is given next; and the
//   camera rays in packets of 16 (4 x 4 pixels, SceneIntersector::intersectPacket, as the
//   renderer's `--aa none` batches them);
// - raw Embree on those rays: rtcIntersect1 for the camera rays, rtcOccluded1 for the feelers,
//   with Embree's default scene flags and with ROBUST, ROBUST | COMPACT; the feelers again with
//   their start moved off the surface (feelerOffset), as a renderer on raw Embree moves them,
//   so that they give hillray's answers; and the camera rays in packets of 16 (4 x 4 pixels,
//   rtcIntersect16) for reference;
// - the ratios hillray / Embree (default flags, single rays), in CPU time (the process's user
//   and system time over the step, every thread): on a machine shared with other work it
//   moves much less than wall time, which is reported too.

#include "render/accel/embree_device.hpp"
#include "render/camera.hpp"
#include "render/intersection.hpp"
#include "render/renderer.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>

namespace {

using namespace hillray;
using Clock = std::chrono::steady_clock;

constexpr int slices = 1000, stacks = 500;
constexpr int width = 1920, height = 1080;
constexpr int threads = 2;
const Point3 lightPosition(4.0, 5.0, 6.0);

MeshData uvSphere() {
  MeshData m;
  const double pi = 3.14159265358979323846;
  for (int j = 0; j <= stacks; ++j) {
    const double theta = pi * j / stacks;
    for (int i = 0; i < slices; ++i) {
      const double phi = 2.0 * pi * i / slices;
      m.positions.emplace_back(std::sin(theta) * std::cos(phi), std::cos(theta),
                               std::sin(theta) * std::sin(phi));
    }
  }
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const std::uint32_t a = j * slices + i, b = j * slices + (i + 1) % slices;
      const std::uint32_t c = a + slices, d = b + slices;
      if (j > 0) m.triangles.push_back({{a, b, d}, {-1, -1, -1}});
      if (j < stacks - 1) m.triangles.push_back({{a, d, c}, {-1, -1, -1}});
    }
  }
  return m;
}

double seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// CPU seconds of the whole process so far (user + system, every thread): on a machine shared
// with other work, CPU time moves much less than wall time, so the ratios use it.
double cpuSeconds() {
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  auto toSeconds = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  return toSeconds(usage.ru_utime) + toSeconds(usage.ru_stime);
}

// Wall and CPU seconds of one measured step.
struct Timing {
  double wall = 0.0, cpu = 0.0;
};

class Stopwatch {
 public:
  Stopwatch() : wall_(Clock::now()), cpu_(cpuSeconds()) {}
  Timing elapsed() const { return {seconds(wall_), cpuSeconds() - cpu_}; }

 private:
  Clock::time_point wall_;
  double cpu_;
};

Timing median(const std::vector<Timing>& timings) {
  std::vector<double> wall, cpu;
  for (const Timing& t : timings) {
    wall.push_back(t.wall);
    cpu.push_back(t.cpu);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

// Calls work(begin, end) over [0, count) in chunks, on `threads` threads.
void parallelFor(std::size_t count, const std::function<void(std::size_t, std::size_t)>& work) {
  constexpr std::size_t chunk = 4096;
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&] {
      for (std::size_t begin = next.fetch_add(chunk); begin < count; begin = next.fetch_add(chunk))
        work(begin, std::min(count, begin + chunk));
    });
  }
  for (std::thread& thread : pool) thread.join();
}

struct FloatRay {
  float origin[3], direction[3], tNear = 0.0f, tMax;
};

FloatRay floatCopy(const Ray& ray, double tMax) {
  FloatRay f;
  for (int a = 0; a < 3; ++a) {
    f.origin[a] = static_cast<float>(ray.origin[a]);
    f.direction[a] = static_cast<float>(ray.direction[a]);
  }
  f.tMax = static_cast<float>(tMax);
  return f;
}

// How far a float feeler's first tNear is moved along it, in scene units, as a renderer built
// on raw Embree would move it: the feelers' float origins, rounded from points just outside
// the surface (hillray's, outside the hit point's error bound), fall behind it about half the
// time, and from there Embree finds the surface they leave. A ten-thousandth of the sphere's
// radius is far beyond the rounding (about 1e-7 here) and far below any other surface's
// distance, so such feelers give the answers hillray's give (none blocked: a convex sphere lit
// from outside).
constexpr double feelerOffset = 1e-4;

FloatRay offsetFeeler(const Ray& ray) {
  FloatRay f = floatCopy(ray, 1.0);
  f.tNear = static_cast<float>(feelerOffset / length(ray.direction));
  return f;
}

RTCRay embreeRay(const FloatRay& f) {
  RTCRay r;
  r.org_x = f.origin[0];
  r.org_y = f.origin[1];
  r.org_z = f.origin[2];
  r.dir_x = f.direction[0];
  r.dir_y = f.direction[1];
  r.dir_z = f.direction[2];
  r.tnear = f.tNear;
  r.tfar = f.tMax;
  r.time = 0.0f;
  r.mask = ~0u;
  r.id = 0;
  r.flags = 0;
  return r;
}

struct EmbreeScene {
  RTCScene scene = nullptr;
  Timing build;
  double bytesPerTriangle = 0.0;
};

EmbreeScene buildEmbree(const TriangleMesh& mesh, RTCSceneFlags flags) {
  // Embree's own layout of the arrays: float3 vertices (one spare for its 16-byte loads) and
  // 3 indices per triangle.
  static std::vector<float> vertices;
  static std::vector<std::uint32_t> indices;
  vertices.clear();
  for (const glm::vec3& p : mesh.positions()) vertices.insert(vertices.end(), {p.x, p.y, p.z});
  vertices.insert(vertices.end(), {0.0f, 0.0f, 0.0f});
  indices.clear();
  for (const MeshData::Triangle& t : mesh.triangles())
    indices.insert(indices.end(), {t.vertex[0], t.vertex[1], t.vertex[2]});
  EmbreeScene result;
  const std::int64_t before = embreeBytesInUse();
  const Stopwatch watch;
  RTCDevice device = embreeDevice();
  result.scene = rtcNewScene(device);
  rtcSetSceneFlags(result.scene, flags);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vertices.data(),
                             0, 3 * sizeof(float), mesh.positions().size());
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, indices.data(), 0,
                             3 * sizeof(std::uint32_t), mesh.triangleCount());
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(result.scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(result.scene);
  result.build = watch.elapsed();
  result.bytesPerTriangle = double(embreeBytesInUse() - before) / double(mesh.triangleCount());
  return result;
}

struct Rays {
  std::vector<Ray> camera;
  std::vector<Ray> shadow;  // towards the light, which sits at t = 1
};

// The render's rays: one camera ray per pixel centre, and from each hit whose (ray-facing)
// normal sees the light, the feeler the tracer casts (render/whitted.cpp).
Rays renderRays(const Scene& scene, const SceneIntersector& intersector) {
  const PerspectiveCamera camera(*scene.camera, width, height);
  Rays rays;
  rays.camera.reserve(std::size_t(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) rays.camera.push_back(camera.generateRay(x + 0.5, y + 0.5));
  for (const Ray& ray : rays.camera) {
    SurfaceInteraction hit;
    if (!intersector.intersect(ray, infinity, hit)) continue;
    const Vec3 d = glm::normalize(ray.direction);
    const Vec3 n = glm::dot(hit.normal, d) > 0.0 ? -hit.normal : hit.normal;
    if (!(glm::dot(n, glm::normalize(lightPosition - hit.point)) >= 1e-10)) continue;
    rays.shadow.push_back(spawnRay(hit, lightPosition - hit.point));
  }
  return rays;
}

// One pass over the rays: the camera rays, then the shadow rays.
struct Traced {
  Timing camera, shadow;
  std::size_t hits = 0, blocked = 0;
};

template <class Camera, class Shadow>
Traced trace(std::size_t cameraCount, std::size_t shadowCount, Camera&& cameraRay, Shadow&& shadowRay) {
  Traced traced;
  std::atomic<std::size_t> hits{0}, blocked{0};
  Stopwatch watch;
  parallelFor(cameraCount, [&](std::size_t begin, std::size_t end) {
    std::size_t n = 0;
    for (std::size_t i = begin; i < end; ++i) n += cameraRay(i);
    hits += n;
  });
  traced.camera = watch.elapsed();
  watch = Stopwatch();
  parallelFor(shadowCount, [&](std::size_t begin, std::size_t end) {
    std::size_t n = 0;
    for (std::size_t i = begin; i < end; ++i) n += shadowRay(i);
    blocked += n;
  });
  traced.shadow = watch.elapsed();
  traced.hits = hits;
  traced.blocked = blocked;
  return traced;
}

Traced traceHillray(const SceneIntersector& intersector, const Rays& rays) {
  return trace(
      rays.camera.size(), rays.shadow.size(),
      [&](std::size_t i) {
        SurfaceInteraction hit;
        return intersector.intersect(rays.camera[i], infinity, hit);
      },
      [&](std::size_t i) { return intersector.occluded(rays.shadow[i], 1.0); });
}

Traced traceEmbree(RTCScene scene, const std::vector<FloatRay>& camera,
                   const std::vector<FloatRay>& shadow) {
  return trace(
      camera.size(), shadow.size(),
      [&](std::size_t i) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        RTCRayHit rayHit;
        rayHit.ray = embreeRay(camera[i]);
        rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rayHit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &context, &rayHit);
        return rayHit.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      },
      [&](std::size_t i) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        RTCRay ray = embreeRay(shadow[i]);
        rtcOccluded1(scene, &context, &ray);
        return ray.tfar < 0.0f;
      });
}

// hillray's camera rays in 4 x 4 pixel packets (SceneIntersector::intersectPacket); the count
// is of rays that hit.
Traced traceHillrayPackets(const SceneIntersector& intersector, const Rays& rays) {
  const int blocksX = width / 4, blocksY = height / 4;
  return trace(
      std::size_t(blocksX) * blocksY, 0,
      [&](std::size_t block) {
        const int bx = int(block % blocksX) * 4, by = int(block / blocksX) * 4;
        Ray packet[16];
        SurfaceInteraction hits[16];
        for (int k = 0; k < 16; ++k) packet[k] = rays.camera[std::size_t(by + k / 4) * width + bx + k % 4];
        return std::size_t(std::popcount(intersector.intersectPacket(packet, hits)));
      },
      [](std::size_t) { return false; });
}

// Camera rays in 4 x 4 pixel packets (rtcIntersect16); the count is of rays that hit.
Traced traceEmbreePackets(RTCScene scene, const std::vector<FloatRay>& camera) {
  const int blocksX = width / 4, blocksY = height / 4;
  return trace(
      std::size_t(blocksX) * blocksY, 0,
      [&](std::size_t block) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        const int bx = int(block % blocksX) * 4, by = int(block / blocksX) * 4;
        alignas(64) RTCRayHit16 packet;
        alignas(64) int valid[16];
        for (int k = 0; k < 16; ++k) {
          const FloatRay& f = camera[std::size_t(by + k / 4) * width + bx + k % 4];
          valid[k] = -1;
          packet.ray.org_x[k] = f.origin[0];
          packet.ray.org_y[k] = f.origin[1];
          packet.ray.org_z[k] = f.origin[2];
          packet.ray.dir_x[k] = f.direction[0];
          packet.ray.dir_y[k] = f.direction[1];
          packet.ray.dir_z[k] = f.direction[2];
          packet.ray.tnear[k] = 0.0f;
          packet.ray.tfar[k] = f.tMax;
          packet.ray.time[k] = 0.0f;
          packet.ray.mask[k] = ~0u;
          packet.ray.id[k] = 0;
          packet.ray.flags[k] = 0;
          packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
          packet.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, scene, &context, &packet);
        std::size_t n = 0;
        for (int k = 0; k < 16; ++k) n += packet.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
        return n;
      },
      [](std::size_t) { return false; });
}

// Medians over runs of each figure of a Traced.
struct TracedMedian {
  Timing camera, shadow, total;
  std::size_t hits = 0, blocked = 0;
};

TracedMedian medianOf(const std::vector<Traced>& runs) {
  std::vector<Timing> camera, shadow, total;
  for (const Traced& t : runs) {
    camera.push_back(t.camera);
    shadow.push_back(t.shadow);
    total.push_back({t.camera.wall + t.shadow.wall, t.camera.cpu + t.shadow.cpu});
  }
  return {median(camera), median(shadow), median(total), runs.back().hits, runs.back().blocked};
}

void row(const char* what, const Timing& t, const char* bytes = "", const char* counts = "") {
  std::printf("| %s | %.3f | %.3f | %s | %s |\n", what, t.wall, t.cpu, bytes, counts);
}

std::string format(const char* pattern, double a, double b = 0.0) {
  char text[128];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const bool hillrayOnly = argc > 2 && std::string(argv[2]) == "hillray";
  const bool renderOnly = argc > 2 && std::string(argv[2]) == "render";
  const MeshData data = uvSphere();

  // hillray's mesh build, `runs` times; the last mesh is kept.
  std::vector<Timing> builds;
  std::shared_ptr<const TriangleMesh> mesh;
  for (int r = 0; r < (hillrayOnly || renderOnly ? 1 : runs); ++r) {
    mesh.reset();
    MeshData copy = data;
    const Stopwatch watch;
    mesh = std::make_shared<const TriangleMesh>(std::move(copy));
    builds.push_back(watch.elapsed());
  }
  const std::size_t triangles = mesh->triangleCount();

  Scene scene;
  SceneObject object;
  object.shape = mesh;
  object.material.ambient = Color(0.2);
  object.material.diffuse = Color(0.7, 0.6, 0.5);
  object.material.specular = Color(0.5);
  object.material.specularExponent = 30.0;
  scene.objects.push_back(object);
  scene.lights.push_back(PointLight{lightPosition, Color(1.0)});
  scene.camera = CameraSpec{Point3(0.0, 0.6, 2.9), Point3(0.0), Vec3(0.0, 1.0, 0.0), 40.0};

  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.threads = threads;
  std::vector<Timing> renders;
  for (int r = 0; r < (hillrayOnly ? 0 : runs); ++r) {
    const Stopwatch watch;
    renderScene(scene, settings);
    renders.push_back(watch.elapsed());
  }
  if (renderOnly) {
    const Timing render = median(renders);
    std::printf("hillray render: %.3f s wall, %.3f s CPU\n", render.wall, render.cpu);
    return 0;
  }

  const SceneIntersector intersector(scene);
  const Rays rays = renderRays(scene, intersector);
  std::vector<Traced> hillrayRuns, hillrayPacketRuns;
  for (int r = 0; r < runs; ++r) {
    hillrayRuns.push_back(traceHillray(intersector, rays));
    hillrayPacketRuns.push_back(traceHillrayPackets(intersector, rays));
  }
  const TracedMedian hillray = medianOf(hillrayRuns);
  const TracedMedian hillrayPackets = medianOf(hillrayPacketRuns);
  if (hillrayOnly) {
    std::printf("hillray intersector on the render's rays: %.3f s wall, %.3f s CPU (camera rays %.3f s CPU, "
                "in packets %.3f s CPU)\n",
                hillray.total.wall, hillray.total.cpu, hillray.camera.cpu, hillrayPackets.camera.cpu);
    return 0;
  }

  std::vector<FloatRay> cameraRays, shadowRays, offsetShadowRays;
  for (const Ray& ray : rays.camera) cameraRays.push_back(floatCopy(ray, infinity));
  for (const Ray& ray : rays.shadow) shadowRays.push_back(floatCopy(ray, 1.0));
  for (const Ray& ray : rays.shadow) offsetShadowRays.push_back(offsetFeeler(ray));

  std::printf("# mesh_render_bench: %zu triangles, %dx%d, %d threads, median of %d runs\n\n",
              triangles, width, height, threads, runs);
  std::printf("%zu camera rays, %zu shadow rays\n\n", rays.camera.size(), rays.shadow.size());
  std::printf("| what | wall s | CPU s | bytes / triangle | hits / blocked |\n|---|---|---|---|---|\n");
  row("hillray mesh build (TriangleMesh: checks, runs, Embree user-primitive BVH)", median(builds),
      format("%.1f (all of the mesh)", double(mesh->memoryBytes()) / double(triangles)).c_str());

  struct Variant {
    const char* name;
    RTCSceneFlags flags;
  };
  const Variant variants[] = {{"default flags", RTC_SCENE_FLAG_NONE},
                              {"ROBUST", RTC_SCENE_FLAG_ROBUST},
                              {"ROBUST|COMPACT", RTCSceneFlags(RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_COMPACT)}};
  struct EmbreeResult {
    TracedMedian single, packets, offsetFeelers;
  };
  std::vector<EmbreeResult> results;
  for (const Variant& variant : variants) {
    std::vector<Timing> embreeBuilds;
    EmbreeScene embree;
    for (int r = 0; r < runs; ++r) {
      if (embree.scene != nullptr) rtcReleaseScene(embree.scene);
      embree = buildEmbree(*mesh, variant.flags);
      embreeBuilds.push_back(embree.build);
    }
    std::vector<Traced> single, packets, offset;
    for (int r = 0; r < runs; ++r) {
      single.push_back(traceEmbree(embree.scene, cameraRays, shadowRays));
      packets.push_back(traceEmbreePackets(embree.scene, cameraRays));
      offset.push_back(traceEmbree(embree.scene, {}, offsetShadowRays));
    }
    results.push_back({medianOf(single), medianOf(packets), medianOf(offset)});
    row((std::string("Embree build, ") + variant.name).c_str(), median(embreeBuilds),
        format("%.1f (Embree's BVH and triangles)", embree.bytesPerTriangle).c_str());
    rtcReleaseScene(embree.scene);
  }
  const Timing render = median(renders);
  row("hillray render (renderScene: trace and shade)", render);
  row("hillray intersector, camera rays (nearest hit)", hillray.camera, "",
      format("%.0f", double(hillray.hits)).c_str());
  row("hillray intersector, camera rays in 4x4 packets (intersectPacket)", hillrayPackets.camera, "",
      format("%.0f", double(hillrayPackets.hits)).c_str());
  row("hillray intersector, shadow rays (any hit)", hillray.shadow, "",
      format("%.0f", double(hillray.blocked)).c_str());
  for (std::size_t v = 0; v < results.size(); ++v) {
    const std::string name = variants[v].name;
    row(("Embree rtcIntersect1, camera rays, " + name).c_str(), results[v].single.camera, "",
        format("%.0f", double(results[v].single.hits)).c_str());
    row(("Embree rtcOccluded1, shadow rays, " + name).c_str(), results[v].single.shadow, "",
        format("%.0f", double(results[v].single.blocked)).c_str());
    row(("Embree rtcOccluded1, shadow rays moved off the surface (feelerOffset), " + name).c_str(),
        results[v].offsetFeelers.shadow, "", format("%.0f", double(results[v].offsetFeelers.blocked)).c_str());
    row(("Embree rtcIntersect16, camera rays in 4x4 packets, " + name).c_str(),
        results[v].packets.camera, "", format("%.0f", double(results[v].packets.hits)).c_str());
  }
  const Timing embree = results[0].single.total;
  std::printf("\nRatios (CPU time; wall time in brackets), against Embree with default flags, single rays:\n");
  std::printf("  hillray render / Embree camera + shadow rays: %.2f (%.2f)\n", render.cpu / embree.cpu,
              render.wall / embree.wall);
  // The same with Embree's feelers moved off the surface, so that they answer as hillray's do.
  const Timing embreeOffset{results[0].single.camera.wall + results[0].offsetFeelers.shadow.wall,
                            results[0].single.camera.cpu + results[0].offsetFeelers.shadow.cpu};
  std::printf("  hillray render / Embree camera + shadow rays moved off the surface (the same answers): "
              "%.2f (%.2f)\n",
              render.cpu / embreeOffset.cpu, render.wall / embreeOffset.wall);
  std::printf("  hillray intersector / Embree, camera + shadow rays: %.2f (%.2f)\n",
              hillray.total.cpu / embree.cpu, hillray.total.wall / embree.wall);
  std::printf("  hillray intersector / Embree, camera rays: %.2f (%.2f)\n",
              hillray.camera.cpu / results[0].single.camera.cpu,
              hillray.camera.wall / results[0].single.camera.wall);
  std::printf("  hillray intersector / Embree, camera rays, both in packets of 16: %.2f (%.2f)\n",
              hillrayPackets.camera.cpu / results[0].packets.camera.cpu,
              hillrayPackets.camera.wall / results[0].packets.camera.wall);
  std::printf("  hillray intersector, camera rays in packets / Embree single camera rays: %.2f (%.2f)\n",
              hillrayPackets.camera.cpu / results[0].single.camera.cpu,
              hillrayPackets.camera.wall / results[0].single.camera.wall);
  std::printf("  hillray intersector, camera packets + shadow rays / Embree single rays: %.2f (%.2f)\n",
              (hillrayPackets.camera.cpu + hillray.shadow.cpu) / embree.cpu,
              (hillrayPackets.camera.wall + hillray.shadow.wall) / embree.wall);
  std::printf("  hillray camera packets of 16 / single camera rays: %.2f\n",
              hillrayPackets.camera.cpu / hillray.camera.cpu);
  std::printf("  Embree ROBUST|COMPACT / default, camera + shadow rays: %.2f\n",
              results[2].single.total.cpu / embree.cpu);
  std::printf("  Embree camera packets of 16 / single camera rays: %.2f\n",
              results[0].packets.camera.cpu / results[0].single.camera.cpu);
  return 0;
}
