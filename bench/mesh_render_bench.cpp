// hillray against raw Embree on the same rays, in one run (issue 10): a 998 000-triangle UV
// sphere (1000 slices x 500 stacks, radius 1), camera eye 0 0.6 2.9 look 0 0 0 viewAngle 40,
// one light at 4 5 6, 1920 x 1080, shadows, 2 threads.
//
//   build/bench/mesh_render_bench [RUNS]      (default 3; each figure is the median)
//   build/bench/mesh_render_bench RUNS hillray (hillray's intersector only: for profiling)
//
// Reported:
// - builds: hillray's TriangleMesh (its checks, grouping and Embree user-primitive BVH) and
//   Embree's own triangle BVH of the same arrays, with the bytes each costs per triangle
//   (Embree's memory monitor; hillray's figure includes its vertex and triangle arrays);
// - hillray's render (renderScene, the time it reports: tiles traced and shaded);
// - hillray's intersector alone on the render's rays: every camera ray (nearest hit) and every
//   shadow feeler the render casts (any hit), the same rays Embree is given next;
// - raw Embree on those rays: rtcIntersect1 for the camera rays, rtcOccluded1 for the feelers,
//   with Embree's default scene flags and with ROBUST, ROBUST | COMPACT; and the camera rays in
//   packets of 16 (4 x 4 pixels, rtcIntersect16) for reference;
// - the ratios hillray / Embree (default flags, single rays).

#include "render/accel/embree_device.hpp"
#include "render/camera.hpp"
#include "render/intersection.hpp"
#include "render/renderer.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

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

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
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
  float origin[3], direction[3], tMax;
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

RTCRay embreeRay(const FloatRay& f) {
  RTCRay r;
  r.org_x = f.origin[0];
  r.org_y = f.origin[1];
  r.org_z = f.origin[2];
  r.dir_x = f.direction[0];
  r.dir_y = f.direction[1];
  r.dir_z = f.direction[2];
  r.tnear = 0.0f;
  r.tfar = f.tMax;
  r.time = 0.0f;
  r.mask = ~0u;
  r.id = 0;
  r.flags = 0;
  return r;
}

struct EmbreeScene {
  RTCScene scene = nullptr;
  double buildSeconds = 0.0;
  double bytesPerTriangle = 0.0;
};

EmbreeScene buildEmbree(const TriangleMesh& mesh, RTCSceneFlags flags) {
  // Embree's own copy of the arrays' layout: float3 vertices (one spare for its 16-byte loads)
  // and 3 indices per triangle.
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
  const auto start = Clock::now();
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
  result.buildSeconds = seconds(start);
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

struct Traced {
  double seconds = 0.0;
  std::size_t hits = 0, blocked = 0;
  double cameraSeconds = 0.0;  // of which the camera rays
};

Traced traceHillray(const SceneIntersector& intersector, const Rays& rays) {
  std::atomic<std::size_t> hits{0}, blocked{0};
  const auto start = Clock::now();
  parallelFor(rays.camera.size(), [&](std::size_t begin, std::size_t end) {
    std::size_t n = 0;
    for (std::size_t i = begin; i < end; ++i) {
      SurfaceInteraction hit;
      n += intersector.intersect(rays.camera[i], infinity, hit);
    }
    hits += n;
  });
  const double camera = seconds(start);
  parallelFor(rays.shadow.size(), [&](std::size_t begin, std::size_t end) {
    std::size_t n = 0;
    for (std::size_t i = begin; i < end; ++i) n += intersector.occluded(rays.shadow[i], 1.0);
    blocked += n;
  });
  return {seconds(start), hits.load(), blocked.load(), camera};
}

Traced traceEmbree(RTCScene scene, const std::vector<FloatRay>& camera,
                   const std::vector<FloatRay>& shadow) {
  std::atomic<std::size_t> hits{0}, blocked{0};
  const auto start = Clock::now();
  parallelFor(camera.size(), [&](std::size_t begin, std::size_t end) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    std::size_t n = 0;
    for (std::size_t i = begin; i < end; ++i) {
      RTCRayHit rayHit;
      rayHit.ray = embreeRay(camera[i]);
      rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rayHit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene, &context, &rayHit);
      n += rayHit.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    }
    hits += n;
  });
  const double cameraSeconds = seconds(start);
  parallelFor(shadow.size(), [&](std::size_t begin, std::size_t end) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    std::size_t n = 0;
    for (std::size_t i = begin; i < end; ++i) {
      RTCRay ray = embreeRay(shadow[i]);
      rtcOccluded1(scene, &context, &ray);
      n += ray.tfar < 0.0f;
    }
    blocked += n;
  });
  return {seconds(start), hits.load(), blocked.load(), cameraSeconds};
}

