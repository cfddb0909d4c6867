#include "render/textures/noise_lanes.hpp"

#include <immintrin.h>

#include <cassert>

#include "render/cpu_features.hpp"
#include "render/textures/noise.hpp"
#include "render/textures/noise_lattice.hpp"

namespace hillray {
namespace {

// The corners (x, y, z sides i, j, k) are numbered c = i + 2 j + 4 k. The orders in which the
// two noises sum them (POV-Ray's; noise.cpp):
constexpr unsigned noiseOrder[8] = {0, 1, 2, 3, 4, 5, 6, 7};  // 000 100 010 110 001 101 011 111
constexpr unsigned vectorOrder[8] = {0, 1, 3, 2, 6, 7, 5, 4};  // 000 100 110 010 011 111 101 001

// The vector noise with all three components (C = 3) or its x and y alone (C = 2), whose sums
// are the first two of the three (each component's its own, from its own table entries).
template <unsigned C>
using NoiseVector = glm::vec<C, double, glm::defaultp>;

template <unsigned C, std::size_t N>
NoiseVector<C> laneVector(const double (&lanes)[C][N], unsigned lane) {
  if constexpr (C == 3) {
    return NoiseVector<C>(lanes[0][lane], lanes[1][lane], lanes[2][lane]);
  } else {
    return NoiseVector<C>(lanes[0][lane], lanes[1][lane]);
  }
}

// The table slots of one point's eight corners, by corner number.
void cornerSlots(unsigned x, unsigned y, unsigned z, unsigned slots[8]) {
  for (unsigned j = 0; j < 2; ++j) {
    for (unsigned i = 0; i < 2; ++i) {
      const unsigned column = noiseColumnHash(x + i, y + j);
      slots[i + 2 * j] = noiseLatticeSlot(column, z);
      slots[i + 2 * j + 4] = noiseLatticeSlot(column, z + 1);
    }
  }
}

// ---- two points at a time (SSE2) ----

// The points' place along one axis, a point to a lane: offsets from the cell's lower and upper
// sides (d[0] = below, d[1] = above) and the sides' smooth weights (w[0] lower, w[1] upper),
// as latticeAxis (noise.cpp) computes them; the wrapped lattice coordinate of each lane.
struct AxisTwo {
  __m128d d[2], w[2];
  unsigned index[2];
};

AxisTwo axisTwo(__m128d x) {
  // x >= 0 ? x : x - (1 - tolerance), as x minus a masked amount: x - (+0) is x itself, for
  // -0, infinities and NaN too (NaN takes the second form, as it does there; NaN either way).
  // Without a select, which GCC may turn into a branch per lane.
  const __m128d nonNegative = _mm_cmpge_pd(x, _mm_setzero_pd());
  const __m128d shifted =
      _mm_sub_pd(x, _mm_andnot_pd(nonNegative, _mm_set1_pd(1.0 - negativeCellTolerance)));
  // cvttpd2dq: cvttsd2si's truncation and its INT_MIN for NaN and values outside int's range.
  const __m128i cell = _mm_cvttpd_epi32(shifted);
  AxisTwo axis;
  const __m128d below = _mm_sub_pd(x, _mm_cvtepi32_pd(cell));
  axis.d[0] = below;
  axis.d[1] = _mm_sub_pd(below, _mm_set1_pd(1.0));
  const __m128d upper = _mm_mul_pd(_mm_mul_pd(below, below),
                                   _mm_sub_pd(_mm_set1_pd(3.0), _mm_mul_pd(_mm_set1_pd(2.0), below)));
  axis.w[0] = _mm_sub_pd(_mm_set1_pd(1.0), upper);
  axis.w[1] = upper;
  const __m128i index =
      _mm_and_si128(_mm_add_epi32(cell, _mm_set1_epi32(static_cast<int>(latticeCoordinateOffset))),
                    _mm_set1_epi32(noiseHashPeriod - 1));
  axis.index[0] = static_cast<unsigned>(_mm_cvtsi128_si32(index));
  axis.index[1] = static_cast<unsigned>(_mm_cvtsi128_si32(_mm_srli_si128(index, 4)));
  return axis;
}

struct CellTwo {
  AxisTwo x, y, z;
  unsigned slots[8][2];  // [corner][lane]

  CellTwo(const Point3& a, const Point3& b)
      : x(axisTwo(_mm_set_pd(b.x, a.x))), y(axisTwo(_mm_set_pd(b.y, a.y))),
        z(axisTwo(_mm_set_pd(b.z, a.z))) {
    for (unsigned lane = 0; lane < 2; ++lane) {
      unsigned s[8];
      cornerSlots(x.index[lane], y.index[lane], z.index[lane], s);
      for (unsigned c = 0; c < 8; ++c) slots[c][lane] = s[c];
    }
  }

  // Corner c's weight, (wx wy) wz.
  __m128d weight(unsigned c) const {
    return _mm_mul_pd(_mm_mul_pd(x.w[c & 1], y.w[(c >> 1) & 1]), z.w[c >> 2]);
  }

