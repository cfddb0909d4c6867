#include "render/accel/embree_bvh.hpp"

#include "render/accel/embree_device.hpp"
#include "render/accel/ray_box.hpp"
#include "render/cpu_features.hpp"
#include "render/float_error.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <immintrin.h>
#include <limits>
#include <memory>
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
[[gnu::always_inline]] inline float stepUp(float f) {
  if (f == floatInfinity) return f;
  if (f == 0.0f) return std::numeric_limits<float>::denorm_min();
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  bits += f > 0.0f ? 1u : ~0u;  // a NaN stays a NaN
  std::memcpy(&f, &bits, sizeof bits);
  return f;
}

// The float nearest x, then one step up (or down): no less (no more) than x.
[[gnu::always_inline]] inline float roundUp(double x) { return stepUp(static_cast<float>(x)); }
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

// Whether the ray's own error bound (Ray::originError + t directionError per coordinate, the
// bound the exact test closes its triangles under) stays within margin / 8 wherever that test
// reads it (header comment). The test reads it at t of a triangle's corner on the axis of the
// direction's largest component: at most (|origin| + S) / |direction| in max norm, the corner
// being inside the box of all primitives, so the bound there is at most originError +
// that t * directionError (a few 2^-53 of it in this arithmetic: nothing beside margin / 8).
// `originNorm` and `largest` are the max norms of the ray's origin and direction. A ray
// without error (a world ray) pays two compares.
[[gnu::always_inline]] inline bool ownErrorFits(const Ray& ray, double originNorm, double largest,
                                                double extent, double margin) {
  const Vec3& o = ray.originError;
  const Vec3& d = ray.directionError;
  double bound = std::max(std::max(o.x, o.y), o.z);  // (bounds: no sign to drop)
  const double directionErrorNorm = std::max(std::max(d.x, d.y), d.z);
  if (directionErrorNorm != 0.0) bound += (originNorm + extent) / largest * directionErrorNorm;
  return bound <= 0.125 * margin;
}

