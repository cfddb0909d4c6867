#include "render/accel/embree_triangles.hpp"

#include "render/accel/embree_device.hpp"
#include "render/accel/ray_box.hpp"
#include "render/float_error.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <utility>

namespace hillray {
namespace {

std::atomic<std::uint64_t> builds{0};

// Builds one at a time, so the memory monitor's count over a build is that build's alone
// (each build already uses every core).
std::mutex buildMutex;

constexpr float floatInfinity = std::numeric_limits<float>::infinity();

// The float nearest x, then one step up (or down): no less (no more) than x.
float roundUp(double x) { return std::nextafter(static_cast<float>(x), floatInfinity); }
float roundDown(double x) { return std::nextafter(static_cast<float>(x), -floatInfinity); }

double maxNorm(const Vec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

struct FloatBox {
  float lower[3] = {floatInfinity, floatInfinity, floatInfinity};
  float upper[3] = {-floatInfinity, -floatInfinity, -floatInfinity};

  void include(const float* p) {
    for (int a = 0; a < 3; ++a) {
      lower[a] = std::min(lower[a], p[a]);
      upper[a] = std::max(upper[a], p[a]);
    }
  }
  void include(const FloatBox& b) {
    include(b.lower);
    include(b.upper);
  }
  double diagonal() const {
    double sum = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double e = double(upper[a]) - double(lower[a]);
      sum += e * e;
    }
    return std::sqrt(sum);
  }
};

FloatBox triangleBox(const TriangleArrays& triangles, std::size_t triangle) {
  FloatBox box;
  const std::uint32_t* corners = triangles.corners(triangle);
  for (int c = 0; c < 3; ++c) box.include(triangles.positions + 3 * std::size_t(corners[c]));
  return box;
}

// A run grows while the next triangle's box at most doubles its diagonal (the next face is a
// neighbour, not a jump across the mesh).
constexpr double runGrowthLimit = 2.0;
// Runs shorter than this on average mean the order is not spatial: sort first.
constexpr double shortestUsefulRuns = 2.5;

std::vector<std::uint32_t> runStarts(const TriangleArrays& triangles,
                                     const std::vector<std::uint32_t>* order) {
  std::vector<std::uint32_t> starts;
  FloatBox run;
  std::uint32_t inRun = 0;
  for (std::size_t i = 0; i < triangles.triangleCount; ++i) {
    const FloatBox box = triangleBox(triangles, order != nullptr ? (*order)[i] : i);
    FloatBox merged = run;
    merged.include(box);
    const bool fresh =
        inRun == 0 || inRun == EmbreeTriangles::groupSize ||
        merged.diagonal() > runGrowthLimit * std::max(run.diagonal(), box.diagonal());
    if (fresh) {
      starts.push_back(static_cast<std::uint32_t>(i));
      run = box;
      inRun = 1;
    } else {
      run = merged;
      ++inRun;
    }
  }
  starts.push_back(static_cast<std::uint32_t>(triangles.triangleCount));
  return starts;
}

// Spreads the low 10 bits of x to every third bit.
std::uint32_t spreadBits(std::uint32_t x) {
  x &= 0x3ffu;
  x = (x | (x << 16)) & 0x030000ffu;
  x = (x | (x << 8)) & 0x0300f00fu;
  x = (x | (x << 4)) & 0x030c30c3u;
  x = (x | (x << 2)) & 0x09249249u;
  return x;
}

// The triangles along a Morton curve over their box centres (10 bits an axis); ties keep the
// given order.
std::vector<std::uint32_t> mortonOrder(const TriangleArrays& triangles) {
  FloatBox all;
  for (std::size_t i = 0; i < triangles.triangleCount; ++i) all.include(triangleBox(triangles, i));
  std::vector<std::uint64_t> keys(triangles.triangleCount);
  for (std::size_t i = 0; i < triangles.triangleCount; ++i) {
    const FloatBox box = triangleBox(triangles, i);
    std::uint32_t code = 0;
    for (int a = 0; a < 3; ++a) {
      const double extent = double(all.upper[a]) - double(all.lower[a]);
      const double centre = 0.5 * (double(box.lower[a]) + double(box.upper[a]));
      const double unit = extent > 0.0 ? (centre - double(all.lower[a])) / extent : 0.0;
      const auto cell = static_cast<std::uint32_t>(std::clamp(unit * 1024.0, 0.0, 1023.0));
      code |= spreadBits(cell) << a;
    }
    keys[i] = (std::uint64_t(code) << 32) | i;
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::uint32_t> order(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) order[i] = static_cast<std::uint32_t>(keys[i]);
  return order;
}

}  // namespace

TriangleGrouping EmbreeTriangles::group(const TriangleArrays& triangles) {
  TriangleGrouping grouping;
  grouping.starts = runStarts(triangles, nullptr);
  const std::size_t runs = grouping.starts.size() - 1;
  if (runs > 0 && double(triangles.triangleCount) / double(runs) < shortestUsefulRuns) {
    grouping.order = mortonOrder(triangles);
    grouping.starts = runStarts(triangles, &grouping.order);
  }
  return grouping;
}

// What the bounds callback needs: the arrays, the groups and the margin.
struct EmbreeTriangles::Source {
  TriangleArrays triangles;
  const std::uint32_t* starts = nullptr;
  float margin = 0.0f;
};

// The float copy of a ray, starting at t0 of the exact ray and parameterised by distance s:
// exact t = t0 + s / length.
struct EmbreeTriangles::FloatRay {
  float origin[3];
  float direction[3];
  float sFar = 0.0f;
  double t0 = 0.0;
  double length = 1.0;  // |d| of the exact ray
};

struct EmbreeTriangles::Query : RTCIntersectContext {
  const ExactTriangleTest* exact = nullptr;
  const std::uint32_t* starts = nullptr;
  double t0 = 0.0, length = 1.0;  // the float copy's start and parameter scale (FloatRay)
  double tMin = 0.0, tMax = infinity;
  double margin = 0.0;

