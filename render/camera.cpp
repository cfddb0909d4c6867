#include "render/camera.hpp"

#include "render/antialiasing/antialiaser.hpp"
#include "render/cpu_features.hpp"
#include "render/lane_vectors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <immintrin.h>  // AVX, in directionsFourAtATime only (chosen at run time)
#include <stdexcept>

namespace hillray {

double horizontalFieldOfView(double verticalDegrees, int width, int height) {
  const double halfVertical = verticalDegrees * (M_PI / 180.0) / 2.0;
  const double aspect = static_cast<double>(width) / height;
  return 2.0 * std::atan(std::tan(halfVertical) * aspect) * (180.0 / M_PI);
}

PerspectiveCamera::PerspectiveCamera(const CameraSpec& spec, int width, int height)
    : eye_(spec.eye), width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("image size must be positive");
  const Vec3 towardsLook = spec.look - spec.eye;
  if (glm::dot(towardsLook, towardsLook) == 0.0) {
    throw std::invalid_argument("camera eye and look are the same point");
  }
  const Vec3 sky = spec.up;
  const Vec3 d = glm::normalize(towardsLook);
  const Vec3 skyCrossD = glm::cross(sky, d);
  if (glm::dot(skyCrossD, skyCrossD) == 0.0) {
    throw std::invalid_argument("camera up is parallel to the direction of view");
  }
  if (!(spec.viewAngleDegrees > 0.0 && spec.viewAngleDegrees < 180.0)) {
    throw std::invalid_argument("camera viewAngle must lie strictly between 0 and 180 degrees");
  }
  // POV-Ray: Right = normalize(sky x d) scaled by -|right| (the written right is -x*W/H, so
  // the handedness test is negative), Up = d x normalize(Right) scaled by |up| = 1, and
  // Direction = d scaled to |right| / tan(angle/2) / 2 with angle the horizontal view.
  const double rightLength = static_cast<double>(width) / height;
  const Vec3 r = glm::normalize(skyCrossD);
  right_ = -rightLength * r;
  up_ = glm::cross(d, r);
  const double horizontal = horizontalFieldOfView(spec.viewAngleDegrees, width, height);
  direction_ = d * (rightLength / std::tan(horizontal * (M_PI / 180.0) / 2.0) / 2.0);
}

PerspectiveCamera::DirectionRanges PerspectiveCamera::directionRangesThrough(double xLow, double xHigh,
                                                                           double yLow, double yHigh) const {
  // The unnormalised direction's coordinates, (direction + x right) + y up as
  // directionThrough's glm sum: monotone in x and in y, so extreme at the corners.
  Vec3 sumLow(infinity), sumHigh(-infinity);
  bool nan = false;
  for (const double x : {xLow, xHigh}) {
    for (const double y : {yLow, yHigh}) {
      const Vec3 v = (direction_ + x * right_) + y * up_;
      for (int a = 0; a < 3; ++a) {
        nan = nan || std::isnan(v[a]);
        sumLow[a] = std::min(sumLow[a], v[a]);
        sumHigh[a] = std::max(sumHigh[a], v[a]);
      }
    }
  }
  // glm::normalize: v * (1 / sqrt(dot(v, v))), dot as (x x + y y) + z z, monotone in each
  // coordinate's magnitude.
  Vec3 least, most;
  for (int a = 0; a < 3; ++a) {
    const double l = std::abs(sumLow[a]), h = std::abs(sumHigh[a]);
    least[a] = sumLow[a] <= 0.0 && sumHigh[a] >= 0.0 ? 0.0 : std::min(l, h);
    most[a] = std::max(l, h);
  }
  const auto lengthSquared = [](const Vec3& v) { return (v.x * v.x + v.y * v.y) + v.z * v.z; };
  const double inverseLow = 1.0 / std::sqrt(lengthSquared(most));
  const double inverseHigh = 1.0 / std::sqrt(lengthSquared(least));
  DirectionRanges ranges;
  for (int a = 0; a < 3; ++a) {
    const double corners[4] = {sumLow[a] * inverseLow, sumLow[a] * inverseHigh, sumHigh[a] * inverseLow,
                               sumHigh[a] * inverseHigh};
    double low = corners[0], high = corners[0];
    for (const double c : corners) {
      nan = nan || std::isnan(c);
      low = std::min(low, c);
      high = std::max(high, c);
    }
    ranges.low[a] = nan ? std::numeric_limits<double>::quiet_NaN() : low;
    ranges.high[a] = nan ? std::numeric_limits<double>::quiet_NaN() : high;
  }
  return ranges;
}