  // Corner c's linear function, ((v0 * 0.5 + v1 dx) + v2 dy) + v3 dz, with the table entries
  // from its slot plus `offset` on.
  __m128d linear(unsigned c, unsigned offset) const {
    const double* v = noiseLatticeValues.data() + offset;
    const __m128d a01 = _mm_loadu_pd(v + slots[c][0]), a23 = _mm_loadu_pd(v + slots[c][0] + 2);
    const __m128d b01 = _mm_loadu_pd(v + slots[c][1]), b23 = _mm_loadu_pd(v + slots[c][1] + 2);
    __m128d sum = _mm_add_pd(_mm_mul_pd(_mm_unpacklo_pd(a01, b01), _mm_set1_pd(0.5)),
                             _mm_mul_pd(_mm_unpackhi_pd(a01, b01), x.d[c & 1]));
    sum = _mm_add_pd(sum, _mm_mul_pd(_mm_unpacklo_pd(a23, b23), y.d[(c >> 1) & 1]));
    return _mm_add_pd(sum, _mm_mul_pd(_mm_unpackhi_pd(a23, b23), z.d[c >> 2]));
  }
};

void noiseTwo(const Point3& a, const Point3& b, double* out) {
  const CellTwo cell(a, b);
  __m128d sum = _mm_setzero_pd();
#pragma GCC unroll 8
  for (unsigned c : noiseOrder) sum = _mm_add_pd(sum, _mm_mul_pd(cell.weight(c), cell.linear(c, 0)));
  double lanes[2];
  _mm_storeu_pd(lanes, sum);
  out[0] = rangeCorrectedNoise(lanes[0]);
  out[1] = rangeCorrectedNoise(lanes[1]);
}

template <unsigned C>
void vectorTwo(const Point3& a, const Point3& b, NoiseVector<C>* out) {
  const CellTwo cell(a, b);
  __m128d sum[C];
  for (__m128d& s : sum) s = _mm_setzero_pd();
#pragma GCC unroll 8
  for (unsigned c : vectorOrder) {
    const __m128d weight = cell.weight(c);
    for (unsigned axis = 0; axis < C; ++axis) {
      sum[axis] = _mm_add_pd(sum[axis],
                             _mm_mul_pd(weight, cell.linear(c, axis * vectorComponentStride)));
    }
  }
  double lanes[C][2];
  for (unsigned axis = 0; axis < C; ++axis) _mm_storeu_pd(lanes[axis], sum[axis]);
  out[0] = laneVector(lanes, 0);
  out[1] = laneVector(lanes, 1);
}

// ---- four points at a time (AVX) ----

struct AxisFour {
  __m256d d[2], w[2];
  unsigned index[4];
};

__attribute__((target("avx"))) AxisFour axisFour(__m256d x) {
  const __m256d nonNegative = _mm256_cmp_pd(x, _mm256_setzero_pd(), _CMP_GE_OQ);
  const __m256d shifted =
      _mm256_sub_pd(x, _mm256_andnot_pd(nonNegative, _mm256_set1_pd(1.0 - negativeCellTolerance)));
  const __m128i cell = _mm256_cvttpd_epi32(shifted);
  AxisFour axis;
  const __m256d below = _mm256_sub_pd(x, _mm256_cvtepi32_pd(cell));
  axis.d[0] = below;
  axis.d[1] = _mm256_sub_pd(below, _mm256_set1_pd(1.0));
  const __m256d upper = _mm256_mul_pd(
      _mm256_mul_pd(below, below),
      _mm256_sub_pd(_mm256_set1_pd(3.0), _mm256_mul_pd(_mm256_set1_pd(2.0), below)));
  axis.w[0] = _mm256_sub_pd(_mm256_set1_pd(1.0), upper);
  axis.w[1] = upper;
  const __m128i index =
      _mm_and_si128(_mm_add_epi32(cell, _mm_set1_epi32(static_cast<int>(latticeCoordinateOffset))),
                    _mm_set1_epi32(noiseHashPeriod - 1));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(axis.index), index);
  return axis;
}

__attribute__((target("avx"), always_inline)) inline __m256d axisLanesFour(const Point3* p, unsigned axis) {
  return _mm256_set_pd(p[3][axis], p[2][axis], p[1][axis], p[0][axis]);
}

// Two doubles from `low` in the low half, two from `high` in the high half.
__attribute__((target("avx"), always_inline)) inline __m256d loadHalves(const double* low, const double* high) {
  return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(low)), _mm_loadu_pd(high), 1);
}

// The four points' places along the three axes.
struct AxesFour {
  AxisFour x, y, z;

  __attribute__((target("avx"))) explicit AxesFour(const Point3* p)
      : x(axisFour(axisLanesFour(p, 0))), y(axisFour(axisLanesFour(p, 1))),
        z(axisFour(axisLanesFour(p, 2))) {}
  __attribute__((target("avx"))) AxesFour(const AxisFour& x, const AxisFour& y, const AxisFour& z)
      : x(x), y(y), z(z) {}