  // The answer so far.
  bool found = false;
  std::uint32_t best = 0;
  double bestT = infinity;
  float sFar = floatInfinity;  // Embree's tfar, as this query keeps it

  bool better(double t, std::uint32_t triangle) const {
    return !found || t < bestT || (t == bestT && triangle < best);
  }
};

namespace {

using Query = EmbreeTriangles::Query;
using Source = EmbreeTriangles::Source;

void groupBounds(const RTCBoundsFunctionArguments* args) {
  const Source& source = *static_cast<const Source*>(args->geometryUserPtr);
  FloatBox box;
  for (std::uint32_t t = source.starts[args->primID]; t < source.starts[args->primID + 1]; ++t)
    box.include(triangleBox(source.triangles, t));
  RTCBounds& out = *args->bounds_o;
  out.lower_x = roundDown(double(box.lower[0]) - source.margin);
  out.lower_y = roundDown(double(box.lower[1]) - source.margin);
  out.lower_z = roundDown(double(box.lower[2]) - source.margin);
  out.upper_x = roundUp(double(box.upper[0]) + source.margin);
  out.upper_y = roundUp(double(box.upper[1]) + source.margin);
  out.upper_z = roundUp(double(box.upper[2]) + source.margin);
}

void intersectGroup(const RTCIntersectFunctionNArguments* args) {
  if (args->valid[0] == 0) return;
  Query& query = *static_cast<Query*>(args->context);
  bool improved = false;
  for (std::uint32_t t = query.starts[args->primID]; t < query.starts[args->primID + 1]; ++t) {
    double hitT;
    if (!query.exact->test(t, query.tMin, query.tMax, hitT) || !query.better(hitT, t)) continue;
    query.found = true;
    query.best = t;
    query.bestT = hitT;
    improved = true;
  }
  if (!improved) return;
  query.sFar =
      std::min(query.sFar, roundUp((query.bestT - query.t0) * query.length + 2.0 * query.margin));
  RTCRayHit& rayHit = *reinterpret_cast<RTCRayHit*>(args->rayhit);
  rayHit.ray.tfar = query.sFar;
  rayHit.hit.geomID = args->geomID;
  rayHit.hit.primID = args->primID;
}

void occludedGroup(const RTCOccludedFunctionNArguments* args) {
  if (args->valid[0] == 0) return;
  Query& query = *static_cast<Query*>(args->context);
  for (std::uint32_t t = query.starts[args->primID]; t < query.starts[args->primID + 1]; ++t) {
    double hitT;
    if (!query.exact->test(t, query.tMin, query.tMax, hitT)) continue;
    query.found = true;
    reinterpret_cast<RTCRay*>(args->ray)->tfar = -floatInfinity;  // Embree's "occluded"
    return;
  }
}

}  // namespace

EmbreeTriangles::EmbreeTriangles(const TriangleArrays& triangles, std::vector<std::uint32_t> starts,
                                 const Bounds3& bounds)
    : starts_(std::move(starts)), bounds_(bounds) {
  if (triangles.triangleCount == 0 || starts_.size() < 2) return;
  const double s = std::max(maxNorm(bounds.lower), maxNorm(bounds.upper));
  const double l = glm::length(bounds.upper - bounds.lower);
  margin_ = marginScale * (s + l);
  reach_ = s + l;
  source_ = std::make_unique<Source>();
  source_->triangles = triangles;
  source_->starts = starts_.data();
  source_->margin = roundUp(margin_);

  const std::lock_guard lock(buildMutex);
  const std::int64_t before = embreeBytesInUse();
  RTCDevice device = embreeDevice();
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_COMPACT);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_MEDIUM);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned>(groupCount()));
  rtcSetGeometryUserData(geometry, source_.get());
  rtcSetGeometryBoundsFunction(geometry, groupBounds, nullptr);
  rtcSetGeometryIntersectFunction(geometry, intersectGroup);
  rtcSetGeometryOccludedFunction(geometry, occludedGroup);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene);
  try {
    throwIfEmbreeError("building a triangle mesh's BVH");
  } catch (...) {
    rtcReleaseScene(scene);
    throw;
  }
  scene_ = scene;
  embreeBytes_ = std::size_t(std::max<std::int64_t>(0, embreeBytesInUse() - before));
  builds.fetch_add(1, std::memory_order_relaxed);
}