void PerspectiveCamera::raysThrough(const double* screenXs, const double* screenYs, std::size_t n,
                                    Ray* rays) const {
  const __m128d zero = _mm_setzero_pd();
  const auto store = [&](Ray& ray, __m128d directionXy, __m128d directionZ) {
    _mm_storeu_pd(&ray.direction.x, directionXy);
    _mm_store_sd(&ray.direction.z, directionZ);
    ray.origin = eye_;
    _mm_storeu_pd(&ray.originError.x, zero);
    _mm_store_sd(&ray.originError.z, zero);
    _mm_storeu_pd(&ray.directionError.x, zero);
    _mm_store_sd(&ray.directionError.z, zero);
  };
  through(screenXs, screenYs, n, n, [&](std::size_t i, std::size_t j, __m128d dx, __m128d dy, __m128d dz) {
    store(rays[i], _mm_unpacklo_pd(dx, dy), dz);
    if (j != i) store(rays[j], _mm_unpackhi_pd(dx, dy), _mm_unpackhi_pd(dz, dz));
  });
}

namespace {

// (d + x r) + y u for four lanes of x and y: directionThrough's glm sum, one coordinate.
// (A lambda in an AVX function is not compiled for AVX.)
__attribute__((target("avx"), always_inline)) inline __m256d alongFour(__m256d x, __m256d y, double d, double r,
                                                                       double u) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_set1_pd(d), _mm256_mul_pd(x, _mm256_set1_pd(r))),
                       _mm256_mul_pd(y, _mm256_set1_pd(u)));
}

// Lanes i .. i + 3 of `directions`: direction + x right + y up for the four offsets, each made
// unit by glm's normalize's operations (the squared length's sum in its order, one over its
// square root, then each coordinate times that).
__attribute__((target("avx"), always_inline)) inline void storeUnitDirectionsFour(__m256d x, __m256d y, const Vec3& d,
                                                                                 const Vec3& r, const Vec3& u,
                                                                                 LaneVectors& directions,
                                                                                 std::size_t i) {
  const __m256d vx = alongFour(x, y, d.x, r.x, u.x);
  const __m256d vy = alongFour(x, y, d.y, r.y, u.y);
  const __m256d vz = alongFour(x, y, d.z, r.z, u.z);
  const __m256d lengthSquared =
      _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(vx, vx), _mm256_mul_pd(vy, vy)), _mm256_mul_pd(vz, vz));
  const __m256d inverseLength = _mm256_div_pd(_mm256_set1_pd(1.0), _mm256_sqrt_pd(lengthSquared));
  _mm256_store_pd(directions.x + i, _mm256_mul_pd(vx, inverseLength));
  _mm256_store_pd(directions.y + i, _mm256_mul_pd(vy, inverseLength));
  _mm256_store_pd(directions.z + i, _mm256_mul_pd(vz, inverseLength));
}

}  // namespace

// directionsThrough four lanes to an AVX register: directionThrough's glm operations in glm's
// order on each lane (IEEE operations, so the same bits as two lanes or one at a time; the
// target attribute enables AVX for this function alone, not FMA, so nothing is contracted),
// each row's four lanes stored whole. The scene's packet test reads the rows right after as
// 32-byte loads (RayPacketBoxTest's lanes), which two 16-byte stores would stall: a load that
// straddles stores still in flight waits for them.
__attribute__((target("avx"))) void PerspectiveCamera::directionsFourAtATime(const double* screenXs,
                                                                           const double* screenYs, std::size_t n,
                                                                           LaneVectors& directions) const {
  const std::size_t lanes = std::size_t(filledLanes(int(n)));
  for (std::size_t i = 0; i < lanes; i += 4) {
    // Lanes i .. i + 3, those from n on given offset 0.
    const auto at = [&](const double* offsets, std::size_t k) { return offsets[i + k < n ? i + k : 0]; };
    const __m256d x = _mm256_set_pd(at(screenXs, 3), at(screenXs, 2), at(screenXs, 1), at(screenXs, 0));
    const __m256d y = _mm256_set_pd(at(screenYs, 3), at(screenYs, 2), at(screenYs, 1), at(screenYs, 0));
    storeUnitDirectionsFour(x, y, direction_, right_, up_, directions, i);
  }
}

