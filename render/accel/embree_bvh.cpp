#include "render/accel/embree_bvh.hpp"

#include "render/accel/embree_device.hpp"
#include "render/accel/ray_box.hpp"
#include "render/float_error.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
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

// std::nextafter(f, +infinity), inline (the library call cost a per-ray function call).
float stepUp(float f) {
  if (f == floatInfinity) return f;
  if (f == 0.0f) return std::numeric_limits<float>::denorm_min();
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  bits += f > 0.0f ? 1u : ~0u;  // a NaN stays a NaN
  std::memcpy(&f, &bits, sizeof bits);
  return f;
}

// The float nearest x, then one step up (or down): no less (no more) than x.
float roundUp(double x) { return stepUp(static_cast<float>(x)); }
float roundDown(double x) { return -stepUp(static_cast<float>(-x)); }

double maxNorm(const Vec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// 2^k with 2^k <= x < 2^(k+1), and 2^-k, for a finite x > 0 (both normal: otherwise x itself
// and 1 / x, still a scale that keeps x's vector from overflowing).
struct PowerOfTwo {
  double value, inverse;
};
PowerOfTwo powerOfTwoBelow(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const std::uint64_t biased = (bits >> 52) & 0x7ff;
  if (biased <= 1 || biased >= 2046) return {x, 1.0 / x};
  const std::uint64_t valueBits = biased << 52, inverseBits = (2046 - biased) << 52;
  PowerOfTwo p;
  std::memcpy(&p.value, &valueBits, sizeof valueBits);
  std::memcpy(&p.inverse, &inverseBits, sizeof inverseBits);
  return p;
}

// What the bounds callback reads, during the build only.
struct BuildSource {
  const std::function<Bounds3(std::uint32_t)>* boxOf;
  const std::vector<std::uint32_t>* inside;  // Embree's primitive -> the owner's (empty: same)
  double margin;
};

std::uint32_t ownersPrimitive(const std::vector<std::uint32_t>& inside, std::uint32_t embreePrimitive) {
  return inside.empty() ? embreePrimitive : inside[embreePrimitive];
}

void primitiveBounds(const RTCBoundsFunctionArguments* args) {
  const BuildSource& source = *static_cast<const BuildSource*>(args->geometryUserPtr);
  const Bounds3 box = (*source.boxOf)(ownersPrimitive(*source.inside, args->primID));
  RTCBounds& out = *args->bounds_o;
  out.lower_x = roundDown(box.lower.x - source.margin);
  out.lower_y = roundDown(box.lower.y - source.margin);
  out.lower_z = roundDown(box.lower.z - source.margin);
  out.upper_x = roundUp(box.upper.x + source.margin);
  out.upper_y = roundUp(box.upper.y + source.margin);
  out.upper_z = roundUp(box.upper.z + source.margin);
}

}  // namespace

// The float copy of a ray, starting at t0 of the exact ray and parameterised by distance s:
// exact t = t0 + s / length.
struct EmbreeBvh::FloatRay {
  float origin[3];
  float direction[3];
  float sFar = 0.0f;
  double t0 = 0.0;
  double length = 1.0;  // |d| of the exact ray
};

struct EmbreeBvh::Query {
  const PrimitiveTest* test = nullptr;
  double t0 = 0.0, length = 1.0;  // the float copy's start and parameter scale (FloatRay)
  double tMin = 0.0, tMax = infinity;

  // The answer so far.
  Nearest best;
  float sFar = floatInfinity;  // Embree's tfar, as this query keeps it

  bool better(double t, std::uint32_t id) const {
    return !best.found || t < best.t || (t == best.t && id < best.id);
  }

  // Tests one primitive exactly and keeps its hit if it beats the best so far; whether it did.
  bool offer(std::uint32_t primitive) {
    double t;
    std::uint32_t id;
    const double limit = best.found ? best.t : tMax;
    if (!test->test(primitive, tMin, limit, best.found, t, id) || !better(t, id)) return false;
    best = EmbreeBvh::Nearest{true, primitive, id, t};
    return true;
  }
};

// A ray's or a packet's queries: the ray in Embree's slot k carries, as its id, the index
// into `queries` of its own.
struct EmbreeBvh::Context : RTCIntersectContext {
  Query* queries = nullptr;
  const std::vector<std::uint32_t>* inside = nullptr;  // EmbreeBvh::inside_
  double margin = 0.0;
};