// Camera rays in 4 x 4 pixel packets (rtcIntersect16).
Traced traceEmbreePackets(RTCScene scene, const std::vector<FloatRay>& camera) {
  std::atomic<std::size_t> hits{0};
  const int blocksX = width / 4, blocksY = height / 4;
  const auto start = Clock::now();
  parallelFor(std::size_t(blocksX) * blocksY, [&](std::size_t begin, std::size_t end) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    std::size_t n = 0;
    for (std::size_t block = begin; block < end; ++block) {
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
      for (int k = 0; k < 16; ++k) n += packet.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
    }
    hits += n;
  });
  return {seconds(start), hits.load(), 0, seconds(start)};
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const MeshData data = uvSphere();

  // hillray's mesh build, `runs` times; the last mesh is kept.
  std::vector<double> builds;
  std::shared_ptr<const TriangleMesh> mesh;
  for (int r = 0; r < runs; ++r) {
    mesh.reset();
    MeshData copy = data;
    const auto start = Clock::now();
    mesh = std::make_shared<const TriangleMesh>(std::move(copy));
    builds.push_back(seconds(start));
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
  std::vector<double> renders;
  RenderStatistics statistics;
  settings.statistics = &statistics;
  const bool hillrayOnly = argc > 2 && std::string(argv[2]) == "hillray";
  for (int r = 0; r < (hillrayOnly ? 0 : runs); ++r) {
    renderScene(scene, settings);
    renders.push_back(statistics.seconds);
  }

  const SceneIntersector intersector(scene);
  const Rays rays = renderRays(scene, intersector);
  std::vector<double> hillrayTraces, hillrayCamera;
  Traced hillray;
  for (int r = 0; r < runs; ++r) {
    hillray = traceHillray(intersector, rays);
    hillrayTraces.push_back(hillray.seconds);
    hillrayCamera.push_back(hillray.cameraSeconds);
  }

  if (argc > 2 && std::string(argv[2]) == "hillray") {
    std::printf("hillray intersector on the render's rays: %.3f s (camera rays %.3f s)\n",
                median(hillrayTraces), median(hillrayCamera));
    return 0;
  }
  std::vector<FloatRay> cameraRays, shadowRays;
  for (const Ray& ray : rays.camera) cameraRays.push_back(floatCopy(ray, infinity));
  for (const Ray& ray : rays.shadow) shadowRays.push_back(floatCopy(ray, 1.0));

  std::printf("# mesh_render_bench: %zu triangles, %dx%d, %d threads, median of %d runs\n\n",
              triangles, width, height, threads, runs);
  std::printf("%zu camera rays (%zu hit), %zu shadow rays (%zu blocked)\n\n", rays.camera.size(),
              hillray.hits, rays.shadow.size(), hillray.blocked);
  std::printf("| what | seconds | bytes / triangle | hits | blocked |\n|---|---|---|---|---|\n");
  std::printf("| hillray mesh build (TriangleMesh) | %.3f | %.1f | | |\n", median(builds),
              double(mesh->memoryBytes()) / double(triangles));

  struct Variant {
    const char* name;
    RTCSceneFlags flags;
  };
  const Variant variants[] = {{"default", RTC_SCENE_FLAG_NONE},
                              {"ROBUST", RTC_SCENE_FLAG_ROBUST},
                              {"ROBUST|COMPACT", RTCSceneFlags(RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_COMPACT)}};
  double embreeDefault = 0.0, packetsDefault = 0.0;
  std::vector<std::string> traceRows;
  for (const Variant& variant : variants) {
    std::vector<double> embreeBuilds, traces, cameraTraces, packets;
    EmbreeScene embree;
    Traced traced, packeted;
    for (int r = 0; r < runs; ++r) {
      if (embree.scene != nullptr) rtcReleaseScene(embree.scene);
      embree = buildEmbree(*mesh, variant.flags);
      embreeBuilds.push_back(embree.buildSeconds);
    }
    for (int r = 0; r < runs; ++r) {
      traced = traceEmbree(embree.scene, cameraRays, shadowRays);
      traces.push_back(traced.seconds);
      cameraTraces.push_back(traced.cameraSeconds);
      packeted = traceEmbreePackets(embree.scene, cameraRays);
      packets.push_back(packeted.seconds);
    }
    std::printf("| Embree build, %s | %.3f | %.1f (Embree alone) | | |\n", variant.name,
                median(embreeBuilds), embree.bytesPerTriangle);
    char row[256];
    std::snprintf(row, sizeof row,
                  "| Embree rtcIntersect1 + rtcOccluded1, %s | %.3f (camera %.3f) | | %zu | %zu |\n",
                  variant.name, median(traces), median(cameraTraces), traced.hits, traced.blocked);
    traceRows.push_back(row);
    std::snprintf(row, sizeof row, "| Embree camera rays in packets of 16, %s | %.3f | | %zu | |\n",
                  variant.name, median(packets), packeted.hits);
    traceRows.push_back(row);
    if (embreeDefault == 0.0) {
      embreeDefault = median(traces);
      packetsDefault = median(packets);
    }
    rtcReleaseScene(embree.scene);
  }
  std::printf("| hillray render (renderScene: trace and shade) | %.3f | | | |\n", median(renders));
  std::printf("| hillray intersector on the same rays | %.3f (camera %.3f) | | %zu | %zu |\n",
              median(hillrayTraces), median(hillrayCamera), hillray.hits, hillray.blocked);
  for (const std::string& row : traceRows) std::printf("%s", row.c_str());
  std::printf("\nhillray render / Embree (default, single rays): %.2f\n", median(renders) / embreeDefault);
  std::printf("hillray intersector / Embree (default, single rays): %.2f\n",
              median(hillrayTraces) / embreeDefault);
  std::printf("Embree camera packets of 16 / single camera and shadow rays (default): %.2f\n",
              packetsDefault / embreeDefault);
  return 0;
}
