#include "render/shapes/tapered_tube_walls.hpp"

#include <immintrin.h>  // AVX in taperedWallRootsTogether only (chosen at run time)

#include <cmath>

namespace hillray {

bool taperedWallRoots(const Point3& o, const Vec3& d, double k, double a, double r0,
                      double t[2]) {
  const double rOrigin = r0 + k * o.z;
  const double b = o.x * d.x + o.y * d.y - k * rOrigin * d.z;
  const double c = o.x * o.x + o.y * o.y - rOrigin * rOrigin;
  const double discriminant = b * b - a * c;
  if (discriminant < 0.0) return false;
  const auto polish = [&](double root) {
    const Point3 p = o + root * d;
    const double r = r0 + k * p.z;
    const double f = p.x * p.x + p.y * p.y - r * r;
    const double slope = 2.0 * (p.x * d.x + p.y * d.y - k * r * d.z);
    return slope != 0.0 ? root - f / slope : root;
  };
  const double q = -(b + std::copysign(std::sqrt(discriminant), b));
  t[0] = polish(q == 0.0 ? 0.0 : c / q);
  t[1] = polish(q / a);
  return true;
}

namespace {

// One Newton step on each of four roots along o + t d, as the one-wall function takes it:
// lanes 0 and 1 on the outer wall (r0 = 1), lanes 2 and 3 on the inner (r0 = innerBase).
__attribute__((target("avx"), always_inline)) inline void polishFour(__m256d roots, const Point3& o,
                                                                    const Vec3& d, double k,
                                                                    double innerBase, double t[4]) {
  const __m256d k4 = _mm256_set1_pd(k);
  const __m256d dx = _mm256_set1_pd(d.x), dy = _mm256_set1_pd(d.y), dz = _mm256_set1_pd(d.z);
  const __m256d px = _mm256_add_pd(_mm256_set1_pd(o.x), _mm256_mul_pd(roots, dx));
  const __m256d py = _mm256_add_pd(_mm256_set1_pd(o.y), _mm256_mul_pd(roots, dy));
  const __m256d pz = _mm256_add_pd(_mm256_set1_pd(o.z), _mm256_mul_pd(roots, dz));
  const __m256d r4 = _mm256_set_m128d(_mm_set1_pd(innerBase), _mm_set1_pd(1.0));
  const __m256d r = _mm256_add_pd(r4, _mm256_mul_pd(k4, pz));
  const __m256d f = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(px, px), _mm256_mul_pd(py, py)),
                                  _mm256_mul_pd(r, r));
  const __m256d slope = _mm256_mul_pd(
      _mm256_set1_pd(2.0),
      _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(px, dx), _mm256_mul_pd(py, dy)),
                    _mm256_mul_pd(_mm256_mul_pd(k4, r), dz)));
  const __m256d stepped = _mm256_sub_pd(roots, _mm256_div_pd(f, slope));
  // Where the slope is 0 (or NaN, which != 0 lets through as the scalar test does) the root
  // as it was: only an exactly zero slope keeps it.
  const __m256d flat = _mm256_cmp_pd(slope, _mm256_setzero_pd(), _CMP_EQ_OQ);
  _mm256_storeu_pd(t, _mm256_blendv_pd(stepped, roots, flat));
}

// c/q and q/a (numerator over denominator in each lane), c/q being 0 where q = 0 (the lanes of
// q/a compare a, which is not 0).
__attribute__((target("avx"), always_inline)) inline __m256d rootsOverTheirDenominators(__m256d numerator,
                                                                                       __m256d denominator) {
  return _mm256_andnot_pd(_mm256_cmp_pd(denominator, _mm256_setzero_pd(), _CMP_EQ_OQ),
                          _mm256_div_pd(numerator, denominator));
}

}  // namespace