  // Whether the four lie in one cell of the lattice's period (their wrapped coordinates
  // agree): then their corners have one set of table slots. Neighbouring hits' points often
  // do at the low octaves.
  __attribute__((target("avx"))) bool oneCell() const {
    const __m128i sameX = sameAsFirst(x.index), sameY = sameAsFirst(y.index), sameZ = sameAsFirst(z.index);
    return _mm_movemask_epi8(_mm_and_si128(_mm_and_si128(sameX, sameY), sameZ)) == 0xFFFF;
  }

  __attribute__((target("avx"))) __m256d weight(unsigned c) const {
    return _mm256_mul_pd(_mm256_mul_pd(x.w[c & 1], y.w[(c >> 1) & 1]), z.w[c >> 2]);
  }

 private:
  __attribute__((target("avx"))) static __m128i sameAsFirst(const unsigned* index) {
    const __m128i lanes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(index));
    return _mm_cmpeq_epi32(lanes, _mm_shuffle_epi32(lanes, 0));
  }
};

struct CellFour : AxesFour {
  unsigned slots[8][4];  // [corner][lane]

  __attribute__((target("avx"))) explicit CellFour(const AxesFour& axes) : AxesFour(axes) {
    for (unsigned lane = 0; lane < 4; ++lane) {
      unsigned s[8];
      cornerSlots(x.index[lane], y.index[lane], z.index[lane], s);
      for (unsigned c = 0; c < 8; ++c) slots[c][lane] = s[c];
    }
  }
  __attribute__((target("avx"))) explicit CellFour(const Point3* p) : CellFour(AxesFour(p)) {}

  // The four lanes' table rows transposed: rows r0..r3 (four entries each) loaded as halves
  // t0 = (r0[0..1], r2[0..1]), t1 = (r1[0..1], r3[0..1]) and t2, t3 the same of entries 2..3,
  // whose unpacks are the columns (r0[e], r1[e], r2[e], r3[e]).
  __attribute__((target("avx"))) __m256d linear(unsigned c, unsigned offset) const {
    const double* v = noiseLatticeValues.data() + offset;
    const unsigned* s = slots[c];
    const __m256d t0 = loadHalves(v + s[0], v + s[2]), t1 = loadHalves(v + s[1], v + s[3]);
    const __m256d t2 = loadHalves(v + s[0] + 2, v + s[2] + 2);
    const __m256d t3 = loadHalves(v + s[1] + 2, v + s[3] + 2);
    __m256d sum = _mm256_add_pd(_mm256_mul_pd(_mm256_unpacklo_pd(t0, t1), _mm256_set1_pd(0.5)),
                                _mm256_mul_pd(_mm256_unpackhi_pd(t0, t1), x.d[c & 1]));
    sum = _mm256_add_pd(sum, _mm256_mul_pd(_mm256_unpacklo_pd(t2, t3), y.d[(c >> 1) & 1]));
    return _mm256_add_pd(sum, _mm256_mul_pd(_mm256_unpackhi_pd(t2, t3), z.d[c >> 2]));
  }
};

// Four points in one cell (AxesFour::oneCell): one set of slots, each table entry broadcast to
// the four lanes; each lane's arithmetic is CellFour's on the same entries.
struct OneCellFour : AxesFour {
  unsigned slots[8];

  __attribute__((target("avx"))) explicit OneCellFour(const AxesFour& axes) : AxesFour(axes) {
    cornerSlots(x.index[0], y.index[0], z.index[0], slots);
  }

  __attribute__((target("avx"))) __m256d linear(unsigned c, unsigned offset) const {
    const double* v = noiseLatticeValues.data() + offset + slots[c];
    __m256d sum = _mm256_add_pd(_mm256_mul_pd(_mm256_broadcast_sd(v), _mm256_set1_pd(0.5)),
                                _mm256_mul_pd(_mm256_broadcast_sd(v + 1), x.d[c & 1]));
    sum = _mm256_add_pd(sum, _mm256_mul_pd(_mm256_broadcast_sd(v + 2), y.d[(c >> 1) & 1]));
    return _mm256_add_pd(sum, _mm256_mul_pd(_mm256_broadcast_sd(v + 3), z.d[c >> 2]));
  }
};

// rangeCorrectedNoise (noise_lattice.hpp) lane by lane: the same addition and multiplication,
// and std::clamp(v, 0, 1) as max(0, v) then min(1, v), which give v itself for a NaN v and for
// -0, as clamp does.
__attribute__((target("avx"), always_inline)) inline __m256d rangeCorrectedFour(__m256d rawSum) {
  const __m256d mapped = _mm256_mul_pd(_mm256_add_pd(rawSum, _mm256_set1_pd(rawNoiseLowest)),
                                       _mm256_set1_pd(rawNoiseToUnit));
  return _mm256_min_pd(_mm256_set1_pd(1.0), _mm256_max_pd(_mm256_setzero_pd(), mapped));
}

template <typename Cell>
__attribute__((target("avx"), always_inline)) inline void noiseFourIn(const Cell& cell, double* out) {
  __m256d sum = _mm256_setzero_pd();
#pragma GCC unroll 8
  for (unsigned c : noiseOrder) {
    sum = _mm256_add_pd(sum, _mm256_mul_pd(cell.weight(c), cell.linear(c, 0)));
  }
  _mm256_storeu_pd(out, rangeCorrectedFour(sum));
}

