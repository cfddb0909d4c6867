#include "render/accel/triangle_run_list.hpp"

#include "render/accel/embree_bvh.hpp"
#include "render/accel/ray_box.hpp"
#include "render/cpu_features.hpp"

#include <immintrin.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace hillray {
namespace {

constexpr std::size_t blockDoubles = 24;  // a block of four runs: 6 coordinates x 4 runs

double maxNorm(const Vec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// Whether the ray's own error reach stays within margin / 8 where the exact test reads it: the
// bound and its argument are embree_bvh.cpp's (ownErrorFits there), computed the same way, so a
// ray is tested against every run exactly when Embree's path would test it against every
// primitive for its error.
bool ownErrorFits(const Ray& ray, double largest, double extent, double margin) {
  const Vec3& o = ray.originError;
  const Vec3& d = ray.directionError;
  double bound = std::max(std::max(o.x, o.y), o.z);  // (bounds: no sign to drop)
  const double directionErrorNorm = std::max(std::max(d.x, d.y), d.z);
  if (directionErrorNorm != 0.0) bound += (maxNorm(ray.origin) + extent) / largest * directionErrorNorm;
  return bound <= 0.125 * margin;
}

// The lanes of `lanes` with a range to search (tMin < tMax) whose ray `look(i)` says may meet
// a run (it notes the ray's runs), each lane's limit set to its tMax: a packet's set-up, for
// the nearest and the any-hit question alike.
template <class Look>
std::uint32_t lanesWithRuns(double tMin, std::span<const double> tMax, std::uint32_t lanes, double* limit, Look look) {
  std::uint32_t asked = 0;
  for (std::uint32_t left = lanes; left != 0; left &= left - 1) {
    const int i = std::countr_zero(left);
    if (!(tMin < tMax[std::size_t(i)]) || !look(std::size_t(i))) continue;
    limit[i] = tMax[std::size_t(i)];
    asked |= 1u << i;
  }
  return asked;
}

// The runs of `blocks` blocks whose box the ray meets for some t >= 0, by RayBoxTest's rule
// (ray_box.hpp) with tMin = 0 and tMax = infinity: bit 4b + j for run j of block b.
std::uint64_t boxesMetOneByOne(const RayBoxTest& test, const double* boxes, std::size_t blocks) {
  std::uint64_t met = 0;
  for (std::size_t b = 0; b < blocks; ++b) {
    const double* block = boxes + b * blockDoubles;
    for (int j = 0; j < 4; ++j) {
      const Bounds3 box{Point3(block[j], block[4 + j], block[8 + j]), Point3(block[12 + j], block[16 + j], block[20 + j])};
      if (test.meets(box, 0.0, infinity)) met |= std::uint64_t(1) << (4 * b + std::size_t(j));
    }
  }
  return met;
}

// The same, four runs to an AVX register: RayBoxTest::clip's operations in its order on the
// same doubles (no fused multiply-add: none is asked for, and the project is compiled with
// -ffp-contract=off), AVX's max and min returning their second operand when either is NaN as
// the scalar's "a NaN t keeps the bound" does, and its ordered <= what the scalar <= gives:
// the same bits.
__attribute__((target("avx"))) std::uint64_t boxesMetFourAtATime(const RayBoxTest& test, const double* boxes,
                                                                  std::size_t blocks) {
  __m256d origin[3], reciprocal[3];
  int nearOffset[3], farOffset[3];  // where a block's near and far planes of each axis are
  for (int a = 0; a < 3; ++a) {
    origin[a] = _mm256_set1_pd(test.origin()[a]);
    reciprocal[a] = _mm256_set1_pd(test.reciprocal()[a]);
    nearOffset[a] = 4 * (test.negative(a) ? 3 + a : a);
    farOffset[a] = 4 * (test.negative(a) ? a : 3 + a);
  }
  const __m256d shrink = _mm256_set1_pd(RayBoxTest::shrink);
  const __m256d grow = _mm256_set1_pd(RayBoxTest::grow);
  std::uint64_t met = 0;
  for (std::size_t b = 0; b < blocks; ++b) {
    const double* block = boxes + b * blockDoubles;
    __m256d lo = _mm256_setzero_pd();
    __m256d hi = _mm256_set1_pd(infinity);
    for (int a = 0; a < 3; ++a) {
      const __m256d nearPlane = _mm256_loadu_pd(block + nearOffset[a]);
      const __m256d farPlane = _mm256_loadu_pd(block + farOffset[a]);
      const __m256d t0 = _mm256_mul_pd(_mm256_mul_pd(_mm256_sub_pd(nearPlane, origin[a]), reciprocal[a]), shrink);
      const __m256d t1 = _mm256_mul_pd(_mm256_mul_pd(_mm256_sub_pd(farPlane, origin[a]), reciprocal[a]), grow);
      lo = _mm256_max_pd(t0, lo);  // t0 > lo ? t0 : lo
      hi = _mm256_min_pd(t1, hi);  // t1 < hi ? t1 : hi
    }
    met |= std::uint64_t(_mm256_movemask_pd(_mm256_cmp_pd(lo, hi, _CMP_LE_OQ))) << (4 * b);
  }
  return met;
}

// The lanes of a packet that meet one run, with their limits: at most maxLanes to a call.
struct LaneBatch {
  unsigned lanes[PrimitivePacketTest::maxLanes];
  double limit[PrimitivePacketTest::maxLanes];
  unsigned count = 0;
};

}  // namespace

TriangleRunList::TriangleRunList(const TriangleArrays& triangles, std::vector<std::uint32_t> starts)
    : starts_(std::move(starts)), fourWide_(processorHasAvx()) {
  if (triangles.triangleCount == 0 || starts_.size() < 2) return;
  runCount_ = starts_.size() - 1;
  // The runs' exact boxes (float corners, exact in double), and the box of them all.
  std::vector<Bounds3> runBoxes(runCount_);
  Bounds3 all;
  for (std::size_t run = 0; run < runCount_; ++run) {
    for (std::uint32_t t = starts_[run]; t < starts_[run + 1]; ++t) {
      const std::uint32_t* corners = triangles.corners(t);
      for (int c = 0; c < 3; ++c) {
        const float* p = triangles.positions + 3 * std::size_t(corners[c]);
        runBoxes[run].include(Point3(p[0], p[1], p[2]));
      }
    }
    all.include(runBoxes[run]);
  }
  extent_ = std::max(maxNorm(all.lower), maxNorm(all.upper));
  margin_ = EmbreeBvh::marginScale * (extent_ + glm::length(all.upper - all.lower));
  // Widened by the margin (each end's rounding a few 2^-53 of S: nothing beside the 3/8 of the
  // margin the argument leaves spare, the file comment). The blocks' unused places repeat the
  // last run's box (never reported: runsMet masks them off).
  const std::size_t blocks = (runCount_ + 3) / 4;
  boxes_.assign(blocks * blockDoubles, 0.0);
  for (std::size_t place = 0; place < 4 * blocks; ++place) {
    const Bounds3& box = runBoxes[std::min(place, runCount_ - 1)];
    double* block = boxes_.data() + place / 4 * blockDoubles;
    for (int a = 0; a < 3; ++a) {
      block[4 * a + place % 4] = box.lower[a] - margin_;
      block[4 * (3 + a) + place % 4] = box.upper[a] + margin_;
    }
  }
}

TriangleRunList::RayRuns TriangleRunList::rayRuns(const Ray& ray) const {
  RayRuns runs;
  const double largest = maxNorm(ray.direction);
  if (runCount_ == 0 || !(largest > 0.0)) return runs;  // no direction (or a NaN): nothing to meet
  if (!ownErrorFits(ray, largest, extent_, margin_)) {
    runs.kind = RayRuns::Kind::every;
    return runs;
  }
  runs.kind = RayRuns::Kind::boxes;
  runs.boxTest = RayBoxTest(ray);
  return runs;
}

std::uint64_t TriangleRunList::runsOfMask(std::size_t mask) const {
  const std::size_t count = std::min(runsPerMask, runCount_ - mask * runsPerMask);
  return count == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << count) - 1;
}