namespace {

using Query = EmbreeBvh::Query;
using Context = EmbreeBvh::Context;

// Called with one ray (rtcIntersect1) or several slots of a packet, those of `valid`: each
// valid slot's own query is offered the primitive (embree_bvh.hpp, "Packets").
void intersectPrimitive(const RTCIntersectFunctionNArguments* args) {
  const Context& context = *static_cast<const Context*>(args->context);
  const std::uint32_t primitive = ownersPrimitive(*context.inside, args->primID);
  RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned k = 0; k < args->N; ++k) {
    if (args->valid[k] == 0) continue;
    Query& query = context.queries[RTCRayN_id(rays, args->N, k)];
    if (!query.offer(primitive)) continue;
    query.sFar = std::min(query.sFar, roundUp((query.best.t - query.t0) * query.length + 2.0 * context.margin));
    RTCRayN_tfar(rays, args->N, k) = query.sFar;
    RTCHitN_geomID(hits, args->N, k) = args->geomID;
    RTCHitN_primID(hits, args->N, k) = args->primID;
  }
}

void occludedPrimitive(const RTCOccludedFunctionNArguments* args) {
  const Context& context = *static_cast<const Context*>(args->context);
  const std::uint32_t primitive = ownersPrimitive(*context.inside, args->primID);
  for (unsigned k = 0; k < args->N; ++k) {
    if (args->valid[k] == 0) continue;
    Query& query = context.queries[RTCRayN_id(args->ray, args->N, k)];
    if (!query.test->any(primitive, query.tMin, query.tMax)) continue;
    query.best.found = true;
    RTCRayN_tfar(args->ray, args->N, k) = -floatInfinity;  // Embree's "occluded"
  }
}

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

// Slot k of an Embree packet of rays (RTCRay4, 8, 16) from a float copy.
template <class RayPacket>
void setRaySlot(RayPacket& ray, unsigned k, const float origin[3], const float direction[3], float sFar,
                unsigned id) {
  ray.org_x[k] = origin[0];
  ray.org_y[k] = origin[1];
  ray.org_z[k] = origin[2];
  ray.dir_x[k] = direction[0];
  ray.dir_y[k] = direction[1];
  ray.dir_z[k] = direction[2];
  ray.tnear[k] = 0.0f;
  ray.tfar[k] = sFar;
  ray.time[k] = 0.0f;
  ray.mask[k] = ~0u;
  ray.id[k] = id;
  ray.flags[k] = 0;
}

// Slot k of an Embree packet of N rays and hits (RTCRayHit4, 8, 16) from a float copy.
template <unsigned N, class Packet>
void setSlot(Packet& packet, unsigned k, const float origin[3], const float direction[3], float sFar,
             unsigned id) {
  setRaySlot(packet.ray, k, origin, direction, sFar, id);
  packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
  packet.hit.primID[k] = RTC_INVALID_GEOMETRY_ID;
  packet.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
}

}  // namespace

EmbreeBvh::EmbreeBvh() = default;

EmbreeBvh::EmbreeBvh(std::size_t count, const std::function<Bounds3(std::uint32_t)>& boxOf,
                     const char* name)
    : count_(count) {
  if (count == 0) return;
  for (std::uint32_t i = 0; i < count; ++i) {
    const Bounds3 box = boxOf(i);
    if (std::max(maxNorm(box.lower), maxNorm(box.upper)) > embreeRange) {
      outside_.push_back(i);
    } else {
      bounds_.include(box);
    }
  }
  if (!outside_.empty()) {
    std::size_t next = 0;
    for (std::uint32_t i = 0; i < count; ++i) {
      if (next < outside_.size() && outside_[next] == i) {
        ++next;
      } else {
        inside_.push_back(i);
      }
    }
    if (inside_.empty()) return;
  }
  const std::size_t embreeCount = count - outside_.size();
  const double s = std::max(maxNorm(bounds_.lower), maxNorm(bounds_.upper));
  const double l = glm::length(bounds_.upper - bounds_.lower);
  margin_ = marginScale * (s + l);
  reach_ = s + l;
  BuildSource source{&boxOf, &inside_, margin_};

  const std::lock_guard lock(buildMutex);
  const std::int64_t before = embreeBytesInUse();
  RTCDevice device = embreeDevice();
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_COMPACT);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_MEDIUM);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned>(embreeCount));
  rtcSetGeometryUserData(geometry, &source);
  rtcSetGeometryBoundsFunction(geometry, primitiveBounds, nullptr);
  rtcSetGeometryIntersectFunction(geometry, intersectPrimitive);
  rtcSetGeometryOccludedFunction(geometry, occludedPrimitive);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene, geometry);
  rtcCommitScene(scene);
  rtcSetGeometryUserData(geometry, nullptr);  // `source` is gone after the build
  rtcReleaseGeometry(geometry);
  try {
    throwIfEmbreeError(name);
  } catch (...) {
    rtcReleaseScene(scene);
    throw;
  }
  scene_ = scene;
  embreeBytes_ = std::size_t(std::max<std::int64_t>(0, embreeBytesInUse() - before));
  builds.fetch_add(1, std::memory_order_relaxed);
}

