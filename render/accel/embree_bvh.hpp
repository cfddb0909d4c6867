#pragma once
// Embree's BVH over boxes whose contents only the owner can test exactly: each primitive is an
// Embree user primitive with the owner's box widened by `margin`; Embree (built in parallel,
// traversed with its SIMD float kernels) decides which primitives a ray can meet, the owner's
// exact test in double decides each of them (PrimitiveTest). Used for a mesh's runs of
// triangles (embree_triangles.hpp); a scene's objects have their own BVH (object_bvh.hpp).
//
// Why no hit is lost. Embree traces a float copy of the ray, parameterised by distance s: its
// origin is the exact ray's point at tMin, rounded to float (or, when that point is farther
// out than S + L in max norm, the point where the ray enters the box of all primitives), its
// direction the exact one normalised (in double, to a few 2^-53) and rounded. Let S = max
// |coordinate| of that box and L its diagonal. Within the box the float copy lies within
// rho = 3 sqrt(3) u (S + L) of the exact ray, to a few 2^-53 (u = 2^-24: the rounding of its
// origin, of max norm at most S + L, and of its direction over a distance up to 2 (S + L)), and Embree's box tests err by a few u of the
// coordinates (at most 8 u (S + L)). margin = 2^-18 (S + L) = 64 u (S + L) is several times
// their sum. A primitive holding a point X of the exact ray, tMin < t(X) < tMax, has a widened
// box holding the ball of radius margin round X; the float copy passes within rho of X, so it
// runs through that ball, and so through the box, over an interval of s round s(X) far longer
// than any error of Embree's test: Embree visits the primitive, provided its s interval holds
// s(X) +- margin. It does: the float copy starts 2 margin before tMin (or the box entry), runs
// to 2 margin past tMax (or the box exit), and each nearer exact hit found lowers its far end
// only to that hit's s plus 2 margin. The hits are tested in Embree's order; the best is the
// least t, and of equal t the lowest id the test reports, so the answer does not depend on
// that order (nor, so, on the BVH or the thread count).
//
// Packets (nearestPacket). Each ray of a packet has its own query (its exact test, its best
// hit, its float copy's start, scale and far limit), found from its slot in Embree's packet by
// the ray id it carries; Embree's packet traversal hands the callback several slots at once,
// and each valid slot is offered the primitive for its own ray alone, its far limit lowered
// by its own hits alone, exactly as nearest() does for that ray (the valid slots of one
// callback go to the exact tests in one call, PrimitivePacketTest, each lane with its own
// limit and answered by its own test: the same offers, only not one call each). So every step of the argument
// above holds lane by lane: the lane's float copy is made by the same code from the same ray,
// tMin and tMax, so it is the one nearest() would trace; Embree's packet traversal is a float
// traversal of that copy with box tests of the same accuracy (at most 8 u (S + L), the bound
// the margin was sized for, is a property of its slab test, single or packet), so it visits
// every primitive whose widened box the copy runs through within its s interval; a primitive
// is visited in another order, or with other lanes, but the answer does not depend on the
// order. Lanes that nearest() answers without Embree (nothing to meet, no float copy, the
// primitives outside Embree) are answered by the same code and never enter the packet, so
// no invalid ray reaches Embree either.
//
// Any-hit packets (anyPacket, shadow feelers). The answer is whether some primitive has an
// exact hit in tMin < t < tMax: a yes/no that depends on no order, so no tie rule is needed.
// Each lane's float copy is made by the same code as any()'s from the same ray, tMin and
// tMax (beginAny, shared by both), and its far limit never moves until the lane is answered:
// Embree's occlusion traversal of the packet visits, for each lane still open, every
// primitive whose widened box that copy runs through within its s interval (the box tests'
// accuracy is the same, single or packet), and the lane's exact test is offered each one
// (its own query, found by the ray id its slot carries, as above). So a lane whose ray has
// an exact hit is offered the primitive holding it unless an earlier offer already found a
// hit, and either way it is answered yes; a lane is answered yes only by an exact test
// saying so. A lane answered yes leaves the packet (its tfar set to -inf, Embree's
// "occluded"); the other lanes go on. Lanes any() answers without Embree are answered by
// the same code and never enter the packet.
// The occlusion packets are traced with Embree's coherent hint, which takes its frustum
// traversal: the packet's lanes are taken by the octant of their directions, each node is
// first tested against the frustum round that octant's rays (from their smallest and largest
// origins and reciprocal directions: it holds every one of them, so in exact arithmetic it
// meets every box one of them meets, and its test rounds as a ray's slab test does, the same
// few operations a plane, far inside the margin), then each child the frustum
// meets against every lane's own ray as before; Embree's code hands a leaf to every lane
// still open, met or not. So each lane is offered at least the primitives the argument above needs, and
// an extra offer only asks its exact test once more: the answers are the same.
//
// A ray whose float copy cannot be made within the margin (an origin some 10^9 box sizes
// away, whose start point's own rounding would exceed it; a non-finite one) is answered by
// testing every primitive.
//
// The ray's own error bound. The exact test may also accept a primitive the ray only passes
// near: a triangle test closes its edges under the ray's own bound E(t) = originError +
// t directionError per coordinate (Ray; triangle_mesh.cpp, closedEdges), taken at t of a
// corner on the axis of the direction's largest component, so it meets a triangle holding a
// point Y with X = Y - w on the exact ray, w across the ray of length at most 2 sqrt 2 (1 +
// a few 2^-53) max E < 3 max E. Such a corner lies in the box of all primitives, so its t is
// at most (|origin| + S) / |direction| in max norm, and E there at most the ray's error
// reach e = |originError| + that t |directionError|. When e <= margin / 8 (ownErrorFits,
// embree_bvh.cpp), the widened box of that triangle holds the ball of radius margin - 3 e >=
// 5/8 margin = 40 u (S + L) round X, still over twice what the float copy's distance (rho,
// with a start rounding of at most margin / 8) and Embree's box tests take, 21 u (S + L): the
// argument above holds with X for the point of the exact ray. A ray with e > margin / 8 (an
// object-space ray of a mesh translated some 10^10 of its sizes from the world's origin,
// whose inverse transform rounded its origin by that much) is answered as one whose copy
// cannot be made: notRepresentable, by testing every primitive (and is not clipped to the
// box of all primitives first: that box is widened by the margin alone). The decision is made
// from the same values by the same scalar code for a lone ray and for a packet's lane, so a
// lane is answered as its lone ray. A world ray (no error) pays two compares.
//
// Embree's own range. Embree leaves out of its BVH a primitive whose box reaches past its
// FLT_LARGE (1.844e18) and stops on an assertion for a ray whose origin does. So a primitive
// whose exact box reaches past embreeRange = 2^57 stays outside Embree and is tested for
// every ray (a real scene has none: a mesh coordinate of 1e21 is a typo or a fuzzer); for the
// rest S + L is at most (1 + 2 sqrt 3) 2^57, about 6.4e17, so every float copy, which starts
// within a few margins of that, lies inside Embree's range.