__attribute__((target("avx"))) void noiseFour(const Point3* p, double* out) {
  const AxesFour axes(p);
  if (axes.oneCell()) {
    noiseFourIn(OneCellFour(axes), out);
  } else {
    noiseFourIn(CellFour(axes), out);
  }
}

template <unsigned C, typename Cell>
__attribute__((target("avx"), always_inline)) inline void vectorFourIn(const Cell& cell, NoiseVector<C>* out) {
  __m256d sum[C];
  for (__m256d& s : sum) s = _mm256_setzero_pd();
#pragma GCC unroll 8
  for (unsigned c : vectorOrder) {
    const __m256d weight = cell.weight(c);
    for (unsigned axis = 0; axis < C; ++axis) {
      sum[axis] = _mm256_add_pd(
          sum[axis], _mm256_mul_pd(weight, cell.linear(c, axis * vectorComponentStride)));
    }
  }
  double lanes[C][4];
  for (unsigned axis = 0; axis < C; ++axis) _mm256_storeu_pd(lanes[axis], sum[axis]);
  for (unsigned lane = 0; lane < 4; ++lane) out[lane] = laneVector(lanes, lane);
}

template <unsigned C>
__attribute__((target("avx"))) void vectorFour(const Point3* p, NoiseVector<C>* out) {
  const AxesFour axes(p);
  if (axes.oneCell()) {
    vectorFourIn<C>(OneCellFour(axes), out);
  } else {
    vectorFourIn<C>(CellFour(axes), out);
  }
}

// Six points (turbulence's octaves): four in an AVX register and two in an SSE2 one, in one
// function (the four's sums and the two's one after the other: interleaved, their registers
// did not fit in the processor's sixteen).
__attribute__((target("avx"))) void noiseSix(const Point3* p, double* out) {
  const CellFour four(p);
  const CellTwo two(p[4], p[5]);
  __m256d sum4 = _mm256_setzero_pd();
  __m128d sum2 = _mm_setzero_pd();
#pragma GCC unroll 8
  for (unsigned c : noiseOrder) {
    sum4 = _mm256_add_pd(sum4, _mm256_mul_pd(four.weight(c), four.linear(c, 0)));
  }
#pragma GCC unroll 8
  for (unsigned c : noiseOrder) {
    sum2 = _mm_add_pd(sum2, _mm_mul_pd(two.weight(c), two.linear(c, 0)));
  }
  double lanes[6];
  _mm256_storeu_pd(lanes, sum4);
  _mm_storeu_pd(lanes + 4, sum2);
  for (unsigned lane = 0; lane < 6; ++lane) out[lane] = rangeCorrectedNoise(lanes[lane]);
}

template <unsigned C>
__attribute__((target("avx"))) void vectorSix(const Point3* p, NoiseVector<C>* out) {
  const CellFour four(p);
  const CellTwo two(p[4], p[5]);
  __m256d sum4[C];
  __m128d sum2[C];
  for (__m256d& s : sum4) s = _mm256_setzero_pd();
  for (__m128d& s : sum2) s = _mm_setzero_pd();
#pragma GCC unroll 8
  for (unsigned c : vectorOrder) {
    const __m256d weight = four.weight(c);
    for (unsigned axis = 0; axis < C; ++axis) {
      sum4[axis] = _mm256_add_pd(
          sum4[axis], _mm256_mul_pd(weight, four.linear(c, axis * vectorComponentStride)));
    }
  }
#pragma GCC unroll 8
  for (unsigned c : vectorOrder) {
    const __m128d weight = two.weight(c);
    for (unsigned axis = 0; axis < C; ++axis) {
      sum2[axis] = _mm_add_pd(sum2[axis],
                              _mm_mul_pd(weight, two.linear(c, axis * vectorComponentStride)));
    }
  }
  double lanes[C][6];
  for (unsigned axis = 0; axis < C; ++axis) {
    _mm256_storeu_pd(lanes[axis], sum4[axis]);
    _mm_storeu_pd(lanes[axis] + 4, sum2[axis]);
  }
  for (unsigned lane = 0; lane < 6; ++lane) out[lane] = laneVector(lanes, lane);
}

template <unsigned C>
void vectorsTwoAtATime(std::span<const Point3> points, std::span<NoiseVector<C>> vectors) {
  assert(points.size() == vectors.size());
  std::size_t i = 0;
  for (; i + 2 <= points.size(); i += 2) vectorTwo<C>(points[i], points[i + 1], &vectors[i]);
  if (i < points.size()) vectors[i] = NoiseVector<C>(latticeNoiseVector(points[i]));
}

// Fours, and two left over taken with the last four as six.
template <unsigned C>
void vectorsFourAtATime(std::span<const Point3> points, std::span<NoiseVector<C>> vectors) {
  assert(points.size() == vectors.size());
  std::size_t i = 0;
  while (points.size() - i >= 4) {
    if (points.size() - i == 6) {
      vectorSix<C>(&points[i], &vectors[i]);
      i += 6;
    } else {
      vectorFour<C>(&points[i], &vectors[i]);
      i += 4;
    }
  }
  vectorsTwoAtATime<C>(points.subspan(i), vectors.subspan(i));
}

}  // namespace