EmbreeBvh::~EmbreeBvh() {
  if (scene_ != nullptr) rtcReleaseScene(scene_);
}

EmbreeBvh::EmbreeBvh(EmbreeBvh&& other) noexcept { *this = std::move(other); }

EmbreeBvh& EmbreeBvh::operator=(EmbreeBvh&& other) noexcept {
  if (this == &other) return *this;
  if (scene_ != nullptr) rtcReleaseScene(scene_);
  scene_ = std::exchange(other.scene_, nullptr);
  count_ = std::exchange(other.count_, 0);
  inside_ = std::move(other.inside_);
  outside_ = std::move(other.outside_);
  bounds_ = other.bounds_;
  margin_ = other.margin_;
  reach_ = other.reach_;
  embreeBytes_ = std::exchange(other.embreeBytes_, 0);
  return *this;
}

std::uint64_t EmbreeBvh::buildCount() { return builds.load(std::memory_order_relaxed); }

EmbreeBvh::Copy EmbreeBvh::floatRay(const Ray& ray, double tMin, double tMax, FloatRay& out) const {
  const double largest = maxNorm(ray.direction);
  if (!(largest > 0.0)) return Copy::nothingToMeet;
  double nearT = tMin, farT = tMax;
  // From tMin, unless that is farther out than S + L: then from the box entry (file comment).
  // The box of all primitives widened by the margin, as each primitive's is: a triangle test
  // closed under the ray's own error bound (triangle_mesh.cpp) meets a ray that skims the box
  // just outside it, by far less than the margin.
  Bounds3 widened = bounds_;
  widened.lower -= Vec3(margin_);
  widened.upper += Vec3(margin_);
  if (maxNorm(ray.origin + tMin * ray.direction) > reach_ &&
      !RayBoxTest(ray).clip(widened, nearT, farT)) {
    return Copy::nothingToMeet;
  }
  // Scaled by a power of two near 1 / largest first (exact: no rounding, no division), so the
  // length cannot overflow; then one division for the unit direction and 1 / length (a few
  // 2^-53 more in the direction and the length: nothing beside the margin).
  const PowerOfTwo scale = powerOfTwoBelow(largest);
  const Vec3 scaled = ray.direction * scale.inverse;
  const double scaledLength = glm::length(scaled);
  const double inverseScaledLength = 1.0 / scaledLength;
  out.length = scaledLength * scale.value;
  const Vec3 unit = scaled * inverseScaledLength;
  out.t0 = nearT - 2.0 * margin_ * (inverseScaledLength * scale.inverse);
  const Point3 start = ray.origin + out.t0 * ray.direction;
  // The start's own rounding (a distant origin cancels against a long t0) must stay well
  // inside the margin.
  const double startError =
      gamma(3) * (maxNorm(ray.origin) + std::abs(out.t0) * largest);
  bool finite = startError <= 0.125 * margin_;
  for (int a = 0; a < 3; ++a) {
    out.origin[a] = static_cast<float>(start[a]);
    out.direction[a] = static_cast<float>(unit[a]);
    // Every start made from a finite ray lies within 8 embreeRange = 2^60, inside Embree's
    // FLT_LARGE (header comment): a check for non-finite rays, not a bound that ever cuts.
    finite = finite && std::abs(out.origin[a]) <= float(8 * embreeRange) && std::isfinite(out.direction[a]);
  }
  out.sFar = farT == infinity ? floatInfinity : roundUp((farT - out.t0) * out.length + 2.0 * margin_);
  finite = finite && !std::isnan(out.sFar);
  return finite ? Copy::made : Copy::notRepresentable;
}