#include "render/geometry.hpp"

#include <embree3/rtcore.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace hillray {

// A packet's per-lane values left unset rather than built 32 at a time: only the lanes a call
// is for are written, and only they are read (zeroing whole arrays of them took 2-3 % of a
// mesh render). For types with a trivial destructor.
template <class T, std::size_t N>
union UnsetLanes {
  UnsetLanes() {}
  T& operator[](std::size_t i) { return lanes[i]; }
  const T& operator[](std::size_t i) const { return lanes[i]; }
  T lanes[N];
};

class PrimitiveTest {
 public:
  // The exact nearest hit in `primitive` with tMin < t < tMax (tMax included when
  // `includeTMax`: a hit at the best t so far may still win on its id): its t and an id that
  // orders equal-t hits (a triangle index, an object index).
  virtual bool test(std::uint32_t primitive, double tMin, double tMax, bool includeTMax,
                    double& t, std::uint32_t& id) const = 0;
  // Whether there is any exact hit in `primitive` with tMin < t < tMax.
  virtual bool any(std::uint32_t primitive, double tMin, double tMax) const = 0;

 protected:
  ~PrimitiveTest() = default;
};

// The exact tests of a packet's rays taken together (nearestPacket, anyPacket): Embree's
// packet traversal offers a primitive to several lanes in one callback, and all of them are
// handed over in one call here, where each lane through its own PrimitiveTest cost three
// virtual calls a lane (about 5 % of a mesh render with the loops round them). Lane by lane,
// the answers are those of the lane's own exact test: no lane's answer depends on the others.
class PrimitivePacketTest {
 public:
  static constexpr unsigned maxLanes = 16;  // count <= maxLanes