std::uint64_t TriangleRunList::runsMet(const RayRuns& ray, std::size_t mask) const {
  if (ray.kind != RayRuns::Kind::boxes) return ray.kind == RayRuns::Kind::every ? runsOfMask(mask) : 0;
  const double* boxes = boxes_.data() + mask * (runsPerMask / 4) * blockDoubles;
  const std::size_t blocks = (std::min(runsPerMask, runCount_ - mask * runsPerMask) + 3) / 4;
  const std::uint64_t met = fourWide_ ? boxesMetFourAtATime(ray.boxTest, boxes, blocks)
                                      : boxesMetOneByOne(ray.boxTest, boxes, blocks);
  return met & runsOfMask(mask);
}

std::uint64_t TriangleRunList::runsMetOneByOne(const RayBoxTest& ray, std::size_t mask) const {
  const double* boxes = boxes_.data() + mask * (runsPerMask / 4) * blockDoubles;
  const std::size_t blocks = (std::min(runsPerMask, runCount_ - mask * runsPerMask) + 3) / 4;
  return boxesMetOneByOne(ray, boxes, blocks) & runsOfMask(mask);
}

TriangleRunList::Nearest TriangleRunList::nearest(const Ray& ray, double tMin, double tMax,
                                                  const ExactTriangleTest& exact) const {
  Nearest best;
  if (!(tMin < tMax)) return best;
  const RayRuns runs = rayRuns(ray);
  if (runs.kind == RayRuns::Kind::none) return best;
  double limit = tMax;
  for (std::size_t mask = 0; mask < maskCount(); ++mask) {
    for (std::uint64_t left = runsMet(runs, mask); left != 0; left &= left - 1) {
      const std::size_t run = mask * runsPerMask + std::size_t(std::countr_zero(left));
      double t;
      std::uint32_t triangle;
      // A hit at `limit` itself in a later run has a higher index: it would lose the tie.
      if (exact.nearest(starts_[run], starts_[run + 1], tMin, limit, t, triangle)) {
        best = Nearest{true, triangle, t};
        limit = t;
      }
    }
  }
  return best;
}