namespace noise_lanes {

void noiseTwoAtATime(std::span<const Point3> points, std::span<double> noise) {
  assert(points.size() == noise.size());
  std::size_t i = 0;
  for (; i + 2 <= points.size(); i += 2) noiseTwo(points[i], points[i + 1], &noise[i]);
  if (i < points.size()) noise[i] = latticeNoise(points[i]);
}

// Fours, and two left over taken with the last four as six.
void noiseFourAtATime(std::span<const Point3> points, std::span<double> noise) {
  assert(points.size() == noise.size());
  std::size_t i = 0;
  while (points.size() - i >= 4) {
    if (points.size() - i == 6) {
      noiseSix(&points[i], &noise[i]);
      i += 6;
    } else {
      noiseFour(&points[i], &noise[i]);
      i += 4;
    }
  }
  noiseTwoAtATime(points.subspan(i), noise.subspan(i));
}

void vectorTwoAtATime(std::span<const Point3> points, std::span<Vec3> vectors) {
  vectorsTwoAtATime<3>(points, vectors);
}
void vectorFourAtATime(std::span<const Point3> points, std::span<Vec3> vectors) {
  vectorsFourAtATime<3>(points, vectors);
}
void vectorXYTwoAtATime(std::span<const Point3> points, std::span<glm::dvec2> vectors) {
  vectorsTwoAtATime<2>(points, vectors);
}
void vectorXYFourAtATime(std::span<const Point3> points, std::span<glm::dvec2> vectors) {
  vectorsFourAtATime<2>(points, vectors);
}

}  // namespace noise_lanes

void PointLanes::set(std::span<const Point3> points) {
  assert(points.size() <= capacity && !points.empty());
  count = points.size();
  for (std::size_t i = 0; i < capacity; ++i) {
    const Point3& p = points[i < count ? i : 0];
    x[i] = p.x;
    y[i] = p.y;
    z[i] = p.z;
  }
}

namespace {

// Lanes i..i+3 of the points, times the frequency where scaled (the multiplication of
// Point3 * double, lane by lane).
struct ScaledFour {
  __m256d x, y, z;
  __attribute__((target("avx"), always_inline)) ScaledFour(const PointLanes& p, std::size_t i, bool scaled,
                                                           double frequency)
      : x(_mm256_load_pd(p.x + i)), y(_mm256_load_pd(p.y + i)), z(_mm256_load_pd(p.z + i)) {
    if (scaled) {
      const __m256d f = _mm256_set1_pd(frequency);
      x = _mm256_mul_pd(x, f);
      y = _mm256_mul_pd(y, f);
      z = _mm256_mul_pd(z, f);
    }
  }
  __attribute__((target("avx"))) AxesFour axes() const { return AxesFour(axisFour(x), axisFour(y), axisFour(z)); }
};

__attribute__((target("avx"))) void noiseOfLanesFour(const PointLanes& points, bool scaled, double frequency,
                                                    double* noise) {
  for (std::size_t i = 0; i < points.count; i += 4) {
    const AxesFour axes = ScaledFour(points, i, scaled, frequency).axes();
    if (axes.oneCell()) {
      noiseFourIn(OneCellFour(axes), noise + i);
    } else {
      noiseFourIn(CellFour(axes), noise + i);
    }
  }
}

__attribute__((target("avx"))) void vectorXYOfLanesFour(const PointLanes& points, bool scaled, double frequency,
                                                       glm::dvec2* vectors) {
  for (std::size_t i = 0; i < points.count; i += 4) {
    const AxesFour axes = ScaledFour(points, i, scaled, frequency).axes();
    if (axes.oneCell()) {
      vectorFourIn<2>(OneCellFour(axes), vectors + i);
    } else {
      vectorFourIn<2>(CellFour(axes), vectors + i);
    }
  }
}


// ---- eight points at a time (AVX-512), the octave forms ----
//
// GCC 12's AVX-512 intrinsics pass an undefined register as the unused pass-through operand
// of their masked built-ins and then warn that it may be used uninitialized, a false report:
// silenced for this section.
#if defined(__GNUC__) && !defined(__clang__)  // a GCC warning; clang has no such group
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
//
// A packet's sixteen hits are rows of four; an octave's eight lanes are two rows, each of
// which often lies in one lattice cell at the low octaves (HalvesEight), the other eights
// lane by lane (CellEight). Each lane's arithmetic is CellFour's.

struct AxisEight {
  __m512d d[2], w[2];
  __m256i index;  // the wrapped lattice coordinate of each lane
};

// axisFour in eight lanes. The cell's shift, x - (1 - tolerance), is made in the lanes where
// x >= 0 fails (x < 0 or NaN, as axisFour's mask takes them); the others keep x, which is
// axisFour's x - (+0) to the bit (-0 included).
__attribute__((target("avx512f"))) inline AxisEight axisEight(__m512d x) {
  const __mmask8 shift = _mm512_cmp_pd_mask(x, _mm512_setzero_pd(), _CMP_NGE_UQ);
  const __m512d shifted = _mm512_mask_sub_pd(x, shift, x, _mm512_set1_pd(1.0 - negativeCellTolerance));
  const __m256i cell = _mm512_cvttpd_epi32(shifted);  // cvttpd2dq, as in the other widths
  AxisEight axis;
  const __m512d below = _mm512_sub_pd(x, _mm512_cvtepi32_pd(cell));
  axis.d[0] = below;
  axis.d[1] = _mm512_sub_pd(below, _mm512_set1_pd(1.0));
  const __m512d upper = _mm512_mul_pd(
      _mm512_mul_pd(below, below),
      _mm512_sub_pd(_mm512_set1_pd(3.0), _mm512_mul_pd(_mm512_set1_pd(2.0), below)));
  axis.w[0] = _mm512_sub_pd(_mm512_set1_pd(1.0), upper);
  axis.w[1] = upper;
  axis.index = _mm256_and_si256(
      _mm256_add_epi32(cell, _mm256_set1_epi32(static_cast<int>(latticeCoordinateOffset))),
      _mm256_set1_epi32(noiseHashPeriod - 1));
  return axis;
}

struct AxesEight {
  AxisEight x, y, z;