bool EmbreeBvh::begin(const Ray& ray, double tMin, double tMax, const PrimitiveTest& test,
                      Query& query, FloatRay& copy) const {
  query.test = &test;
  query.tMin = tMin;
  query.tMax = tMax;
  if (count_ == 0 || !(tMin < tMax)) return false;
  for (const std::uint32_t p : outside_) query.offer(p);
  if (scene_ == nullptr) return false;
  const Copy made = floatRay(ray, tMin, tMax, copy);
  if (made == Copy::nothingToMeet) return false;
  if (made == Copy::notRepresentable) {
    for (std::uint32_t i = 0; i < count_ - outside_.size(); ++i) query.offer(ownersPrimitive(inside_, i));
    return false;
  }
  query.t0 = copy.t0;
  query.length = copy.length;
  query.sFar = copy.sFar;
  return true;
}

EmbreeBvh::Nearest EmbreeBvh::nearest(const Ray& ray, double tMin, double tMax,
                                      const PrimitiveTest& test) const {
  Query query;
  FloatRay floatCopy;
  if (!begin(ray, tMin, tMax, test, query, floatCopy)) return query.best;
  Context context;
  rtcInitIntersectContext(&context);
  context.queries = &query;
  context.inside = &inside_;
  context.margin = margin_;
  RTCRayHit rayHit = floatRayHit(floatCopy.origin, floatCopy.direction, floatCopy.sFar);
  rtcIntersect1(scene_, &context, &rayHit);
  return query.best;
}

std::uint32_t EmbreeBvh::nearestPacket(std::span<const Ray> rays, double tMin,
                                       std::span<const double> tMax, std::uint32_t lanes,
                                       std::span<const PrimitiveTest* const> tests,
                                       std::span<Nearest> out) const {
  Query queries[32];
  FloatRay copies[32];
  unsigned traced[32];  // the lanes that go through Embree
  unsigned count = 0;
  for (std::uint32_t left = lanes; left != 0; left &= left - 1) {
    const unsigned i = unsigned(std::countr_zero(left));
    if (begin(rays[i], tMin, tMax[i], *tests[i], queries[i], copies[i])) traced[count++] = i;
  }
  Context context;
  rtcInitIntersectContext(&context);
  // Incoherent, though camera rays are not: with the coherent hint Embree's packet traversal
  // offered a camera ray 1.3 runs of triangles on the bench's sphere against 0.77 alone (the
  // packet's order of the nodes is not each ray's own near-first order), and the exact tests
  // of the extra runs cost more than the shared traversal saved; with this one, 0.77, and the
  // packets took 6 % less time (mesh_render_bench, docs/tracing-speed.md).
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  context.queries = queries;
  context.inside = &inside_;
  context.margin = margin_;
  // Packets of 4, 8 or 16 as many as there are; a lone ray as nearest() traces it. Slots past
  // the rays are invalid, filled with a copy of the first (Embree checks only valid ones, but
  // a valid-looking ray costs nothing).
  auto tracePacket = [&]<unsigned N, class Packet>(const unsigned* slots, unsigned n, Packet& packet,
                                                   void (*intersect)(const int*, RTCScene,
                                                                     RTCIntersectContext*, Packet*)) {
    alignas(64) int valid[N];
    for (unsigned k = 0; k < N; ++k) {
      const unsigned lane = slots[k < n ? k : 0];
      setSlot<N>(packet, k, copies[lane].origin, copies[lane].direction, copies[lane].sFar, lane);
      valid[k] = k < n ? -1 : 0;
    }
    intersect(valid, scene_, &context, &packet);
  };
  for (unsigned first = 0; first < count; first += packetWidth) {
    const unsigned n = std::min<unsigned>(count - first, packetWidth);
    const unsigned* slots = traced + first;
    if (n == 1) {
      RTCRayHit rayHit = floatRayHit(copies[slots[0]].origin, copies[slots[0]].direction, copies[slots[0]].sFar);
      rayHit.ray.id = slots[0];
      rtcIntersect1(scene_, &context, &rayHit);
    } else if (n <= 4) {
      alignas(16) RTCRayHit4 packet;
      tracePacket.operator()<4>(slots, n, packet, rtcIntersect4);
    } else if (n <= 8) {
      alignas(32) RTCRayHit8 packet;
      tracePacket.operator()<8>(slots, n, packet, rtcIntersect8);
    } else {
      alignas(64) RTCRayHit16 packet;
      tracePacket.operator()<16>(slots, n, packet, rtcIntersect16);
    }
  }
  std::uint32_t found = 0;
  for (std::uint32_t left = lanes; left != 0; left &= left - 1) {
    const unsigned i = unsigned(std::countr_zero(left));
    out[i] = queries[i].best;
    if (queries[i].best.found) found |= 1u << i;
  }
  return found;
}