bool TriangleRunList::any(const Ray& ray, double tMin, double tMax, const ExactTriangleTest& exact) const {
  if (!(tMin < tMax)) return false;
  const RayRuns runs = rayRuns(ray);
  if (runs.kind == RayRuns::Kind::none) return false;
  for (std::size_t mask = 0; mask < maskCount(); ++mask) {
    for (std::uint64_t left = runsMet(runs, mask); left != 0; left &= left - 1) {
      const std::size_t run = mask * runsPerMask + std::size_t(std::countr_zero(left));
      if (exact.any(starts_[run], starts_[run + 1], tMin, tMax)) return true;
    }
  }
  return false;
}

// The lanes of `lanes` whose bit `run` of met[] is set, with limit[] of each, in batches of
// at most PrimitivePacketTest::maxLanes, each handed to `test(batch)`.
template <class Test>
void forLanesMeetingRun(std::uint32_t lanes, const std::uint64_t* met, std::uint64_t bit, const double* limit,
                        Test&& test) {
  std::uint32_t left = lanes;
  while (left != 0) {
    LaneBatch batch;
    for (; left != 0 && batch.count < PrimitivePacketTest::maxLanes; left &= left - 1) {
      const unsigned i = unsigned(std::countr_zero(left));
      if ((met[i] & bit) == 0) continue;
      batch.lanes[batch.count] = i;
      batch.limit[batch.count++] = limit[i];
    }
    if (batch.count != 0) test(batch);
  }
}