  // Lanes i..i+7 of the points, times the frequency where scaled (Point3 * double).
  __attribute__((target("avx512f"))) AxesEight(const PointLanes& p, std::size_t i, bool scaled, double frequency) {
    __m512d px = _mm512_loadu_pd(p.x + i), py = _mm512_loadu_pd(p.y + i), pz = _mm512_loadu_pd(p.z + i);
    if (scaled) {
      const __m512d f = _mm512_set1_pd(frequency);
      px = _mm512_mul_pd(px, f);
      py = _mm512_mul_pd(py, f);
      pz = _mm512_mul_pd(pz, f);
    }
    x = axisEight(px);
    y = axisEight(py);
    z = axisEight(pz);
  }

  // Whether lanes 0-3 lie in one cell of the lattice's period, and lanes 4-7 in one (their
  // wrapped coordinates agree with lane 0's, lane 4's).
  __attribute__((target("avx512f"))) bool halvesInOneCell() const {
    const __m256i same = _mm256_and_si256(_mm256_and_si256(sameAsHalfFirst(x.index), sameAsHalfFirst(y.index)),
                                          sameAsHalfFirst(z.index));
    return _mm256_movemask_epi8(same) == -1;
  }

  __attribute__((target("avx512f"))) __m512d weight(unsigned c) const {
    return _mm512_mul_pd(_mm512_mul_pd(x.w[c & 1], y.w[(c >> 1) & 1]), z.w[c >> 2]);
  }

  // ((v0 * 0.5 + v1 dx) + v2 dy) + v3 dz of corner c, with the table entries v0..v3 as lanes.
  __attribute__((target("avx512f"))) __m512d linearOf(unsigned c, __m512d v0, __m512d v1, __m512d v2,
                                                      __m512d v3) const {
    __m512d sum = _mm512_add_pd(_mm512_mul_pd(v0, _mm512_set1_pd(0.5)), _mm512_mul_pd(v1, x.d[c & 1]));
    sum = _mm512_add_pd(sum, _mm512_mul_pd(v2, y.d[(c >> 1) & 1]));
    return _mm512_add_pd(sum, _mm512_mul_pd(v3, z.d[c >> 2]));
  }

 private:
  __attribute__((target("avx512f"))) static __m256i sameAsHalfFirst(__m256i index) {
    return _mm256_cmpeq_epi32(index, _mm256_permutevar8x32_epi32(index, _mm256_setr_epi32(0, 0, 0, 0, 4, 4, 4, 4)));
  }
};

// Four table entries from `low` in lanes 0-3 and four from `high` in lanes 4-7.
__attribute__((target("avx512f"), always_inline)) inline __m512d rowHalves(const double* low, const double* high) {
  return _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(low)), _mm256_loadu_pd(high), 1);
}

// Each lane its own corners' table slots.
struct CellEight : AxesEight {
  unsigned slots[8][8];  // [corner][lane]

  __attribute__((target("avx512f"))) explicit CellEight(const AxesEight& axes) : AxesEight(axes) {
    alignas(32) unsigned xi[8], yi[8], zi[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(xi), x.index);
    _mm256_store_si256(reinterpret_cast<__m256i*>(yi), y.index);
    _mm256_store_si256(reinterpret_cast<__m256i*>(zi), z.index);
    for (unsigned lane = 0; lane < 8; ++lane) {
      unsigned s[8];
      cornerSlots(xi[lane], yi[lane], zi[lane], s);
      for (unsigned c = 0; c < 8; ++c) slots[c][lane] = s[c];
    }
  }