EmbreeBvh::AnyStart EmbreeBvh::beginAny(const Ray& ray, double tMin, double tMax,
                                        const PrimitiveTest& test, Query& query,
                                        FloatRay& copy) const {
  if (count_ == 0 || !(tMin < tMax)) return AnyStart::clear;
  for (const std::uint32_t p : outside_)
    if (test.any(p, tMin, tMax)) return AnyStart::blocked;
  if (scene_ == nullptr) return AnyStart::clear;
  const Copy made = floatRay(ray, tMin, tMax, copy);
  if (made == Copy::nothingToMeet) return AnyStart::clear;
  if (made == Copy::notRepresentable) {
    for (std::uint32_t i = 0; i < count_ - outside_.size(); ++i)
      if (test.any(ownersPrimitive(inside_, i), tMin, tMax)) return AnyStart::blocked;
    return AnyStart::clear;
  }
  query.test = &test;
  query.tMin = tMin;
  query.tMax = tMax;
  return AnyStart::traced;
}

bool EmbreeBvh::any(const Ray& ray, double tMin, double tMax, const PrimitiveTest& test) const {
  Query query;
  FloatRay floatCopy;
  const AnyStart start = beginAny(ray, tMin, tMax, test, query, floatCopy);
  if (start != AnyStart::traced) return start == AnyStart::blocked;
  Context context;
  rtcInitIntersectContext(&context);
  context.queries = &query;
  context.inside = &inside_;
  context.margin = margin_;
  RTCRay occlusionRay = floatRayHit(floatCopy.origin, floatCopy.direction, floatCopy.sFar).ray;
  rtcOccluded1(scene_, &context, &occlusionRay);
  return query.best.found;
}

std::uint32_t EmbreeBvh::anyPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                   std::uint32_t lanes, std::span<const PrimitiveTest* const> tests) const {
  Query queries[32];
  FloatRay copies[32];
  unsigned traced[32];  // the lanes that go through Embree
  unsigned count = 0;
  std::uint32_t blocked = 0;
  for (std::uint32_t left = lanes; left != 0; left &= left - 1) {
    const unsigned i = unsigned(std::countr_zero(left));
    switch (beginAny(rays[i], tMin, tMax[i], *tests[i], queries[i], copies[i])) {
      case AnyStart::blocked: blocked |= 1u << i; break;
      case AnyStart::clear: break;
      case AnyStart::traced: traced[count++] = i; break;
    }
  }
  if (count == 0) return blocked;
  Context context;
  rtcInitIntersectContext(&context);  // incoherent, as nearestPacket's
  context.queries = queries;
  context.inside = &inside_;
  context.margin = margin_;
  // Packets of 4, 8 or 16 as many as there are, slots past the rays invalid (nearestPacket);
  // a lone ray as any() traces it.
  auto tracePacket = [&]<unsigned N, class Packet>(const unsigned* slots, unsigned n, Packet& packet,
                                                   void (*occluded)(const int*, RTCScene,
                                                                    RTCIntersectContext*, Packet*)) {
    alignas(64) int valid[N];
    for (unsigned k = 0; k < N; ++k) {
      const unsigned lane = slots[k < n ? k : 0];
      setRaySlot(packet, k, copies[lane].origin, copies[lane].direction, copies[lane].sFar, lane);
      valid[k] = k < n ? -1 : 0;
    }
    occluded(valid, scene_, &context, &packet);
  };
  for (unsigned first = 0; first < count; first += packetWidth) {
    const unsigned n = std::min<unsigned>(count - first, packetWidth);
    const unsigned* slots = traced + first;
    if (n == 1) {
      RTCRay occlusionRay = floatRayHit(copies[slots[0]].origin, copies[slots[0]].direction, copies[slots[0]].sFar).ray;
      occlusionRay.id = slots[0];
      rtcOccluded1(scene_, &context, &occlusionRay);
    } else if (n <= 4) {
      alignas(16) RTCRay4 packet;
      tracePacket.operator()<4>(slots, n, packet, rtcOccluded4);
    } else if (n <= 8) {
      alignas(32) RTCRay8 packet;
      tracePacket.operator()<8>(slots, n, packet, rtcOccluded8);
    } else {
      alignas(64) RTCRay16 packet;
      tracePacket.operator()<16>(slots, n, packet, rtcOccluded16);
    }
  }
  for (unsigned k = 0; k < count; ++k)
    if (queries[traced[k]].best.found) blocked |= 1u << traced[k];
  return blocked;
}

}  // namespace hillray