std::uint32_t TriangleRunList::nearestPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                             std::uint32_t lanes, const ExactTrianglePacketTest& exact,
                                             std::span<Nearest> out) const {
  UnsetLanes<RayRuns, 32> runs;  // the lanes asked only
  double limit[32];
  // the lanes with something to meet
  std::uint32_t asked = lanesWithRuns(tMin, tMax, lanes, limit, [&](std::size_t i) {
    runs[i] = rayRuns(rays[i]);
    return runs[i].kind != RayRuns::Kind::none;
  });
  std::uint32_t found = 0;
  for (std::size_t mask = 0; mask < maskCount() && asked != 0; ++mask) {
    std::uint64_t met[32];
    std::uint64_t anyMet = 0;
    for (std::uint32_t left = asked; left != 0; left &= left - 1) {
      const int i = std::countr_zero(left);
      met[i] = runsMet(runs[std::size_t(i)], mask);
      anyMet |= met[i];
    }
    for (std::uint64_t left = anyMet; left != 0; left &= left - 1) {
      const int bitIndex = std::countr_zero(left);
      const std::size_t run = mask * runsPerMask + std::size_t(bitIndex);
      forLanesMeetingRun(asked, met, std::uint64_t(1) << bitIndex, limit, [&](const LaneBatch& batch) {
        double t[PrimitivePacketTest::maxLanes];
        std::uint32_t triangle[PrimitivePacketTest::maxLanes];
        // Each lane's limit its best t so far: a hit at it in a later run would lose the tie.
        const std::uint32_t hits = exact.nearest(starts_[run], starts_[run + 1], batch.lanes, batch.count, tMin,
                                                 batch.limit, t, triangle);
        for (std::uint32_t h = hits; h != 0; h &= h - 1) {
          const int k = std::countr_zero(h);
          const unsigned i = batch.lanes[k];
          out[i] = Nearest{true, triangle[k], t[k]};
          limit[i] = t[k];
          found |= 1u << i;
        }
      });
    }
  }
  return found;
}

std::uint32_t TriangleRunList::anyPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                                         std::uint32_t lanes, const ExactTrianglePacketTest& exact) const {
  UnsetLanes<RayRuns, 32> runs;  // the lanes asked only
  double limit[32];
  // the lanes with something to meet, not yet known to be blocked
  std::uint32_t open = lanesWithRuns(tMin, tMax, lanes, limit, [&](std::size_t i) {
    runs[i] = rayRuns(rays[i]);
    return runs[i].kind != RayRuns::Kind::none;
  });
  std::uint32_t blocked = 0;
  for (std::size_t mask = 0; mask < maskCount() && open != 0; ++mask) {
    std::uint64_t met[32];
    std::uint64_t anyMet = 0;
    for (std::uint32_t left = open; left != 0; left &= left - 1) {
      const int i = std::countr_zero(left);
      met[i] = runsMet(runs[std::size_t(i)], mask);
      anyMet |= met[i];
    }
    for (std::uint64_t left = anyMet; left != 0 && open != 0; left &= left - 1) {
      const int bitIndex = std::countr_zero(left);
      const std::size_t run = mask * runsPerMask + std::size_t(bitIndex);
      forLanesMeetingRun(open, met, std::uint64_t(1) << bitIndex, limit, [&](const LaneBatch& batch) {
        const std::uint32_t hits = exact.any(starts_[run], starts_[run + 1], batch.lanes, batch.count, tMin, batch.limit);
        for (std::uint32_t h = hits; h != 0; h &= h - 1) {
          const unsigned i = batch.lanes[std::countr_zero(h)];
          blocked |= 1u << i;
          open &= ~(1u << i);
        }
      });
    }
  }
  return blocked;
}

}  // namespace hillray