  // The eight lanes' table rows transposed: rows r0..r7 loaded as t0 = (r0, r2), t1 = (r1, r3),
  // t2 = (r4, r6), t3 = (r5, r7); the unpacks of t0, t1 hold (r0[e], r1[e]) and (r2[e], r3[e])
  // in their 128-bit blocks (e = 0, 2 in blocks 0, 2 and 1, 3), those of t2, t3 the same of
  // r4..r7, and a shuffle of blocks puts each entry's eight in lane order.
  __attribute__((target("avx512f"))) __m512d linear(unsigned c, unsigned offset) const {
    const double* v = noiseLatticeValues.data() + offset;
    const unsigned* s = slots[c];
    const __m512d t0 = rowHalves(v + s[0], v + s[2]), t1 = rowHalves(v + s[1], v + s[3]);
    const __m512d t2 = rowHalves(v + s[4], v + s[6]), t3 = rowHalves(v + s[5], v + s[7]);
    const __m512d even01 = _mm512_unpacklo_pd(t0, t1), odd01 = _mm512_unpackhi_pd(t0, t1);
    const __m512d even45 = _mm512_unpacklo_pd(t2, t3), odd45 = _mm512_unpackhi_pd(t2, t3);
    constexpr int first = _MM_SHUFFLE(2, 0, 2, 0), second = _MM_SHUFFLE(3, 1, 3, 1);
    return linearOf(c, _mm512_shuffle_f64x2(even01, even45, first), _mm512_shuffle_f64x2(odd01, odd45, first),
                    _mm512_shuffle_f64x2(even01, even45, second), _mm512_shuffle_f64x2(odd01, odd45, second));
  }
};

// Entry e of lanes 0-3 in each of lanes 0-3, and of lanes 4-7 in each of those.
__attribute__((target("avx512f"), always_inline)) inline __m512d spread(__m512d rows, long long e) {
  return _mm512_permutexvar_pd(_mm512_setr_epi64(e, e, e, e, e + 4, e + 4, e + 4, e + 4), rows);
}

// Lanes 0-3 in one cell and lanes 4-7 in one (AxesEight::halvesInOneCell): the two cells'
// rows, each entry spread over its half's lanes.
struct HalvesEight : AxesEight {
  unsigned slots[2][8];  // [half][corner]

  __attribute__((target("avx512f"))) explicit HalvesEight(const AxesEight& axes) : AxesEight(axes) {
    alignas(32) unsigned xi[8], yi[8], zi[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(xi), x.index);
    _mm256_store_si256(reinterpret_cast<__m256i*>(yi), y.index);
    _mm256_store_si256(reinterpret_cast<__m256i*>(zi), z.index);
    cornerSlots(xi[0], yi[0], zi[0], slots[0]);
    cornerSlots(xi[4], yi[4], zi[4], slots[1]);
  }

  __attribute__((target("avx512f"))) __m512d linear(unsigned c, unsigned offset) const {
    const double* v = noiseLatticeValues.data() + offset;
    const __m512d rows = rowHalves(v + slots[0][c], v + slots[1][c]);
    return linearOf(c, spread(rows, 0), spread(rows, 1), spread(rows, 2), spread(rows, 3));
  }
};

// Whether all eight lanes from lane i on are written, or lanes i..i+3 alone: the outputs have
// room to points.count rounded up to four (noise_lanes.hpp), and i is a multiple of eight.
inline bool eightToWrite(const PointLanes& points, std::size_t i) { return points.count - i > 4; }

template <typename Cell>
__attribute__((target("avx512f"), always_inline)) inline void noiseEightIn(const Cell& cell, bool eight,
                                                                           double* out) {
  __m512d sum = _mm512_setzero_pd();
#pragma GCC unroll 8
  for (unsigned c : noiseOrder) sum = _mm512_add_pd(sum, _mm512_mul_pd(cell.weight(c), cell.linear(c, 0)));
  // rangeCorrectedFour's operations.
  const __m512d mapped =
      _mm512_mul_pd(_mm512_add_pd(sum, _mm512_set1_pd(rawNoiseLowest)), _mm512_set1_pd(rawNoiseToUnit));
  _mm512_mask_storeu_pd(out, eight ? 0xFF : 0x0F, _mm512_min_pd(_mm512_set1_pd(1.0), _mm512_max_pd(_mm512_setzero_pd(), mapped)));
}

template <typename Cell>
__attribute__((target("avx512f"), always_inline)) inline void vectorXYEightIn(const Cell& cell, bool eight,
                                                                              glm::dvec2* out) {
  __m512d sumX = _mm512_setzero_pd(), sumY = _mm512_setzero_pd();
#pragma GCC unroll 8
  for (unsigned c : vectorOrder) {
    const __m512d weight = cell.weight(c);
    sumX = _mm512_add_pd(sumX, _mm512_mul_pd(weight, cell.linear(c, 0)));
    sumY = _mm512_add_pd(sumY, _mm512_mul_pd(weight, cell.linear(c, vectorComponentStride)));
  }
  // Lane by lane as (x, y) pairs: the unpacks hold lanes (0, 2, 4, 6) and (1, 3, 5, 7).
  const __m512d even = _mm512_unpacklo_pd(sumX, sumY), odd = _mm512_unpackhi_pd(sumX, sumY);
  const __m512d first = _mm512_permutex2var_pd(even, _mm512_setr_epi64(0, 1, 8, 9, 2, 3, 10, 11), odd);
  const __m512d second = _mm512_permutex2var_pd(even, _mm512_setr_epi64(4, 5, 12, 13, 6, 7, 14, 15), odd);
  _mm512_storeu_pd(&out[0].x, first);
  if (eight) _mm512_storeu_pd(&out[4].x, second);
}