EmbreeTriangles::EmbreeTriangles() = default;

EmbreeTriangles::~EmbreeTriangles() {
  if (scene_ != nullptr) rtcReleaseScene(scene_);
}

EmbreeTriangles::EmbreeTriangles(EmbreeTriangles&& other) noexcept { *this = std::move(other); }

EmbreeTriangles& EmbreeTriangles::operator=(EmbreeTriangles&& other) noexcept {
  if (this == &other) return *this;
  if (scene_ != nullptr) rtcReleaseScene(scene_);
  scene_ = std::exchange(other.scene_, nullptr);
  source_ = std::move(other.source_);  // the callbacks' user data: the same object, moved as a pointer
  starts_ = std::move(other.starts_);  // a vector's storage does not move with it
  bounds_ = other.bounds_;
  margin_ = other.margin_;
  reach_ = other.reach_;
  embreeBytes_ = std::exchange(other.embreeBytes_, 0);
  return *this;
}

std::uint64_t EmbreeTriangles::buildCount() { return builds.load(std::memory_order_relaxed); }

EmbreeTriangles::Copy EmbreeTriangles::floatRay(const Ray& ray, double tMin, double tMax,
                                                FloatRay& out) const {
  const double largest = maxNorm(ray.direction);
  if (!(largest > 0.0)) return Copy::nothingToMeet;
  double nearT = tMin, farT = tMax;
  // From tMin, unless that is farther out than S + L: then from the box entry (file comment).
  if (maxNorm(ray.origin + tMin * ray.direction) > reach_ &&
      !RayBoxTest(ray).clip(bounds_, nearT, farT)) {
    return Copy::nothingToMeet;
  }
  const Vec3 scaled = ray.direction / largest;
  const double scaledLength = glm::length(scaled);
  out.length = largest * scaledLength;
  const Vec3 unit = scaled / scaledLength;
  out.t0 = nearT - 2.0 * margin_ / out.length;
  const Point3 start = ray.origin + out.t0 * ray.direction;
  // The start's own rounding (a distant origin cancels against a long t0) must stay well
  // inside the margin; past that (an eye some 10^9 mesh sizes away) every triangle is tested.
  const double startError =
      gamma(3) * (maxNorm(ray.origin) + std::abs(out.t0) * maxNorm(ray.direction));
  bool finite = startError <= 0.125 * margin_;
  for (int a = 0; a < 3; ++a) {
    out.origin[a] = static_cast<float>(start[a]);
    out.direction[a] = static_cast<float>(unit[a]);
    finite = finite && std::isfinite(out.origin[a]) && std::isfinite(out.direction[a]);
  }
  out.sFar = farT == infinity ? floatInfinity : roundUp((farT - out.t0) * out.length + 2.0 * margin_);
  return finite ? Copy::made : Copy::notRepresentable;
}