// What floatRay computes after the direction's scaling, from the start, the unit direction,
// t0, the length, the far t, the start's rounding bound and whether the ray's own error fits
// (ownErrorFits); the four-wide form does the same four lanes at a time. A ray whose start
// or own error does not fit within the margin is notRepresentable: answered by testing every
// primitive.
[[gnu::always_inline]] inline EmbreeBvh::Copy finishCopy(const double start[3], const double unit[3],
                                                         double t0, double length, double farT,
                                                         double startError, bool errorFits,
                                                         double margin, EmbreeBvh::FloatRay& out) {
  using Copy = EmbreeBvh::Copy;
  out.t0 = t0;
  out.length = length;
  bool finite = startError <= 0.125 * margin && errorFits;
  for (int a = 0; a < 3; ++a) {
    out.origin[a] = static_cast<float>(start[a]);
    out.direction[a] = static_cast<float>(unit[a]);
    // Every start made from a finite ray lies within 8 embreeRange = 2^60, inside Embree's
    // FLT_LARGE (header comment): a check for non-finite rays, not a bound that ever cuts.
    finite = finite && std::abs(out.origin[a]) <= float(8 * EmbreeBvh::embreeRange) && std::isfinite(out.direction[a]);
  }
  out.sFar = farT == infinity ? floatInfinity : roundUp((farT - t0) * length + 2.0 * margin);
  finite = finite && !std::isnan(out.sFar);
  return finite ? Copy::made : Copy::notRepresentable;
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

void primitiveBounds(const RTCBoundsFunctionArguments* args) noexcept {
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
  // A packet's exact tests, all of a callback's valid slots in one call (tMin: the packet's);
  // null for a lone ray, whose query's own test is asked.
  const PrimitivePacketTest* packet = nullptr;
  double tMin = 0.0;
  const std::vector<std::uint32_t>* inside = nullptr;  // EmbreeBvh::inside_
  double margin = 0.0;
};

namespace {

using Query = EmbreeBvh::Query;
using Context = EmbreeBvh::Context;

// A packet's valid slots, from `first` on, up to PrimitivePacketTest::maxLanes of them: their
// lanes (the queries' indices) and slots. Returns how many; `next` is the slot after them.
unsigned validSlots(RTCRayN* rays, const int* valid, unsigned n, unsigned first, unsigned& next,
                    unsigned* lanes, unsigned* slots) {
  unsigned count = 0;
  unsigned k = first;
  for (; k < n && count < PrimitivePacketTest::maxLanes; ++k) {
    if (valid[k] == 0) continue;
    lanes[count] = RTCRayN_id(rays, n, k);
    slots[count++] = k;
  }
  next = k;
  return count;
}

// Slot `slot`'s query has a new best hit: the float copy's far limit is lowered to it (with
// twice the margin, rounded up) and Embree is told of the hit in that slot.
inline void keepBest(Query& query, const Context& context, const RTCIntersectFunctionNArguments* args,
                     RTCRayN* rays, RTCHitN* hits, unsigned slot) {
  query.sFar = std::min(query.sFar, roundUp((query.best.t - query.t0) * query.length + 2.0 * context.margin));
  RTCRayN_tfar(rays, args->N, slot) = query.sFar;
  RTCHitN_geomID(hits, args->N, slot) = args->geomID;
  RTCHitN_primID(hits, args->N, slot) = args->primID;
}

// A packet's callback: its valid slots' queries through the packet's exact tests in one call
// each run of up to maxLanes, each lane with its own limit, and each lane's hit kept as
// Query::offer keeps it (the same comparisons on the same values).
void intersectPrimitiveLanes(const Context& context, const RTCIntersectFunctionNArguments* args,
                             std::uint32_t primitive) {
  RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
  unsigned lanes[PrimitivePacketTest::maxLanes], slots[PrimitivePacketTest::maxLanes];
  double limit[PrimitivePacketTest::maxLanes], t[PrimitivePacketTest::maxLanes];
  std::uint32_t id[PrimitivePacketTest::maxLanes];
  for (unsigned next = 0; next < args->N;) {
    const unsigned count = validSlots(rays, args->valid, args->N, next, next, lanes, slots);
    if (count == 0) continue;
    std::uint32_t include = 0;
    for (unsigned k = 0; k < count; ++k) {
      const Query& query = context.queries[lanes[k]];
      limit[k] = query.best.found ? query.best.t : query.tMax;
      include |= std::uint32_t(query.best.found) << k;
    }
    const std::uint32_t found = context.packet->test(primitive, lanes, count, context.tMin, limit, include, t, id);
    for (std::uint32_t left = found; left != 0; left &= left - 1) {
      const unsigned k = unsigned(std::countr_zero(left));
      Query& query = context.queries[lanes[k]];
      if (!query.better(t[k], id[k])) continue;
      query.best = EmbreeBvh::Nearest{true, primitive, id[k], t[k]};
      keepBest(query, context, args, rays, hits, slots[k]);
    }
  }
}

// Called with one ray (rtcIntersect1) or several slots of a packet, those of `valid`: each
// valid slot's own query is offered the primitive (embree_bvh.hpp, "Packets"), a packet's
// lanes in one call (intersectPrimitiveLanes).
void intersectPrimitive(const RTCIntersectFunctionNArguments* args) noexcept {
  const Context& context = *static_cast<const Context*>(args->context);
  const std::uint32_t primitive = ownersPrimitive(*context.inside, args->primID);
  if (context.packet != nullptr) {
    intersectPrimitiveLanes(context, args, primitive);
    return;
  }
  RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned k = 0; k < args->N; ++k) {
    if (args->valid[k] == 0) continue;
    Query& query = context.queries[RTCRayN_id(rays, args->N, k)];
    if (!query.offer(primitive)) continue;
    keepBest(query, context, args, rays, hits, k);
  }
}

void occludedPrimitive(const RTCOccludedFunctionNArguments* args) noexcept {
  const Context& context = *static_cast<const Context*>(args->context);
  const std::uint32_t primitive = ownersPrimitive(*context.inside, args->primID);
  if (context.packet != nullptr) {
    // A packet's valid slots through its exact tests in one call (intersectPrimitiveLanes).
    unsigned lanes[PrimitivePacketTest::maxLanes], slots[PrimitivePacketTest::maxLanes];
    double tMax[PrimitivePacketTest::maxLanes];
    for (unsigned next = 0; next < args->N;) {
      const unsigned count = validSlots(args->ray, args->valid, args->N, next, next, lanes, slots);
      if (count == 0) continue;
      for (unsigned k = 0; k < count; ++k) tMax[k] = context.queries[lanes[k]].tMax;
      const std::uint32_t blocked = context.packet->any(primitive, lanes, count, context.tMin, tMax);
      for (std::uint32_t left = blocked; left != 0; left &= left - 1) {
        const unsigned k = unsigned(std::countr_zero(left));
        context.queries[lanes[k]].best.found = true;
        RTCRayN_tfar(args->ray, args->N, slots[k]) = -floatInfinity;  // Embree's "occluded"
      }
    }
    return;
  }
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

// One lane of a packet's exact tests as a PrimitiveTest, for begin's and beginAny's offers
// outside Embree (the primitives past embreeRange, a ray tested against every primitive).
class LaneTest final : public PrimitiveTest {
 public:
  LaneTest(const PrimitivePacketTest& packet, unsigned lane) : packet_(&packet), lane_(lane) {}

  bool test(std::uint32_t primitive, double tMin, double tMax, bool includeTMax, double& t,
            std::uint32_t& id) const override {
    return packet_->test(primitive, &lane_, 1, tMin, &tMax, includeTMax ? 1u : 0u, &t, &id) != 0;
  }
  bool any(std::uint32_t primitive, double tMin, double tMax) const override {
    return packet_->any(primitive, &lane_, 1, tMin, &tMax) != 0;
  }

 private:
  const PrimitivePacketTest* packet_;
  unsigned lane_;
};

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
  extent_ = s;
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
  extent_ = other.extent_;
  embreeBytes_ = std::exchange(other.embreeBytes_, 0);
  return *this;
}

std::uint64_t EmbreeBvh::buildCount() { return builds.load(std::memory_order_relaxed); }

EmbreeBvh::Copy EmbreeBvh::floatRay(const Ray& ray, double tMin, double tMax, FloatRay& out) const {
  const double largest = maxNorm(ray.direction);
  if (!(largest > 0.0)) return Copy::nothingToMeet;
  double nearT = tMin, farT = tMax;
  const double originNorm = maxNorm(ray.origin);
  const bool errorFits = ownErrorFits(ray, originNorm, largest, extent_, margin_);
  // From tMin, unless that is farther out than S + L: then from the box entry (file comment).
  // The box of all primitives widened by the margin, as each primitive's is: a triangle test
  // closed under the ray's own error bound (triangle_mesh.cpp) meets a ray that skims the box
  // just outside it, by far less than the margin when that bound fits (errorFits; else the
  // ray is tested against every primitive, finishCopy, and not clipped here).
  Bounds3 widened = bounds_;
  widened.lower -= Vec3(margin_);
  widened.upper += Vec3(margin_);
  if (errorFits && maxNorm(ray.origin + tMin * ray.direction) > reach_ &&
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
      gamma(3) * (originNorm + std::abs(out.t0) * largest);
  const double startCoordinates[3] = {start.x, start.y, start.z};
  const double unitCoordinates[3] = {unit.x, unit.y, unit.z};
  return finishCopy(startCoordinates, unitCoordinates, out.t0, out.length, farT, startError, errorFits, margin_,
                    out);
}

void EmbreeBvh::floatRays(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                          const unsigned* lanes, unsigned count, bool fourAtATime, FloatRay* copies,
                          Copy* made) const {
  unsigned left[32];
  unsigned leftCount = count;
  const unsigned* rest = lanes;
  if (fourAtATime) {
    leftCount = floatRaysFourAtATime(rays, tMin, tMax, lanes, count, copies, made, left);
    rest = left;
  }
  for (unsigned k = 0; k < leftCount; ++k) {
    const unsigned i = rest[k];
    made[i] = floatRay(rays[i], tMin, tMax[i], copies[i]);
  }
}

// floatRay's arithmetic for four rays to an AVX register, in its order (the target attribute
// enables AVX for this function only, not FMA: nothing is contracted). Lanes it does not
// cover go through floatRay after it returns. The tail of the copy (ownErrorFits and
// finishCopy: the roundings to float, the far limit's step up, the checks) is four lanes at a
// time too, the same operations on the same values; as scalar code per lane it was over 40 %
// of this function's time. _mm256_max_pd of the magnitudes is std::max's value for numbers (a
// NaN lane is not covered); the powers of two are floatRay's, from the exponent bits.
// (The loads below read a ray's origin and direction, and its two error bounds, as six
// doubles in a row; the stores write a copy's floats, and its two doubles, 16 bytes at a time.)
static_assert(offsetof(Ray, origin) == 0 && offsetof(Ray, direction) == 3 * sizeof(double) &&
              offsetof(Ray, originError) == 6 * sizeof(double) &&
              offsetof(Ray, directionError) == 9 * sizeof(double) && sizeof(Point3) == 3 * sizeof(double));
static_assert(offsetof(EmbreeBvh::FloatRay, origin) == 0 && offsetof(EmbreeBvh::FloatRay, direction) == 12 &&
              offsetof(EmbreeBvh::FloatRay, sFar) == 24 && offsetof(EmbreeBvh::FloatRay, t0) == 32 &&
              offsetof(EmbreeBvh::FloatRay, length) == 40);

namespace {
// std::max(a, b) lane by lane (the comment where it is used).
__attribute__((target("avx"))) inline __m256d stdMax(__m256d a, __m256d b) { return _mm256_max_pd(b, a); }
}  // namespace

__attribute__((target("avx"))) unsigned EmbreeBvh::floatRaysFourAtATime(
    std::span<const Ray> rays, double tMin, std::span<const double> tMax, const unsigned* lanes,
    unsigned count, FloatRay* copies, Copy* made, unsigned* left) const {
  unsigned leftCount = 0;
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d exponentMask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7ff0000000000000));
  const __m128i inverseBase = _mm_set1_epi64x(std::int64_t(2046) << 52);
  // Covered: 2^-1021 <= largest < 2^1023 (biased exponent 2 to 2045, floatRay's powerOfTwoBelow
  // from the bits), and a start at tMin within S + L (no box entry).
  const __m256d smallest = _mm256_set1_pd(0x1p-1021), beyond = _mm256_set1_pd(0x1p1023);
  const __m256d reach = _mm256_set1_pd(reach_);
  const __m256d nearT = _mm256_set1_pd(tMin);
  const __m256d twoMargin = _mm256_set1_pd(2.0 * margin_);
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d gamma3 = _mm256_set1_pd(gamma(3));
  const __m256d extent = _mm256_set1_pd(extent_);
  const __m256d eighthMargin = _mm256_set1_pd(0.125 * margin_);
  const __m128 signFloat = _mm_set1_ps(-0.0f);
  const __m128 embreeLimit = _mm_set1_ps(float(8 * EmbreeBvh::embreeRange));
  const __m128 infinityFloat = _mm_set1_ps(floatInfinity);
  for (unsigned first = 0; first < count; first += 4) {
    const unsigned n = std::min(count - first, 4u);
    // The four rays' origins and directions, two 4-double loads a ray transposed into one
    // register per coordinate (lanes past n repeat the first). Written to a stack array as
    // scalars and loaded back four at a time, each load waited for its four stores (no store
    // forwarding across them): a quarter of this function's time.
    __m256d front[4], back[4];  // ray k's (ox, oy, oz, dx) and (oz, dx, dy, dz)
    for (unsigned k = 0; k < 4; ++k) {
      const Ray& ray = rays[lanes[first + (k < n ? k : 0)]];
      front[k] = _mm256_loadu_pd(&ray.origin.x);
      back[k] = _mm256_loadu_pd(&ray.origin.z);
    }
    const __m256d f01l = _mm256_unpacklo_pd(front[0], front[1]), f01h = _mm256_unpackhi_pd(front[0], front[1]);
    const __m256d f23l = _mm256_unpacklo_pd(front[2], front[3]), f23h = _mm256_unpackhi_pd(front[2], front[3]);
    const __m256d b01l = _mm256_unpacklo_pd(back[0], back[1]), b01h = _mm256_unpackhi_pd(back[0], back[1]);
    const __m256d b23l = _mm256_unpacklo_pd(back[2], back[3]), b23h = _mm256_unpackhi_pd(back[2], back[3]);
    __m256d origin[3], direction[3], magnitude[3];
    origin[0] = _mm256_permute2f128_pd(f01l, f23l, 0x20);
    origin[1] = _mm256_permute2f128_pd(f01h, f23h, 0x20);
    origin[2] = _mm256_permute2f128_pd(f01l, f23l, 0x31);
    direction[0] = _mm256_permute2f128_pd(f01h, f23h, 0x31);
    direction[1] = _mm256_permute2f128_pd(b01l, b23l, 0x31);
    direction[2] = _mm256_permute2f128_pd(b01h, b23h, 0x31);
    for (int a = 0; a < 3; ++a) magnitude[a] = _mm256_andnot_pd(sign, direction[a]);
    const __m256d largest = _mm256_max_pd(_mm256_max_pd(magnitude[0], magnitude[1]), magnitude[2]);
    __m256d covered = _mm256_and_pd(_mm256_cmp_pd(largest, smallest, _CMP_GE_OQ),
                                    _mm256_cmp_pd(largest, beyond, _CMP_LT_OQ));
    __m256d startNorm = _mm256_setzero_pd(), originNorm = _mm256_setzero_pd();
    for (int a = 0; a < 3; ++a) {
      const __m256d p = _mm256_add_pd(origin[a], _mm256_mul_pd(nearT, direction[a]));
      startNorm = _mm256_max_pd(startNorm, _mm256_andnot_pd(sign, p));
      covered = _mm256_and_pd(covered, _mm256_cmp_pd(p, p, _CMP_ORD_Q));  // (max drops a NaN)
      originNorm = _mm256_max_pd(originNorm, _mm256_andnot_pd(sign, origin[a]));
    }
    covered = _mm256_and_pd(covered, _mm256_cmp_pd(startNorm, reach, _CMP_LE_OQ));
    const int coveredLanes = _mm256_movemask_pd(covered);
    // The powers of two: 2^k from the exponent bits, 2^-k as (2046 - biased) << 52.
    const __m256d value = _mm256_and_pd(largest, exponentMask);
    const __m256i valueBits = _mm256_castpd_si256(value);
    const __m128i low = _mm_sub_epi64(inverseBase, _mm256_castsi256_si128(valueBits));
    const __m128i high = _mm_sub_epi64(inverseBase, _mm256_extractf128_si256(valueBits, 1));
    const __m256d inverse = _mm256_castsi256_pd(_mm256_insertf128_si256(_mm256_castsi128_si256(low), high, 1));
    __m256d scaled[3];
    for (int a = 0; a < 3; ++a) scaled[a] = _mm256_mul_pd(direction[a], inverse);
    const __m256d dot = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(scaled[0], scaled[0]),
                                                    _mm256_mul_pd(scaled[1], scaled[1])),
                                      _mm256_mul_pd(scaled[2], scaled[2]));
    const __m256d scaledLength = _mm256_sqrt_pd(dot);
    const __m256d inverseScaledLength = _mm256_div_pd(one, scaledLength);
    const __m256d length = _mm256_mul_pd(scaledLength, value);
    const __m256d t0 = _mm256_sub_pd(nearT, _mm256_mul_pd(twoMargin, _mm256_mul_pd(inverseScaledLength, inverse)));
    __m128 originFloat[3], directionFloat[3];
    for (int a = 0; a < 3; ++a) {
      directionFloat[a] = _mm256_cvtpd_ps(_mm256_mul_pd(scaled[a], inverseScaledLength));
      originFloat[a] = _mm256_cvtpd_ps(_mm256_add_pd(origin[a], _mm256_mul_pd(t0, direction[a])));
    }
    const __m256d startError =
        _mm256_mul_pd(gamma3, _mm256_add_pd(originNorm, _mm256_mul_pd(_mm256_andnot_pd(sign, t0), largest)));

    // ownErrorFits, four at a time: the four rays' own error bounds transposed as their
    // origins and directions are above (the same two loads a ray, 48 bytes further on).
    // std::max(a, b) is a < b ? b : a, which is _mm256_max_pd(b, a) (b > a ? b : a), a NaN or
    // an equal pair giving a, as std::max does.
    __m256d errorFront[4], errorBack[4];  // ray k's (oex, oey, oez, dex) and (oez, dex, dey, dez)
    for (unsigned k = 0; k < 4; ++k) {
      const Ray& ray = rays[lanes[first + (k < n ? k : 0)]];
      errorFront[k] = _mm256_loadu_pd(&ray.originError.x);
      errorBack[k] = _mm256_loadu_pd(&ray.originError.z);
    }
    const __m256d e01l = _mm256_unpacklo_pd(errorFront[0], errorFront[1]);
    const __m256d e01h = _mm256_unpackhi_pd(errorFront[0], errorFront[1]);
    const __m256d e23l = _mm256_unpacklo_pd(errorFront[2], errorFront[3]);
    const __m256d e23h = _mm256_unpackhi_pd(errorFront[2], errorFront[3]);
    const __m256d g01l = _mm256_unpacklo_pd(errorBack[0], errorBack[1]);
    const __m256d g01h = _mm256_unpackhi_pd(errorBack[0], errorBack[1]);
    const __m256d g23l = _mm256_unpacklo_pd(errorBack[2], errorBack[3]);
    const __m256d g23h = _mm256_unpackhi_pd(errorBack[2], errorBack[3]);
    __m256d bound = stdMax(stdMax(_mm256_permute2f128_pd(e01l, e23l, 0x20), _mm256_permute2f128_pd(e01h, e23h, 0x20)),
                           _mm256_permute2f128_pd(e01l, e23l, 0x31));
    const __m256d directionErrorNorm =
        stdMax(stdMax(_mm256_permute2f128_pd(e01h, e23h, 0x31), _mm256_permute2f128_pd(g01l, g23l, 0x31)),
               _mm256_permute2f128_pd(g01h, g23h, 0x31));
    // bound += (originNorm + extent) / largest * directionErrorNorm where that norm != 0 (a NaN
    // included, as in ownErrorFits); the division only where some lane needs it (a world ray
    // has no direction error).
    const __m256d withDirectionError = _mm256_cmp_pd(directionErrorNorm, _mm256_setzero_pd(), _CMP_NEQ_UQ);
    if (_mm256_movemask_pd(withDirectionError) != 0) {
      const __m256d reachT = _mm256_div_pd(_mm256_add_pd(originNorm, extent), largest);
      bound = _mm256_blendv_pd(bound, _mm256_add_pd(bound, _mm256_mul_pd(reachT, directionErrorNorm)),
                               withDirectionError);
    }
    // finishCopy's checks: the start's rounding and the own error within margin / 8, ...
    const int fitsLanes = _mm256_movemask_pd(_mm256_and_pd(_mm256_cmp_pd(startError, eighthMargin, _CMP_LE_OQ),
                                                           _mm256_cmp_pd(bound, eighthMargin, _CMP_LE_OQ)));
    // ... the float start inside Embree's range and the float direction finite, ...
    __m128 finite = _mm_castsi128_ps(_mm_set1_epi32(-1));
    for (int a = 0; a < 3; ++a) {
      finite = _mm_and_ps(finite, _mm_cmp_ps(_mm_andnot_ps(signFloat, originFloat[a]), embreeLimit, _CMP_LE_OQ));
      finite = _mm_and_ps(finite, _mm_cmp_ps(_mm_andnot_ps(signFloat, directionFloat[a]), infinityFloat, _CMP_LT_OQ));
    }
    // ... and the far limit: infinity for an infinite far t, else roundUp((farT - t0) length +
    // 2 margin), stepUp's cases lane by lane (infinity stays, a zero becomes the least
    // subnormal, any other value moves one step away from zero's side: bits + 1 above zero,
    // bits - 1 otherwise, a NaN staying a NaN), and not a NaN.
    const __m256d farT = _mm256_setr_pd(tMax[lanes[first]], tMax[lanes[first + (1 < n ? 1 : 0)]],
                                        tMax[lanes[first + (2 < n ? 2 : 0)]], tMax[lanes[first + (3 < n ? 3 : 0)]]);
    const __m128 rounded =
        _mm256_cvtpd_ps(_mm256_add_pd(_mm256_mul_pd(_mm256_sub_pd(farT, t0), length), twoMargin));
    const __m128i roundedBits = _mm_castps_si128(rounded);
    const __m128i step = _mm_sub_epi32(_mm_and_si128(_mm_castps_si128(_mm_cmp_ps(rounded, _mm_setzero_ps(), _CMP_GT_OQ)),
                                                     _mm_set1_epi32(2)),
                                       _mm_set1_epi32(1));
    __m128 far = _mm_castsi128_ps(_mm_add_epi32(roundedBits, step));
    far = _mm_blendv_ps(far, _mm_castsi128_ps(_mm_set1_epi32(1)), _mm_cmp_ps(rounded, _mm_setzero_ps(), _CMP_EQ_OQ));
    far = _mm_blendv_ps(far, rounded, _mm_cmp_ps(rounded, infinityFloat, _CMP_EQ_OQ));
    const __m256d farInfinite = _mm256_cmp_pd(farT, _mm256_set1_pd(infinity), _CMP_EQ_OQ);
    const __m128 farInfiniteFloat = _mm_shuffle_ps(_mm256_castps256_ps128(_mm256_castpd_ps(farInfinite)),
                                                   _mm256_extractf128_ps(_mm256_castpd_ps(farInfinite), 1),
                                                   _MM_SHUFFLE(2, 0, 2, 0));
    far = _mm_blendv_ps(far, infinityFloat, farInfiniteFloat);
    finite = _mm_and_ps(finite, _mm_cmp_ps(far, far, _CMP_ORD_Q));
    const int madeLanes = fitsLanes & _mm_movemask_ps(finite) & coveredLanes;

    // Each lane's copy written whole: its origin and direction[0] in one 16-byte store, then
    // direction[1], direction[2], sFar (and the padding after it), then t0 and the length.
    __m128 head[4] = {originFloat[0], originFloat[1], originFloat[2], directionFloat[0]};
    __m128 tail[4] = {directionFloat[1], directionFloat[2], far, _mm_setzero_ps()};
    _MM_TRANSPOSE4_PS(head[0], head[1], head[2], head[3]);
    _MM_TRANSPOSE4_PS(tail[0], tail[1], tail[2], tail[3]);
    const __m256d scaleLow = _mm256_unpacklo_pd(t0, length), scaleHigh = _mm256_unpackhi_pd(t0, length);
    const __m128d scale[4] = {_mm256_castpd256_pd128(scaleLow), _mm256_castpd256_pd128(scaleHigh),
                              _mm256_extractf128_pd(scaleLow, 1), _mm256_extractf128_pd(scaleHigh, 1)};
    for (unsigned k = 0; k < n; ++k) {
      const unsigned i = lanes[first + k];
      if ((coveredLanes >> k & 1) == 0) {
        left[leftCount++] = i;
        continue;
      }
      FloatRay& copy = copies[i];
      _mm_storeu_ps(copy.origin, head[k]);
      _mm_storeu_ps(&copy.direction[1], tail[k]);
      _mm_storeu_pd(&copy.t0, scale[k]);
      made[i] = (madeLanes >> k & 1) != 0 ? Copy::made : Copy::notRepresentable;
    }
  }
  return leftCount;
}