__attribute__((target("avx512f"))) void noiseOfLanesEight(const PointLanes& points, bool scaled, double frequency,
                                                          double* noise) {
  for (std::size_t i = 0; i < points.count; i += 8) {
    const AxesEight axes(points, i, scaled, frequency);
    if (axes.halvesInOneCell()) {
      noiseEightIn(HalvesEight(axes), eightToWrite(points, i), noise + i);
    } else {
      noiseEightIn(CellEight(axes), eightToWrite(points, i), noise + i);
    }
  }
}

__attribute__((target("avx512f"))) void vectorXYOfLanesEight(const PointLanes& points, bool scaled, double frequency,
                                                             glm::dvec2* vectors) {
  for (std::size_t i = 0; i < points.count; i += 8) {
    const AxesEight axes(points, i, scaled, frequency);
    if (axes.halvesInOneCell()) {
      vectorXYEightIn(HalvesEight(axes), eightToWrite(points, i), vectors + i);
    } else {
      vectorXYEightIn(CellEight(axes), eightToWrite(points, i), vectors + i);
    }
  }
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

// Without AVX: the points made and taken two at a time.
void pointsOfLanes(const PointLanes& points, bool scaled, double frequency, Point3* out) {
  for (std::size_t i = 0; i < points.count; ++i) {
    const Point3 p(points.x[i], points.y[i], points.z[i]);
    out[i] = scaled ? p * frequency : p;
  }
}

}  // namespace

namespace noise_lanes {

void noiseOfLanesTwoAtATime(const PointLanes& points, bool scaled, double frequency, double* noise) {
  Point3 p[PointLanes::capacity];
  pointsOfLanes(points, scaled, frequency, p);
  noiseTwoAtATime(std::span<const Point3>(p, points.count), std::span<double>(noise, points.count));
}
void noiseOfLanesFourAtATime(const PointLanes& points, bool scaled, double frequency, double* noise) {
  noiseOfLanesFour(points, scaled, frequency, noise);
}
void vectorXYOfLanesTwoAtATime(const PointLanes& points, bool scaled, double frequency, glm::dvec2* vectors) {
  Point3 p[PointLanes::capacity];
  pointsOfLanes(points, scaled, frequency, p);
  vectorXYTwoAtATime(std::span<const Point3>(p, points.count), std::span<glm::dvec2>(vectors, points.count));
}
void vectorXYOfLanesFourAtATime(const PointLanes& points, bool scaled, double frequency, glm::dvec2* vectors) {
  vectorXYOfLanesFour(points, scaled, frequency, vectors);
}
void noiseOfLanesEightAtATime(const PointLanes& points, bool scaled, double frequency, double* noise) {
  noiseOfLanesEight(points, scaled, frequency, noise);
}
void vectorXYOfLanesEightAtATime(const PointLanes& points, bool scaled, double frequency, glm::dvec2* vectors) {
  vectorXYOfLanesEight(points, scaled, frequency, vectors);
}

}  // namespace noise_lanes

void latticeNoiseOfLanes(const PointLanes& points, bool scaled, double frequency, double* noise) {
  if (processorHasAvx512()) {
    noise_lanes::noiseOfLanesEightAtATime(points, scaled, frequency, noise);
  } else if (processorHasAvx()) {
    noise_lanes::noiseOfLanesFourAtATime(points, scaled, frequency, noise);
  } else {
    noise_lanes::noiseOfLanesTwoAtATime(points, scaled, frequency, noise);
  }
}

void latticeNoiseVectorXYOfLanes(const PointLanes& points, bool scaled, double frequency, glm::dvec2* vectors) {
  if (processorHasAvx512()) {
    noise_lanes::vectorXYOfLanesEightAtATime(points, scaled, frequency, vectors);
  } else if (processorHasAvx()) {
    noise_lanes::vectorXYOfLanesFourAtATime(points, scaled, frequency, vectors);
  } else {
    noise_lanes::vectorXYOfLanesTwoAtATime(points, scaled, frequency, vectors);
  }
}

void latticeNoiseAtPoints(std::span<const Point3> points, std::span<double> noise) {
  if (processorHasAvx()) {
    noise_lanes::noiseFourAtATime(points, noise);
  } else {
    noise_lanes::noiseTwoAtATime(points, noise);
  }
}

void latticeNoiseVectorAtPoints(std::span<const Point3> points, std::span<Vec3> vectors) {
  if (processorHasAvx()) {
    noise_lanes::vectorFourAtATime(points, vectors);
  } else {
    noise_lanes::vectorTwoAtATime(points, vectors);
  }
}

void latticeNoiseVectorXYAtPoints(std::span<const Point3> points, std::span<glm::dvec2> vectors) {
  if (processorHasAvx()) {
    noise_lanes::vectorXYFourAtATime(points, vectors);
  } else {
    noise_lanes::vectorXYTwoAtATime(points, vectors);
  }
}


}  // namespace hillray