template <class Visit>
void EmbreeTriangles::everyTriangle(Visit&& visit) const {
  for (std::size_t t = 0; t < source_->triangles.triangleCount; ++t)
    if (!visit(static_cast<std::uint32_t>(t))) return;
}

namespace {

RTCRayHit floatRayHit(const float origin[3], const float direction[3], float sFar) {
  RTCRayHit rayHit;
  rayHit.ray.org_x = origin[0];
  rayHit.ray.org_y = origin[1];
  rayHit.ray.org_z = origin[2];
  rayHit.ray.dir_x = direction[0];
  rayHit.ray.dir_y = direction[1];
  rayHit.ray.dir_z = direction[2];
  rayHit.ray.tnear = 0.0f;
  rayHit.ray.tfar = sFar;
  rayHit.ray.time = 0.0f;
  rayHit.ray.mask = ~0u;
  rayHit.ray.id = 0;
  rayHit.ray.flags = 0;
  rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rayHit.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rayHit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rayHit;
}

}  // namespace

EmbreeTriangles::Nearest EmbreeTriangles::nearest(const Ray& ray, double tMin, double tMax,
                                                  const ExactTriangleTest& exact) const {
  Nearest result;
  if (scene_ == nullptr || !(tMin < tMax)) return result;
  FloatRay floatCopy;
  const Copy copy = floatRay(ray, tMin, tMax, floatCopy);
  if (copy == Copy::nothingToMeet) return result;
  if (copy == Copy::notRepresentable) {
    everyTriangle([&](std::uint32_t triangle) {
      double t;
      if (exact.test(triangle, tMin, tMax, t) &&
          (!result.found || t < result.t || (t == result.t && triangle < result.triangle))) {
        result = Nearest{true, triangle, t};
      }
      return true;
    });
    return result;
  }
  Query query;
  rtcInitIntersectContext(&query);
  query.exact = &exact;
  query.starts = starts_.data();
  query.t0 = floatCopy.t0;
  query.length = floatCopy.length;
  query.tMin = tMin;
  query.tMax = tMax;
  query.margin = margin_;
  query.sFar = floatCopy.sFar;
  RTCRayHit rayHit = floatRayHit(floatCopy.origin, floatCopy.direction, floatCopy.sFar);
  rtcIntersect1(scene_, &query, &rayHit);
  result.found = query.found;
  result.triangle = query.best;
  result.t = query.bestT;
  return result;
}

bool EmbreeTriangles::any(const Ray& ray, double tMin, double tMax,
                          const ExactTriangleTest& exact) const {
  if (scene_ == nullptr || !(tMin < tMax)) return false;
  FloatRay floatCopy;
  const Copy copy = floatRay(ray, tMin, tMax, floatCopy);
  if (copy == Copy::nothingToMeet) return false;
  if (copy == Copy::notRepresentable) {
    bool found = false;
    everyTriangle([&](std::uint32_t triangle) {
      double t;
      found = exact.test(triangle, tMin, tMax, t);
      return !found;
    });
    return found;
  }
  Query query;
  rtcInitIntersectContext(&query);
  query.exact = &exact;
  query.starts = starts_.data();
  query.t0 = floatCopy.t0;
  query.length = floatCopy.length;
  query.tMin = tMin;
  query.tMax = tMax;
  query.margin = margin_;
  RTCRay occlusionRay = floatRayHit(floatCopy.origin, floatCopy.direction, floatCopy.sFar).ray;
  rtcOccluded1(scene_, &query, &occlusionRay);
  return query.found;
}

}  // namespace hillray