  // For k < count, lane lanes[k]: its exact nearest hit in `primitive` with tMin < t <
  // limit[k] (limit[k] included when bit k of `includeLimit` is set: a hit at the best t so
  // far may still win on its id), its t into t[k] and its id into id[k], and bit k of the
  // answer set; t[k] and id[k] of lanes without a hit are left alone.
  virtual std::uint32_t test(std::uint32_t primitive, const unsigned* lanes, unsigned count, double tMin,
                             const double* limit, std::uint32_t includeLimit, double* t,
                             std::uint32_t* id) const = 0;
  // For k < count: bit k when lane lanes[k] has any exact hit in `primitive` with tMin < t <
  // tMax[k].
  virtual std::uint32_t any(std::uint32_t primitive, const unsigned* lanes, unsigned count, double tMin,
                            const double* tMax) const = 0;

 protected:
  ~PrimitivePacketTest() = default;
};

class EmbreeBvh {
 public:
  static constexpr double marginScale = 0x1p-18;  // margin = marginScale (S + L)
  static constexpr double embreeRange = 0x1p57;    // primitives past it stay outside Embree

  EmbreeBvh();
  // Over `count` primitives whose exact boxes boxOf(i) gives (finite, not empty; called
  // during the build only). `name` says what is built, for an Embree error.
  EmbreeBvh(std::size_t count, const std::function<Bounds3(std::uint32_t)>& boxOf,
            const char* name);
  ~EmbreeBvh();
  EmbreeBvh(EmbreeBvh&& other) noexcept;
  EmbreeBvh& operator=(EmbreeBvh&& other) noexcept;
  EmbreeBvh(const EmbreeBvh&) = delete;
  EmbreeBvh& operator=(const EmbreeBvh&) = delete;

  struct Nearest {
    bool found = false;
    std::uint32_t primitive = 0;
    std::uint32_t id = 0;
    double t = 0.0;
  };
  // The exact nearest hit with tMin < t < tMax (tMin >= 0).
  Nearest nearest(const Ray& ray, double tMin, double tMax, const PrimitiveTest& test) const;
  // Whether there is any exact hit with tMin < t < tMax.
  bool any(const Ray& ray, double tMin, double tMax, const PrimitiveTest& test) const;