std::uint32_t EmbreeBvh::premakeCopies(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                       std::uint32_t lanes, FloatRay* copies, Copy* made) const {
  if (scene_ == nullptr || count_ == 0) return 0;
  unsigned asked[32];
  unsigned count = 0;
  std::uint32_t premade = 0;
  for (std::uint32_t left = lanes; left != 0; left &= left - 1) {
    const unsigned i = unsigned(std::countr_zero(left));
    if (!(tMin < tMax[i])) continue;
    asked[count++] = i;
    premade |= 1u << i;
  }
  floatRays(rays, tMin, tMax, asked, count, processorHasAvx(), copies, made);
  return premade;
}

bool EmbreeBvh::begin(const Ray& ray, double tMin, double tMax, const PrimitiveTest& test,
                      Query& query, FloatRay& copy, const Copy* premade) const {
  query.test = &test;
  query.tMin = tMin;
  query.tMax = tMax;
  query.best = Nearest{};
  query.sFar = floatInfinity;
  if (count_ == 0 || !(tMin < tMax)) return false;
  for (const std::uint32_t p : outside_) query.offer(p);
  if (scene_ == nullptr) return false;
  const Copy made = premade != nullptr ? *premade : floatRay(ray, tMin, tMax, copy);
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
                                       const PrimitivePacketTest& test,
                                       std::span<Nearest> out) const {
  UnsetLanes<Query, 32> queries;  // set by begin (beginAny) for the lanes asked
  UnsetLanes<LaneTest, 32> tests;  // the lanes asked only
  UnsetLanes<FloatRay, 32> copies;
  unsigned traced[32];  // the lanes that go through Embree
  unsigned count = 0;
  UnsetLanes<Copy, 32> made;  // for the lanes of `premade` only
  const std::uint32_t premade = premakeCopies(rays, tMin, tMax, lanes, copies.lanes, made.lanes);
  for (std::uint32_t left = lanes; left != 0; left &= left - 1) {
    const unsigned i = unsigned(std::countr_zero(left));
    const Copy* copy = (premade >> i & 1) != 0 ? &made[i] : nullptr;  // else begin makes it
    const LaneTest& laneTest = *std::construct_at(&tests[i], test, i);  // (it has a vtable)
    if (begin(rays[i], tMin, tMax[i], laneTest, queries[i], copies[i], copy)) traced[count++] = i;
  }
  Context context;
  rtcInitIntersectContext(&context);
  // Incoherent, though camera rays are not: with the coherent hint Embree's packet traversal
  // offered a camera ray 1.3 runs of triangles on the bench's sphere against 0.77 alone (the
  // packet's order of the nodes is not each ray's own near-first order), and the exact tests
  // of the extra runs cost more than the shared traversal saved; with this one, 0.77, and the
  // packets took 6 % less time (mesh_render_bench, docs/tracing-speed.md).
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  context.queries = queries.lanes;
  context.packet = &test;
  context.tMin = tMin;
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
                                        FloatRay& copy, const Copy* premade) const {
  if (count_ == 0 || !(tMin < tMax)) return AnyStart::clear;
  for (const std::uint32_t p : outside_)
    if (test.any(p, tMin, tMax)) return AnyStart::blocked;
  if (scene_ == nullptr) return AnyStart::clear;
  const Copy made = premade != nullptr ? *premade : floatRay(ray, tMin, tMax, copy);
  if (made == Copy::nothingToMeet) return AnyStart::clear;
  if (made == Copy::notRepresentable) {
    for (std::uint32_t i = 0; i < count_ - outside_.size(); ++i)
      if (test.any(ownersPrimitive(inside_, i), tMin, tMax)) return AnyStart::blocked;
    return AnyStart::clear;
  }
  query.test = &test;
  query.tMin = tMin;
  query.tMax = tMax;
  query.best = Nearest{};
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
                                   std::uint32_t lanes, const PrimitivePacketTest& test) const {
  UnsetLanes<Query, 32> queries;  // set by begin (beginAny) for the lanes asked
  UnsetLanes<LaneTest, 32> tests;  // the lanes asked only
  UnsetLanes<FloatRay, 32> copies;
  unsigned traced[32];  // the lanes that go through Embree
  unsigned count = 0;
  std::uint32_t blocked = 0;
  UnsetLanes<Copy, 32> made;  // for the lanes of `premade` only
  const std::uint32_t premade = premakeCopies(rays, tMin, tMax, lanes, copies.lanes, made.lanes);
  for (std::uint32_t left = lanes; left != 0; left &= left - 1) {
    const unsigned i = unsigned(std::countr_zero(left));
    const Copy* copy = (premade >> i & 1) != 0 ? &made[i] : nullptr;  // else beginAny makes it
    const LaneTest& laneTest = *std::construct_at(&tests[i], test, i);  // (it has a vtable)
    switch (beginAny(rays[i], tMin, tMax[i], laneTest, queries[i], copies[i], copy)) {
      case AnyStart::blocked: blocked |= 1u << i; break;
      case AnyStart::clear: break;
      case AnyStart::traced: traced[count++] = i; break;
    }
  }
  if (count == 0) return blocked;
  Context context;
  rtcInitIntersectContext(&context);
  // Coherent, unlike nearestPacket's: an any-hit answer has no near-first order to lose, and
  // the frustum traversal (the header comment) hands a callback more lanes at once; on the
  // bench's sphere the render took about 1 % less time (mesh_render_bench, 24 pairs,
  // docs/tracing-speed-meshes.md).
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  context.queries = queries.lanes;
  context.packet = &test;
  context.tMin = tMin;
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