// directionsFourAtATime from image positions: each lane's screen offsets as screenX and
// screenY make them (x / width - 0.5, 0.5 - y / height), then the same operations.
__attribute__((target("avx"))) void PerspectiveCamera::positionsFourAtATime(const SamplePosition* positions,
                                                                          std::size_t n,
                                                                          LaneVectors& directions) const {
  const std::size_t lanes = std::size_t(filledLanes(int(n)));
  const __m256d half = _mm256_set1_pd(0.5);
  const __m256d width = _mm256_set1_pd(width_), height = _mm256_set1_pd(height_);
  for (std::size_t i = 0; i < lanes; i += 4) {
    // Lanes i .. i + 3, those from n on given position 0.
    const auto at = [&](std::size_t k) -> const SamplePosition& { return positions[i + k < n ? i + k : 0]; };
    const __m256d x =
        _mm256_sub_pd(_mm256_div_pd(_mm256_set_pd(at(3).x, at(2).x, at(1).x, at(0).x), width), half);
    const __m256d y =
        _mm256_sub_pd(half, _mm256_div_pd(_mm256_set_pd(at(3).y, at(2).y, at(1).y, at(0).y), height));
    storeUnitDirectionsFour(x, y, direction_, right_, up_, directions, i);
  }
}

void PerspectiveCamera::directionsThroughPositions(const SamplePosition* positions, std::size_t n,
                                                   LaneVectors& directions, bool fourWide) const {
  if (fourWide) {
    positionsFourAtATime(positions, n, directions);
    return;
  }
  double screenXs[LaneVectors::capacity], screenYs[LaneVectors::capacity];
  for (std::size_t i = 0; i < n; ++i) {
    screenXs[i] = screenX(positions[i].x);
    screenYs[i] = screenY(positions[i].y);
  }
  directionsTwoAtATime(screenXs, screenYs, n, directions);
}

void PerspectiveCamera::directionsThrough(const double* screenXs, const double* screenYs, std::size_t n,
                                          LaneVectors& directions) const {
  if (processorHasAvx()) {
    directionsFourAtATime(screenXs, screenYs, n, directions);
    return;
  }
  directionsTwoAtATime(screenXs, screenYs, n, directions);
}

void PerspectiveCamera::directionsTwoAtATime(const double* screenXs, const double* screenYs, std::size_t n,
                                             LaneVectors& directions) const {
  // Lanes i and i + 1 as one pair per row (those from n on through offset 0).
  through(screenXs, screenYs, n, std::size_t(filledLanes(int(n))),
          [&](std::size_t i, std::size_t, __m128d dx, __m128d dy, __m128d dz) {
            _mm_store_pd(directions.x + i, dx);
            _mm_store_pd(directions.y + i, dy);
            _mm_store_pd(directions.z + i, dz);
          });
}

template <typename Store>
void PerspectiveCamera::through(const double* screenXs, const double* screenYs, std::size_t n, std::size_t lanes,
                                Store&& store) const {
  for (std::size_t i = 0; i < lanes; i += 2) {
    // Lanes i and j = i + 1 (i twice for an odd last one; offset 0 for lanes from n on). The
    // unnormalised direction as directionThrough's glm sum, (direction + x right) + y up,
    // coordinate by coordinate.
    const std::size_t j = i + 1 < lanes ? i + 1 : i;
    const std::size_t from = i < n ? i : 0, fromJ = j < n ? j : 0;
    const __m128d x = _mm_set_pd(screenXs[fromJ], screenXs[from]);
    const __m128d y = _mm_set_pd(screenYs[fromJ], screenYs[from]);
    const auto along = [&](double d, double r, double u) {
      return _mm_add_pd(_mm_add_pd(_mm_set1_pd(d), _mm_mul_pd(x, _mm_set1_pd(r))), _mm_mul_pd(y, _mm_set1_pd(u)));
    };
    const __m128d vx = along(direction_.x, right_.x, up_.x);
    const __m128d vy = along(direction_.y, right_.y, up_.y);
    const __m128d vz = along(direction_.z, right_.z, up_.z);
    // glm::normalize: v * (1 / sqrt(dot(v, v))), dot as (x x + y y) + z z.
    const __m128d lengthSquared =
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(vx, vx), _mm_mul_pd(vy, vy)), _mm_mul_pd(vz, vz));
    const __m128d inverseLength = _mm_div_pd(_mm_set1_pd(1.0), _mm_sqrt_pd(lengthSquared));
    store(i, j, _mm_mul_pd(vx, inverseLength), _mm_mul_pd(vy, inverseLength), _mm_mul_pd(vz, inverseLength));
  }
}

}  // namespace hillray