__attribute__((target("avx"))) unsigned taperedWallRootsTogether(const Point3& o, const Vec3& d,
                                                                   double k, double a,
                                                                   double innerBase,
                                                                   double t[4]) {
  const __m128d signBit = _mm_set1_pd(-0.0);
  // The quadratics: lane 0 the outer wall (r0 = 1), lane 1 the inner. The terms in x and y are
  // the walls' common ones, made once as each wall makes them.
  const __m128d kk = _mm_set1_pd(k);
  const __m128d r0 = _mm_set_pd(innerBase, 1.0);
  const __m128d rOrigin = _mm_add_pd(r0, _mm_mul_pd(kk, _mm_set1_pd(o.z)));
  const __m128d b = _mm_sub_pd(_mm_set1_pd(o.x * d.x + o.y * d.y),
                               _mm_mul_pd(_mm_mul_pd(kk, rOrigin), _mm_set1_pd(d.z)));
  const __m128d c = _mm_sub_pd(_mm_set1_pd(o.x * o.x + o.y * o.y), _mm_mul_pd(rOrigin, rOrigin));
  const __m128d discriminant = _mm_sub_pd(_mm_mul_pd(b, b), _mm_mul_pd(_mm_set1_pd(a), c));
  // Not negative: !(discriminant < 0), so NaN counts as the scalar test lets it through.
  const unsigned real =
      unsigned(_mm_movemask_pd(_mm_cmpnlt_pd(discriminant, _mm_setzero_pd())));
  // q = -(b + copysign(sqrt(discriminant), b)); a negative discriminant's NaN stays in its
  // lane, whose roots are not used.
  const __m128d root = _mm_sqrt_pd(discriminant);
  const __m128d signed_ = _mm_or_pd(_mm_andnot_pd(signBit, root), _mm_and_pd(signBit, b));
  const __m128d q = _mm_xor_pd(_mm_add_pd(b, signed_), signBit);

  // The four roots: c/q and q/a of the outer wall in lanes 0 and 1, of the inner in 2 and 3.
  const __m128d aa = _mm_set1_pd(a);
  const __m256d numerator = _mm256_set_m128d(_mm_unpackhi_pd(c, q), _mm_unpacklo_pd(c, q));
  const __m256d denominator = _mm256_set_m128d(_mm_unpackhi_pd(q, aa), _mm_unpacklo_pd(q, aa));
  __m256d roots = _mm256_div_pd(numerator, denominator);
  // c/q is 0 where q = 0 (the lanes of q/a compare a, which is not 0).
  roots = _mm256_andnot_pd(_mm256_cmp_pd(denominator, _mm256_setzero_pd(), _CMP_EQ_OQ), roots);

  polishFour(roots, o, d, k, innerBase, t);
  return real;
}

__attribute__((target("avx"))) unsigned taperedWallRootsOfTwoRays(const Point3& o0, const Vec3& d0, double a0,
                                                                   const Point3& o1, const Vec3& d1, double a1,
                                                                   double k, double innerBase, double t0[4],
                                                                   double t1[4]) {
  const __m256d signBit = _mm256_set1_pd(-0.0);
  // The four quadratics: lanes 0 and 1 ray 0's outer and inner wall, lanes 2 and 3 ray 1's.
  // Each ray's terms in x and y are made once, as the one-ray function makes them.
  const __m256d kk = _mm256_set1_pd(k);
  const __m256d r0 = _mm256_set_pd(innerBase, 1.0, innerBase, 1.0);
  const __m256d oz = _mm256_set_pd(o1.z, o1.z, o0.z, o0.z);
  const __m256d dz = _mm256_set_pd(d1.z, d1.z, d0.z, d0.z);
  const double along0 = o0.x * d0.x + o0.y * d0.y, along1 = o1.x * d1.x + o1.y * d1.y;
  const double square0 = o0.x * o0.x + o0.y * o0.y, square1 = o1.x * o1.x + o1.y * o1.y;
  const __m256d rOrigin = _mm256_add_pd(r0, _mm256_mul_pd(kk, oz));
  const __m256d b = _mm256_sub_pd(_mm256_set_pd(along1, along1, along0, along0),
                                  _mm256_mul_pd(_mm256_mul_pd(kk, rOrigin), dz));
  const __m256d c = _mm256_sub_pd(_mm256_set_pd(square1, square1, square0, square0),
                                  _mm256_mul_pd(rOrigin, rOrigin));
  const __m256d aa = _mm256_set_pd(a1, a1, a0, a0);
  const __m256d discriminant = _mm256_sub_pd(_mm256_mul_pd(b, b), _mm256_mul_pd(aa, c));
  // Not negative: !(discriminant < 0), so NaN counts as the scalar test lets it through.
  const unsigned real = unsigned(
      _mm256_movemask_pd(_mm256_cmp_pd(discriminant, _mm256_setzero_pd(), _CMP_NLT_UQ)));
  const __m256d root = _mm256_sqrt_pd(discriminant);
  const __m256d signed_ = _mm256_or_pd(_mm256_andnot_pd(signBit, root), _mm256_and_pd(signBit, b));
  const __m256d q = _mm256_xor_pd(_mm256_add_pd(b, signed_), signBit);

  // Each ray's four roots as the one-ray function lays them out: c/q and q/a of the outer
  // wall, then of the inner.
  const __m256d cqLow = _mm256_unpacklo_pd(c, q), cqHigh = _mm256_unpackhi_pd(c, q);
  const __m256d qaLow = _mm256_unpacklo_pd(q, aa), qaHigh = _mm256_unpackhi_pd(q, aa);
  const __m256d roots0 = rootsOverTheirDenominators(_mm256_permute2f128_pd(cqLow, cqHigh, 0x20),
                                                     _mm256_permute2f128_pd(qaLow, qaHigh, 0x20));
  const __m256d roots1 = rootsOverTheirDenominators(_mm256_permute2f128_pd(cqLow, cqHigh, 0x31),
                                                     _mm256_permute2f128_pd(qaLow, qaHigh, 0x31));
  polishFour(roots0, o0, d0, k, innerBase, t0);
  polishFour(roots1, o1, d1, k, innerBase, t1);
  return real;
}

}  // namespace hillray