  // The nearest hits of the rays of `lanes` (bit i: rays[i], i < 32), traced through Embree
  // as packets of up to packetWidth (the file comment): out[i] is, bit for bit, what
  // nearest(rays[i], tMin, tMax[i], lane i of `test`) gives; the other entries of `out` are
  // left alone. Returns the lanes found.
  static constexpr int packetWidth = 16;
  std::uint32_t nearestPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                              std::uint32_t lanes, const PrimitivePacketTest& test,
                              std::span<Nearest> out) const;
  // Whether each ray of `lanes` has any exact hit, traced through Embree as occlusion packets
  // of up to packetWidth (the file comment): bit i of the answer is any(rays[i], tMin,
  // tMax[i], lane i of `test`).
  std::uint32_t anyPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                          std::uint32_t lanes, const PrimitivePacketTest& test) const;

  std::size_t size() const { return count_; }
  double margin() const { return margin_; }
  // The box of the primitives Embree holds (all but those past embreeRange).
  const Bounds3& bounds() const { return bounds_; }
  // The primitives past embreeRange, tested for every ray.
  std::size_t outsideCount() const { return outside_.size(); }
  // Bytes Embree allocated for the structure (its memory monitor, counted over the build).
  std::size_t memoryBytes() const { return embreeBytes_; }
  // Embree scenes built in this process so far.
  static std::uint64_t buildCount();

  struct Query;    // one ray's query state, seen by Embree's callbacks (embree_bvh.cpp)
  struct Context;  // what Embree's callbacks are given: the queries of a ray or a packet

  // The float copy of a ray Embree traces (the file comment), starting at t0 of the exact ray
  // and parameterised by distance s: exact t = t0 + s / length.
  struct FloatRay {
    float origin[3];
    float direction[3];
    float sFar;
    double t0;
    double length;  // |d| of the exact ray
  };
  enum class Copy { made, nothingToMeet, notRepresentable };
  // A lone ray's float copy (tMin < tMax, something inside Embree).
  Copy floatRay(const Ray& ray, double tMin, double tMax, FloatRay& out) const;
  // floatRay for rays[lanes[k]], k < count, into copies[lanes[k]] and made[lanes[k]]: four at
  // a time to an AVX register when `fourAtATime` (the packet entries pass processorHasAvx()),
  // else one by one. The same operations in the same order on the same doubles as floatRay
  // (no fused ones), so the same bits (tests compare them); a lane the four-wide form does not
  // cover (a start past S + L, a direction beside double's normal range) goes through floatRay.
  void floatRays(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                 const unsigned* lanes, unsigned count, bool fourAtATime, FloatRay* copies,
                 Copy* made) const;

 private:
  // The four-wide form for the lanes it covers; the others' indices into `lanes` go to
  // `left`, for floatRay after it returns (no SSE code between its AVX instructions: with
  // the registers' upper halves in use, each switch cost a state transition).
  unsigned floatRaysFourAtATime(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                const unsigned* lanes, unsigned count, FloatRay* copies, Copy* made,
                                unsigned* left) const;
  // Starts one ray's nearest-hit query: offers the primitives outside Embree, and answers the
  // rays Embree cannot or need not trace. Whether the ray goes through Embree, as `copy`.
  // `premade`: the ray's copy already made (floatRays) into `copy`, or null.
  bool begin(const Ray& ray, double tMin, double tMax, const PrimitiveTest& test, Query& query,
             FloatRay& copy, const Copy* premade = nullptr) const;
  // Starts one ray's any-hit query the same way: answered (blocked or clear) without Embree,
  // or to be traced through it with `copy`.
  enum class AnyStart { blocked, clear, traced };
  AnyStart beginAny(const Ray& ray, double tMin, double tMax, const PrimitiveTest& test,
                    Query& query, FloatRay& copy, const Copy* premade = nullptr) const;
  // The float copies of a packet's lanes that begin and beginAny will need (those with
  // tMin < tMax[i], something inside Embree), through floatRays. Returns the lanes made:
  // copies[i] and made[i] are set for those only, and only those are handed to begin
  // (beginAny) as premade; any other lane that reaches its float copy makes it there, so which
  // lanes are made here is this function's choice alone (a lane it leaves out costs time,
  // never a wrong copy).
  std::uint32_t premakeCopies(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                              std::uint32_t lanes, FloatRay* copies, Copy* made) const;

  RTCScene scene_ = nullptr;
  std::size_t count_ = 0;
  std::vector<std::uint32_t> inside_;   // Embree's primitive i is inside_[i] (empty: i itself)
  std::vector<std::uint32_t> outside_;  // primitives past embreeRange
  Bounds3 bounds_;
  double margin_ = 0.0;
  double reach_ = 0.0;  // S + L: float copies start no farther out (max norm)
  double extent_ = 0.0;  // S
  std::size_t embreeBytes_ = 0;
};

}  // namespace hillray
