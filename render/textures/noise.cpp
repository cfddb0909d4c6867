#include "render/textures/noise.hpp"

#include <emmintrin.h>

#include "render/textures/noise_lattice.hpp"

namespace hillray {
namespace {

// p's place along one axis: its cell's lower lattice coordinate (wrapped into the hash's
// period), its offsets from the cell's two sides, and the smooth weight of the upper side and
// its complement.
struct LatticeAxis {
  unsigned index;
  double below;  // p - lower side, in [0, 1)
  double above;  // p - upper side = below - 1
  double upperWeight;
  double lowerWeight;
};

LatticeAxis latticeAxis(double x) {
  // C's (int) conversion as x86-64 performs it (cvttsd2si, written as its intrinsic):
  // truncation toward zero, and INT_MIN for values outside int's range or NaN, which is what
  // POV-Ray computes for coordinates past +-2^31.
  const double shifted = x >= 0.0 ? x : x - (1.0 - negativeCellTolerance);
  const int cell = _mm_cvttsd_si32(_mm_set_sd(shifted));
  LatticeAxis axis;
  // Unsigned: the offset wraps as POV-Ray's int arithmetic does on this machine.
  axis.index = (static_cast<unsigned>(cell) + latticeCoordinateOffset) & (noiseHashPeriod - 1);
  axis.below = x - cell;
  axis.above = axis.below - 1;
  axis.upperWeight = axis.below * axis.below * (3.0 - 2.0 * axis.below);
  axis.lowerWeight = 1 - axis.upperWeight;
  return axis;
}

// One lattice point's linear function at offsets (dx, dy, dz) from it: table entries from
// `slot` on are its offset (halved) and gradient, summed in this order,
//   ((v0 * 0.5 + v1 * dx) + v2 * dy) + v3 * dz,
// then weighted (weight[i][j] = wx[i] * wy[j], times wz[k]). Both noises compute it for two
// corners at once, one in each lane of an SSE2 register: the same multiplications and
// additions of the same doubles, lane by lane, so the same bits as one at a time (SSE2's
// double arithmetic rounds as scalar double arithmetic does; no fused operations).
struct CornerPair {
  __m128d v0, v1, v2, v3;  // the two corners' table entries, one corner per lane
};

// The table entries of slots a (low lane) and b (high lane), from `offset` on.
CornerPair cornerPair(unsigned a, unsigned b, unsigned offset) {
  const double* v = noiseLatticeValues.data();
  const __m128d a01 = _mm_loadu_pd(v + a + offset), a23 = _mm_loadu_pd(v + a + offset + 2);
  const __m128d b01 = _mm_loadu_pd(v + b + offset), b23 = _mm_loadu_pd(v + b + offset + 2);
  return {_mm_unpacklo_pd(a01, b01), _mm_unpackhi_pd(a01, b01), _mm_unpacklo_pd(a23, b23),
          _mm_unpackhi_pd(a23, b23)};
}

__m128d linearTerm(const CornerPair& c, __m128d dx, __m128d dy, __m128d dz) {
  __m128d sum = _mm_add_pd(_mm_mul_pd(c.v0, _mm_set1_pd(0.5)), _mm_mul_pd(c.v1, dx));
  sum = _mm_add_pd(sum, _mm_mul_pd(c.v2, dy));
  return _mm_add_pd(sum, _mm_mul_pd(c.v3, dz));
}

double lowLane(__m128d v) { return _mm_cvtsd_f64(v); }
double highLane(__m128d v) { return _mm_cvtsd_f64(_mm_unpackhi_pd(v, v)); }

}  // namespace

// The corners are summed in POV-Ray's order (floating-point addition does not commute with
// rounding across eight terms, so the order is part of the function): (x, y, z) sides 000,
// 100, 010, 110, 001, 101, 011, 111, a pair (x side 0 and 1) at a time.
double latticeNoise(const Point3& p) {
  const LatticeAxis x = latticeAxis(p.x), y = latticeAxis(p.y), z = latticeAxis(p.z);
  const __m128d dx = _mm_set_pd(x.above, x.below);              // lanes: x side 0, 1
  const __m128d wx = _mm_set_pd(x.upperWeight, x.lowerWeight);
  const double dy[2] = {y.below, y.above}, dz[2] = {z.below, z.above};
  const double wy[2] = {y.lowerWeight, y.upperWeight}, wz[2] = {z.lowerWeight, z.upperWeight};
  unsigned column[2][2];  // [y side][x side]
  for (unsigned j = 0; j < 2; ++j) {
    for (unsigned i = 0; i < 2; ++i) column[j][i] = noiseColumnHash(x.index + i, y.index + j);
  }
  double sum = 0.0;
  for (unsigned k = 0; k < 2; ++k) {
    for (unsigned j = 0; j < 2; ++j) {
      const CornerPair corners = cornerPair(noiseLatticeSlot(column[j][0], z.index + k),
                                            noiseLatticeSlot(column[j][1], z.index + k), 0);
      const __m128d weight = _mm_mul_pd(_mm_mul_pd(wx, _mm_set1_pd(wy[j])), _mm_set1_pd(wz[k]));
      const __m128d term = _mm_mul_pd(
          weight, linearTerm(corners, dx, _mm_set1_pd(dy[j]), _mm_set1_pd(dz[k])));
      sum += lowLane(term);
      sum += highLane(term);
    }
  }
  return rangeCorrectedNoise(sum);
}

// POV-Ray's vector noise sums its corners in another order: 000, 100, 110, 010, 011, 111,
// 101, 001; the pairs here are its neighbours in that order (x side 0 and 1, or 1 and 0),
// each component's sum taking the pair's low lane, then its high lane.
Vec3 latticeNoiseVector(const Point3& p) {
  const LatticeAxis x = latticeAxis(p.x), y = latticeAxis(p.y), z = latticeAxis(p.z);
  const double dy[2] = {y.below, y.above}, dz[2] = {z.below, z.above};
  const double wy[2] = {y.lowerWeight, y.upperWeight}, wz[2] = {z.lowerWeight, z.upperWeight};
  struct Pair {
    unsigned firstX, j, k;  // the x side of the low lane (the high lane's is the other)
  };
  constexpr Pair pairs[4] = {{0, 0, 0}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
  const __m128d dxFirst0 = _mm_set_pd(x.above, x.below);
  const __m128d dxFirst1 = _mm_set_pd(x.below, x.above);
  const __m128d wxFirst0 = _mm_set_pd(x.upperWeight, x.lowerWeight);
  const __m128d wxFirst1 = _mm_set_pd(x.lowerWeight, x.upperWeight);
  Vec3 sum(0.0);
  for (const Pair& pair : pairs) {
    const unsigned first = pair.firstX, second = 1 - pair.firstX;
    const unsigned y0 = y.index + pair.j, z0 = z.index + pair.k;
    const unsigned slotA = noiseLatticeSlot(noiseColumnHash(x.index + first, y0), z0);
    const unsigned slotB = noiseLatticeSlot(noiseColumnHash(x.index + second, y0), z0);
    const __m128d dx = first == 0 ? dxFirst0 : dxFirst1;
    const __m128d wx = first == 0 ? wxFirst0 : wxFirst1;
    const __m128d weight =
        _mm_mul_pd(_mm_mul_pd(wx, _mm_set1_pd(wy[pair.j])), _mm_set1_pd(wz[pair.k]));
    const __m128d dyLanes = _mm_set1_pd(dy[pair.j]), dzLanes = _mm_set1_pd(dz[pair.k]);
    for (unsigned axis = 0; axis < 3; ++axis) {
      const __m128d term = _mm_mul_pd(
          weight, linearTerm(cornerPair(slotA, slotB, axis * vectorComponentStride), dx,
                             dyLanes, dzLanes));
      sum[axis] += lowLane(term);
      sum[axis] += highLane(term);
    }
  }
  return sum;
}

}  // namespace hillray
