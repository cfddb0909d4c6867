#include "render/accel/ray_box.hpp"

#include <immintrin.h>

namespace hillray {

// RayPacketBoxTest::meets four rays to an AVX register: the SSE2 form's operations, in its
// order, on the same doubles (the target attribute enables AVX for this function only, not
// FMA, so nothing is contracted); _mm256_max_pd and _mm256_min_pd return their second operand
// when either is NaN, as _mm_max_pd and _mm_min_pd do, and _CMP_LE_OS is _mm_cmple_pd's
// ordered comparison. Called only where RayPacketBoxTest::fourWide() found AVX.
__attribute__((target("avx"))) std::uint32_t RayPacketBoxTest::meetsFourAtATime(
    const Bounds3& box, const double* tMax, std::uint32_t active) const {
  __m256d nearPlanes[3], farPlanes[3];
  for (int a = 0; a < 3; ++a) {
    nearPlanes[a] = _mm256_set1_pd(negative_[a] ? box.upper[a] : box.lower[a]);
    farPlanes[a] = _mm256_set1_pd(negative_[a] ? box.lower[a] : box.upper[a]);
  }
  const __m256d shrink = _mm256_set1_pd(RayBoxTest::shrink);
  const __m256d grow = _mm256_set1_pd(RayBoxTest::grow);
  std::uint32_t met = 0;
  for (int i = 0; i < count_; i += 4) {
    if (((active >> i) & 15u) == 0) continue;  // no ray of the four asks
    __m256d lo = _mm256_setzero_pd();
    __m256d hi = _mm256_loadu_pd(tMax + i);
    for (int a = 0; a < 3; ++a) {
      const __m256d o = _mm256_load_pd(&origin_[a][i]);
      const __m256d r = _mm256_load_pd(&reciprocal_[a][i]);
      const __m256d t0 = _mm256_mul_pd(_mm256_mul_pd(_mm256_sub_pd(nearPlanes[a], o), r), shrink);
      const __m256d t1 = _mm256_mul_pd(_mm256_mul_pd(_mm256_sub_pd(farPlanes[a], o), r), grow);
      lo = _mm256_max_pd(t0, lo);  // t0 > lo ? t0 : lo
      hi = _mm256_min_pd(t1, hi);  // t1 < hi ? t1 : hi
    }
    met |= std::uint32_t(_mm256_movemask_pd(_mm256_cmp_pd(lo, hi, _CMP_LE_OS))) << i;
  }
  return met & active;
}

}  // namespace hillray
