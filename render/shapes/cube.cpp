#include "render/shapes/cube.hpp"

#include "render/float_error.hpp"
#include "render/shapes/ray_lanes.hpp"
#include "render/shapes/shape_hit_store.hpp"

#include <algorithm>
#include <cmath>

namespace hillray {
namespace {

// Face i of the cube lies on the plane m_i . p = 1 with outward normal m_i: faces 0..5 are
// top (+y), bottom (-y), right (+x), left (-x), front (+z), back (-z), as in the lecture.
struct FacePlane {
  int axis;     // 0 = x, 1 = y, 2 = z
  double sign;  // +1 or -1: the outward normal is sign * e_axis
};
constexpr FacePlane facePlanes[6] = {{1, +1.0}, {1, -1.0}, {0, +1.0},
                                     {0, -1.0}, {2, +1.0}, {2, -1.0}};

// Where the ray crosses face `face`'s own plane (without the closing bound), kept within the
// closed interval [tIn, tOut] the faces chop, and beyond tMin; `closed` (the closed plane's t)
// where the plane's own crossing is not (a ray parallel to it) or falls at or before tMin.
double plainCrossing(const Ray& ray, int face, double closed, double tIn, double tOut, double tMin) {
  const FacePlane& plane = facePlanes[face];
  const double denom = plane.sign * ray.direction[plane.axis];
  if (denom == 0.0) return closed;
  const double t = std::clamp((1.0 - plane.sign * ray.origin[plane.axis]) / denom, tIn, tOut);
  return t > tMin ? t : closed;
}

// The interval of the ray's line inside the six closed half-spaces, and the faces bounding it
// (-1: none), as the faces chop it; none of it depends on tMin or tMax.
struct ChoppedLine {
  double tIn = -infinity;
  double tOut = infinity;
  int faceIn = -1;
  int faceOut = -1;
};

// The chopping: false where the line misses the closed cube (then there is no crossing).
inline bool chopLine(const Ray& ray, ChoppedLine& line) {
  // Candidate interval (tIn, tOut) of the ray inside all six half-spaces, chopped plane by
  // plane. For plane m.p = 1 the lecture's numer = m.(B - S) = 1 - sign*S[axis] and
  // denom = m.c = sign*c[axis]; the ray crosses the plane at t = numer / denom.
  //
  // Closed under rounding: the ray's point at t >= 0 is known to within
  // ray.errorAt(t) = originError + t directionError per coordinate (render/geometry.hpp), and a
  // point that close to a face plane counts as on it. So each half-space is
  // sign*S[axis] + t sign*c[axis] <= 1 + originError[axis] + t directionError[axis], the plane
  // with numer + originError[axis] and denom - directionError[axis]. Two cubes sharing a face,
  // each seeing the world ray through its own inverse transform, then overlap by their bounds,
  // and a ray along the seam meets one or both (docs/robustness.md). For a world ray (no error)
  // this is the plain test. The closing decides which faces the ray meets; the crossing
  // reported is the face plane's own (plainCrossing), within the closed interval, so a hit is
  // not moved along the ray by the bound (a Boolean compares crossings of different operands
  // where their surfaces meet, render/csg.cpp).
  double tIn = -infinity;
  double tOut = infinity;
  int faceIn = -1;
  int faceOut = -1;
  for (int face = 0; face < 6; ++face) {
    const FacePlane& plane = facePlanes[face];
    const double numer = 1.0 - plane.sign * ray.origin[plane.axis] + ray.originError[plane.axis];
    const double denom = plane.sign * ray.direction[plane.axis] - ray.directionError[plane.axis];
    if (denom == 0.0) {
      // Parallel to the plane: wholly outside when the origin is outside (numer < 0).
      // An origin exactly on the plane (numer == 0) grazes the face: no entering or leaving
      // happens through it, so the other planes decide, as for a ray inside.
      if (numer < 0.0) return false;
      continue;
    }
    const double t = numer / denom;
    if (denom > 0.0) {  // passing into the outside half-space: leaving
      if (t < tOut) {
        tOut = t;
        faceOut = face;
      }
    } else {  // passing into the inside half-space: entering
      if (t > tIn) {
        tIn = t;
        faceIn = face;
      }
    }
    if (tOut < tIn) return false;
  }
  line = ChoppedLine{tIn, tOut, faceIn, faceOut};
  return true;
}

// The nearest crossing of the chopped line with tMin < t < tMax, if any: its t and its face.
inline bool chosenCrossing(const Ray& ray, const ChoppedLine& line, double tMin, double tMax,
                           double& tHit, int& faceHit) {
  const double tIn = line.tIn, tOut = line.tOut;
  const int faceIn = line.faceIn, faceOut = line.faceOut;
  // The nearest crossing inside (tMin, tMax): the entry if it is ahead, else the exit.
  double t;
  int face;
  if (tIn > tMin && faceIn >= 0) {
    t = tIn;
    face = faceIn;
  } else if (tOut > tMin && faceOut >= 0) {
    t = tOut;
    face = faceOut;
  } else {
    return false;
  }
  t = plainCrossing(ray, face, t, tIn, tOut, tMin);
  if (!(t < tMax)) return false;
  tHit = t;
  faceHit = face;
  return true;
}

// The nearest crossing with tMin < t < tMax, if any: its t and its face.
inline bool nearestCrossing(const Ray& ray, double tMin, double tMax, double& tHit, int& faceHit) {
  ChoppedLine line;
  return chopLine(ray, line) && chosenCrossing(ray, line, tMin, tMax, tHit, faceHit);
}

// The hit at the crossing of face `face` at t.
void storeFaceHit(const Ray& ray, double t, int face, ShapeHit& hit) {
  const FacePlane& plane = facePlanes[face];
  Point3 p = ray.at(t);
  // The hit lies on the face plane exactly; the other coordinates may round a hair past the
  // face's edge, and are clamped back onto the face.
  Vec3 error(0.0);
  Vec3 normal(0.0);
  for (int axis = 0; axis < 3; ++axis) {
    if (axis == plane.axis) {
      p[axis] = plane.sign;
      normal[axis] = plane.sign;
    } else {
      p[axis] = std::clamp(p[axis], -1.0, 1.0);
      // o + t d, with t = numer / denom from two roundings: a few ulps of the coordinate.
      error[axis] = gamma(5) * (std::abs(ray.origin[axis]) + std::abs(t * ray.direction[axis]));
    }
  }
  storeShapeHit(hit, t, p, error, normal, normal);
}

// nearestCrossing for four rays at once (ray_lanes.hpp): its operations in its order, each
// lane's branch taken as a choice between both sides. A lane the scalar loop leaves early
// (a parallel ray outside a face plane, or tOut < tIn) is marked out and goes on being
// computed, its answer dropped. A face is kept as one number, sign * (axis + 1) (0: none),
// so that choosing it is one select. The mask of the lanes with a crossing; for those, tHit
// and the face's number.
HILLRAY_AVX_LANES __m256d nearestCrossings(const avxLanes::RayLanes& ray, double tMin, __m256d tMax,
                                           __m256d& tHit, __m256d& faceHit) {
  using namespace avxLanes;
  const __m256d zero = _mm256_setzero_pd();
  const __m256d one = _mm256_set1_pd(1.0);
  __m256d tIn = _mm256_set1_pd(-infinity);
  __m256d tOut = _mm256_set1_pd(infinity);
  __m256d faceIn = zero, faceOut = zero;
  __m256d out = zero;  // lanes nearestCrossing has returned false for
  for (int face = 0; face < 6; ++face) {
    const FacePlane& plane = facePlanes[face];
    const int a = plane.axis;
    const __m256d sign = _mm256_set1_pd(plane.sign);
    const __m256d number = _mm256_set1_pd(plane.sign * (a + 1));
    const __m256d numer =
        _mm256_add_pd(_mm256_sub_pd(one, _mm256_mul_pd(sign, ray.origin[a])), ray.originError[a]);
    const __m256d denom = _mm256_sub_pd(_mm256_mul_pd(sign, ray.direction[a]), ray.directionError[a]);
    const __m256d parallel = equal(denom, zero);
    out = _mm256_or_pd(out, _mm256_and_pd(parallel, less(numer, zero)));
    const __m256d t = _mm256_div_pd(numer, denom);
    const __m256d leaving = greater(denom, zero);
    // The scalar else branch: neither parallel nor leaving (a NaN denominator included), and
    // t > tIn (false for a NaN t).
    const __m256d furtherIn = _mm256_andnot_pd(_mm256_or_pd(parallel, leaving), greater(t, tIn));
    const __m256d nearerOut = _mm256_and_pd(leaving, less(t, tOut));
    tOut = select(nearerOut, t, tOut);
    faceOut = select(nearerOut, number, faceOut);
    tIn = select(furtherIn, t, tIn);
    faceIn = select(furtherIn, number, faceIn);
    out = _mm256_or_pd(out, less(tOut, tIn));  // unchanged for a parallel plane: as skipping it
  }
  const __m256d lowest = _mm256_set1_pd(tMin);
  const __m256d takeIn = _mm256_and_pd(greater(tIn, lowest), _mm256_cmp_pd(faceIn, zero, _CMP_NEQ_OQ));
  const __m256d takeOut = _mm256_andnot_pd(
      takeIn, _mm256_and_pd(greater(tOut, lowest), _mm256_cmp_pd(faceOut, zero, _CMP_NEQ_OQ)));
  __m256d found = _mm256_andnot_pd(out, _mm256_or_pd(takeIn, takeOut));
  const __m256d closed = select(takeIn, tIn, tOut);
  const __m256d face = select(takeIn, faceIn, faceOut);
  // plainCrossing, with the face's coordinates chosen lane by lane; its sign is +-1 exactly.
  const __m256d axisPlusOne = absolute(face);
  const __m256d sign = _mm256_or_pd(_mm256_and_pd(face, _mm256_set1_pd(-0.0)), one);
  const __m256d isX = equal(axisPlusOne, one);
  const __m256d isY = equal(axisPlusOne, _mm256_set1_pd(2.0));
  const __m256d origin = select(isX, ray.origin[0], select(isY, ray.origin[1], ray.origin[2]));
  const __m256d direction = select(isX, ray.direction[0], select(isY, ray.direction[1], ray.direction[2]));
  const __m256d plainDenom = _mm256_mul_pd(sign, direction);
  const __m256d plain =
      clamp(_mm256_div_pd(_mm256_sub_pd(one, _mm256_mul_pd(sign, origin)), plainDenom), tIn, tOut);
  const __m256d usePlain = _mm256_andnot_pd(equal(plainDenom, zero), greater(plain, lowest));
  const __m256d t = select(usePlain, plain, closed);
  found = _mm256_and_pd(found, less(t, tMax));
  tHit = t;
  faceHit = face;
  return found;
}

// Cube::intersect's hits for the lanes of `found` (each its scalar hit, bit for bit).
HILLRAY_AVX_LANES void storeFaceHits(const avxLanes::RayLanes& ray, const avxLanes::FourLanes& group, unsigned found,
                                     __m256d t, __m256d face, ShapeHit* hits) {
  using namespace avxLanes;
  const __m256d lowest = _mm256_set1_pd(-1.0);
  const __m256d highest = _mm256_set1_pd(1.0);
  const __m256d errorScale = _mm256_set1_pd(gamma(5));
  const __m256d axisPlusOne = absolute(face);
  const __m256d sign = _mm256_or_pd(_mm256_and_pd(face, _mm256_set1_pd(-0.0)), highest);
  __m256d point[3], error[3], normal[3];
  for (int axis = 0; axis < 3; ++axis) {
    const __m256d onFace = equal(axisPlusOne, _mm256_set1_pd(double(axis + 1)));
    const __m256d along = _mm256_mul_pd(t, ray.direction[axis]);
    const __m256d p = _mm256_add_pd(ray.origin[axis], along);  // ray.at(t)
    point[axis] = select(onFace, sign, clamp(p, lowest, highest));
    normal[axis] = _mm256_and_pd(onFace, sign);  // sign or +0
    const __m256d bound =
        _mm256_mul_pd(errorScale, _mm256_add_pd(absolute(ray.origin[axis]), absolute(along)));
    error[axis] = _mm256_andnot_pd(onFace, bound);  // +0 or the bound
  }
  avxLanes::storeHits(group, found, t, point, error, normal, normal, hits);
}

// One group of the packet entry four rays at a time: the lanes of the group with a hit, as
// packet lanes; a group of one goes through the scalar test.
HILLRAY_AVX_LANES std::uint32_t intersectFour(const Cube& cube, std::span<const Ray> rays, double tMin,
                                              std::span<const double> tMax, const avxLanes::FourLanes& group,
                                              std::span<ShapeHit> hits) {
  if (group.count == 1) {
    const std::size_t i = std::size_t(group.index[0]);
    return cube.intersect(rays[i], tMin, tMax[i], hits[i]) ? 1u << i : 0u;
  }
  avxLanes::RayLanes ray;
  avxLanes::gather(rays.data(), group, ray);
  __m256d t, face;
  const unsigned found =
      avxLanes::maskBits(nearestCrossings(ray, tMin, avxLanes::gatherLimits(tMax.data(), group), t, face), group);
  if (found == 0) return 0;
  storeFaceHits(ray, group, found, t, face, hits.data());
  return group.toPacket(found);
}

// The packet entry four rays at a time.
__attribute__((target("avx"))) std::uint32_t intersectCubeFourAtATime(const Cube& cube, std::span<const Ray> rays,
                                                                 double tMin, std::span<const double> tMax,
                                                                 std::uint32_t tested, std::span<ShapeHit> hits) {
  std::uint32_t hit = 0;
  avxLanes::FourLaneGroups groups(tested);
  for (avxLanes::FourLanes group; groups.next(group);) hit |= intersectFour(cube, rays, tMin, tMax, group, hits);
  return hit;
}

// Eight rays to an AVX-512 register: two groups of four lanes (ray_lanes.hpp) side by side,
// register lanes 0-3 the first group's, 4-7 the second's. Its functions are compiled for
// AVX-512 Foundation alone; the project is compiled with -ffp-contract=off (CMakeLists.txt),
// as AVX-512 has fused multiply-adds that GCC would otherwise make of a product and a sum,
// here and in the four-wide helpers inlined into them: no operation is fused, so each lane
// does nearestCrossing's operations in its order.
#define HILLRAY_AVX512_LANES __attribute__((target("avx512f"), always_inline)) inline

// GCC 12's AVX-512 intrinsics pass an undefined register as the unused pass-through operand
// of their masked built-ins and then warn that it may be used uninitialized, a false report:
// silenced for the eight-wide code.
#if defined(__GNUC__) && !defined(__clang__)  // a GCC warning; clang has no such group
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

struct EightRays {
  __m512d origin[3];
  __m512d direction[3];
  __m512d originError[3];
  __m512d directionError[3];
};

HILLRAY_AVX512_LANES __m512d joined(__m256d low, __m256d high) {
  return _mm512_insertf64x4(_mm512_castpd256_pd512(low), high, 1);
}

HILLRAY_AVX512_LANES EightRays joined(const avxLanes::RayLanes& low, const avxLanes::RayLanes& high) {
  EightRays ray;
  for (int a = 0; a < 3; ++a) {
    ray.origin[a] = joined(low.origin[a], high.origin[a]);
    ray.direction[a] = joined(low.direction[a], high.direction[a]);
    ray.originError[a] = joined(low.originError[a], high.originError[a]);
    ray.directionError[a] = joined(low.directionError[a], high.directionError[a]);
  }
  return ray;
}

// nearestCrossings eight lanes at a time: the same operations in the same order, each
// ternary a blend under a comparison's mask (the same ordered predicates: _CMP_LT_OQ for `<`,
// _CMP_NEQ_OQ for nearestCrossings's inequality); AVX-512's max and min return their second
// operand when either is NaN, as AVX's do, so the clamp is the same.
HILLRAY_AVX512_LANES __mmask8 nearestCrossingsEight(const EightRays& ray, double tMin, __m512d tMax, __m512d& tHit,
                                                    __m512d& faceHit) {
  const __m512d zero = _mm512_setzero_pd();
  const __m512d one = _mm512_set1_pd(1.0);
  __m512d tIn = _mm512_set1_pd(-infinity);
  __m512d tOut = _mm512_set1_pd(infinity);
  __m512d faceIn = zero, faceOut = zero;
  unsigned out = 0;  // lanes nearestCrossing has returned false for
  for (int face = 0; face < 6; ++face) {
    const FacePlane& plane = facePlanes[face];
    const int a = plane.axis;
    const __m512d sign = _mm512_set1_pd(plane.sign);
    const __m512d number = _mm512_set1_pd(plane.sign * (a + 1));
    const __m512d numer =
        _mm512_add_pd(_mm512_sub_pd(one, _mm512_mul_pd(sign, ray.origin[a])), ray.originError[a]);
    const __m512d denom = _mm512_sub_pd(_mm512_mul_pd(sign, ray.direction[a]), ray.directionError[a]);
    const unsigned parallel = _mm512_cmp_pd_mask(denom, zero, _CMP_EQ_OQ);
    out |= parallel & _mm512_cmp_pd_mask(numer, zero, _CMP_LT_OQ);
    const __m512d t = _mm512_div_pd(numer, denom);
    const unsigned leaving = _mm512_cmp_pd_mask(denom, zero, _CMP_GT_OQ);
    const unsigned furtherIn = ~(parallel | leaving) & _mm512_cmp_pd_mask(t, tIn, _CMP_GT_OQ);
    const unsigned nearerOut = leaving & _mm512_cmp_pd_mask(t, tOut, _CMP_LT_OQ);
    tOut = _mm512_mask_blend_pd(__mmask8(nearerOut), tOut, t);
    faceOut = _mm512_mask_blend_pd(__mmask8(nearerOut), faceOut, number);
    tIn = _mm512_mask_blend_pd(__mmask8(furtherIn), tIn, t);
    faceIn = _mm512_mask_blend_pd(__mmask8(furtherIn), faceIn, number);
    out |= _mm512_cmp_pd_mask(tOut, tIn, _CMP_LT_OQ);
  }
  const __m512d lowest = _mm512_set1_pd(tMin);
  const unsigned takeIn =
      _mm512_cmp_pd_mask(tIn, lowest, _CMP_GT_OQ) & _mm512_cmp_pd_mask(faceIn, zero, _CMP_NEQ_OQ);
  const unsigned takeOut =
      ~takeIn & _mm512_cmp_pd_mask(tOut, lowest, _CMP_GT_OQ) & _mm512_cmp_pd_mask(faceOut, zero, _CMP_NEQ_OQ);
  unsigned found = ~out & (takeIn | takeOut);
  const __m512d closed = _mm512_mask_blend_pd(__mmask8(takeIn), tOut, tIn);
  const __m512d face = _mm512_mask_blend_pd(__mmask8(takeIn), faceOut, faceIn);
  // plainCrossing, with the face's coordinates chosen lane by lane; its sign is +-1 exactly.
  const __m512d axisPlusOne = _mm512_abs_pd(face);
  const __m512i signBit = _mm512_set1_epi64(std::int64_t(0x8000000000000000ull));
  const __m512d sign = _mm512_castsi512_pd(
      _mm512_or_si512(_mm512_and_si512(_mm512_castpd_si512(face), signBit), _mm512_castpd_si512(one)));
  const __mmask8 isX = _mm512_cmp_pd_mask(axisPlusOne, one, _CMP_EQ_OQ);
  const __mmask8 isY = _mm512_cmp_pd_mask(axisPlusOne, _mm512_set1_pd(2.0), _CMP_EQ_OQ);
  const __m512d origin =
      _mm512_mask_blend_pd(isX, _mm512_mask_blend_pd(isY, ray.origin[2], ray.origin[1]), ray.origin[0]);
  const __m512d direction =
      _mm512_mask_blend_pd(isX, _mm512_mask_blend_pd(isY, ray.direction[2], ray.direction[1]), ray.direction[0]);
  const __m512d plainDenom = _mm512_mul_pd(sign, direction);
  const __m512d plain =
      _mm512_min_pd(tOut, _mm512_max_pd(tIn, _mm512_div_pd(_mm512_sub_pd(one, _mm512_mul_pd(sign, origin)), plainDenom)));
  const unsigned usePlain =
      ~unsigned(_mm512_cmp_pd_mask(plainDenom, zero, _CMP_EQ_OQ)) & _mm512_cmp_pd_mask(plain, lowest, _CMP_GT_OQ);
  const __m512d t = _mm512_mask_blend_pd(__mmask8(usePlain), closed, plain);
  found &= _mm512_cmp_pd_mask(t, tMax, _CMP_LT_OQ);
  tHit = t;
  faceHit = face;
  return __mmask8(found);
}

// Two groups of four lanes (the second may hold fewer) at once: their rays and limits side by
// side, and the crossings as a register mask (bits 0-3 the first group's lanes, 4-7 the
// second's; those past a group's count dropped).
struct EightLanes {
  avxLanes::RayLanes low, high;
  unsigned foundLow, foundHigh;
  __m512d t, face;
};
HILLRAY_AVX512_LANES void crossingsOfEight(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                           const avxLanes::FourLanes& low, const avxLanes::FourLanes& high,
                                           EightLanes& lanes) {
  avxLanes::gather(rays.data(), low, lanes.low);
  avxLanes::gather(rays.data(), high, lanes.high);
  const __m512d limits =
      joined(avxLanes::gatherLimits(tMax.data(), low), avxLanes::gatherLimits(tMax.data(), high));
  const unsigned found = nearestCrossingsEight(joined(lanes.low, lanes.high), tMin, limits, lanes.t, lanes.face);
  lanes.foundLow = found & ((1u << low.count) - 1u);
  lanes.foundHigh = (found >> 4) & ((1u << high.count) - 1u);
}

// The packet entry eight rays at a time (two groups of four lanes, a last group left alone
// going four at a time): each lane's verdict and hit are the four-wide entry's.
__attribute__((target("avx512f"))) std::uint32_t intersectCubeEightAtATime(const Cube& cube,
                                                                          std::span<const Ray> rays, double tMin,
                                                                          std::span<const double> tMax,
                                                                          std::uint32_t tested,
                                                                          std::span<ShapeHit> hits) {
  std::uint32_t hit = 0;
  avxLanes::FourLaneGroups groups(tested);
  for (avxLanes::FourLanes low; groups.next(low);) {
    avxLanes::FourLanes high;
    if (!groups.next(high)) {
      hit |= intersectFour(cube, rays, tMin, tMax, low, hits);
      break;
    }
    EightLanes lanes;
    crossingsOfEight(rays, tMin, tMax, low, high, lanes);
    if (lanes.foundLow != 0) {
      storeFaceHits(lanes.low, low, lanes.foundLow, _mm512_castpd512_pd256(lanes.t),
                    _mm512_castpd512_pd256(lanes.face), hits.data());
      hit |= low.toPacket(lanes.foundLow);
    }
    if (lanes.foundHigh != 0) {
      storeFaceHits(lanes.high, high, lanes.foundHigh, _mm512_extractf64x4_pd(lanes.t, 1),
                    _mm512_extractf64x4_pd(lanes.face, 1), hits.data());
      hit |= high.toPacket(lanes.foundHigh);
    }
  }
  return hit;
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

}  // namespace

std::uint32_t Cube::intersectPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                    std::uint32_t lanes, std::span<ShapeHit> hits) const {
  if (processorHasAvx512()) return intersectCubeEightAtATime(*this, rays, tMin, tMax, lanes, hits);
  return intersectPacketFourAtATime(rays, tMin, tMax, lanes, hits);
}

std::uint32_t Cube::intersectPacketFourAtATime(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                               std::uint32_t lanes, std::span<ShapeHit> hits) const {
  if (!avxLanes::fourWide()) return Shape::intersectPacket(rays, tMin, tMax, lanes, hits);
  return intersectCubeFourAtATime(*this, rays, tMin, tMax, lanes, hits);
}

bool Cube::occludes(const Ray& ray, double tMin, double tMax) const {
  double t;
  int face;
  return nearestCrossing(ray, tMin, tMax, t, face);
}

namespace {

// Cube::occludes for the lanes asked, four rays at a time: nearestCrossings's verdicts (each
// lane's is nearestCrossing's, as for the packet entry's hits); a group of one goes through
// the scalar test.
__attribute__((target("avx"))) std::uint32_t occludedByCubeFourAtATime(const Cube& cube, std::span<const Ray> rays,
                                                                      double tMin, std::span<const double> tMax,
                                                                      std::uint32_t tested) {
  std::uint32_t blocked = 0;
  avxLanes::FourLaneGroups groups(tested);
  for (avxLanes::FourLanes group; groups.next(group);) {
    if (group.count == 1) {
      const std::size_t i = std::size_t(group.index[0]);
      if (cube.occludes(rays[i], tMin, tMax[i])) blocked |= 1u << i;
      continue;
    }
    avxLanes::RayLanes ray;
    avxLanes::gather(rays.data(), group, ray);
    __m256d t, face;
    blocked |= group.toPacket(avxLanes::maskBits(
        nearestCrossings(ray, tMin, avxLanes::gatherLimits(tMax.data(), group), t, face), group));
  }
  return blocked;
}

// Cube::occludes for the lanes asked, eight rays at a time (crossingsOfEight's verdicts), a
// last group of four or fewer left alone through the four-wide entry.
__attribute__((target("avx512f"))) std::uint32_t occludedByCubeEightAtATime(const Cube& cube,
                                                                           std::span<const Ray> rays, double tMin,
                                                                           std::span<const double> tMax,
                                                                           std::uint32_t tested) {
  std::uint32_t blocked = 0;
  avxLanes::FourLaneGroups groups(tested);
  for (avxLanes::FourLanes low; groups.next(low);) {
    avxLanes::FourLanes high;
    if (!groups.next(high)) {
      std::uint32_t left = 0;
      for (int k = 0; k < low.count; ++k) left |= 1u << low.index[k];
      blocked |= occludedByCubeFourAtATime(cube, rays, tMin, tMax, left);
      break;
    }
    EightLanes lanes;
    crossingsOfEight(rays, tMin, tMax, low, high, lanes);
    blocked |= low.toPacket(lanes.foundLow) | high.toPacket(lanes.foundHigh);
  }
  return blocked;
}

}  // namespace

std::uint32_t Cube::occludesPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                   std::uint32_t lanes) const {
  if (processorHasAvx512()) return occludedByCubeEightAtATime(*this, rays, tMin, tMax, lanes);
  return occludesPacketFourAtATime(rays, tMin, tMax, lanes);
}

std::uint32_t Cube::occludesPacketFourAtATime(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                              std::uint32_t lanes) const {
  if (!avxLanes::fourWide()) return Shape::occludesPacket(rays, tMin, tMax, lanes);
  return occludedByCubeFourAtATime(*this, rays, tMin, tMax, lanes);
}

bool Cube::intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const {
  double t;
  int face;
  if (!nearestCrossing(ray, tMin, tMax, t, face)) return false;
  storeFaceHit(ray, t, face, hit);
  return true;
}

// The faces chop the line once; each crossing is then chosen from tMin as intersect() chooses
// it (the chopping does not depend on tMin), so the hits are those of intersect() asked again
// from each hit's t: bit for bit, at most two of them.
std::size_t Cube::hitsInOrder(const Ray& ray, double tMin, std::span<ShapeHit> hits) const {
  ChoppedLine line;
  if (hits.empty() || !chopLine(ray, line)) return 0;
  std::size_t count = 0;
  while (count < hits.size()) {
    double t;
    int face;
    if (!chosenCrossing(ray, line, tMin, infinity, t, face)) break;
    storeFaceHit(ray, t, face, hits[count]);
    tMin = t;
    ++count;
  }
  return count;
}

}  // namespace hillray
