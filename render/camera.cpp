#include "render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <emmintrin.h>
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
  through<true>(screenXs, screenYs, n, rays);
}

void PerspectiveCamera::directionsThrough(const double* screenXs, const double* screenYs, std::size_t n,
                                          Ray* rays) const {
  through<false>(screenXs, screenYs, n, rays);
}

template <bool WholeRays>
void PerspectiveCamera::through(const double* screenXs, const double* screenYs, std::size_t n, Ray* rays) const {
  for (std::size_t i = 0; i < n; i += 2) {
    // Lanes i and i + 1 (i twice for an odd last one). The unnormalised direction as
    // directionThrough's glm sum, (direction + x right) + y up, coordinate by coordinate.
    const std::size_t j = i + 1 < n ? i + 1 : i;
    const __m128d x = _mm_set_pd(screenXs[j], screenXs[i]);
    const __m128d y = _mm_set_pd(screenYs[j], screenYs[i]);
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
    const __m128d dx = _mm_mul_pd(vx, inverseLength), dy = _mm_mul_pd(vy, inverseLength),
                  dz = _mm_mul_pd(vz, inverseLength);
    const __m128d zero = _mm_setzero_pd();
    const auto store = [&](Ray& ray, __m128d directionXy, __m128d directionZ) {
      _mm_storeu_pd(&ray.direction.x, directionXy);
      _mm_store_sd(&ray.direction.z, directionZ);
      if constexpr (!WholeRays) return;
      ray.origin = eye_;
      _mm_storeu_pd(&ray.originError.x, zero);
      _mm_store_sd(&ray.originError.z, zero);
      _mm_storeu_pd(&ray.directionError.x, zero);
      _mm_store_sd(&ray.directionError.z, zero);
    };
    store(rays[i], _mm_unpacklo_pd(dx, dy), dz);
    if (j != i) store(rays[j], _mm_unpackhi_pd(dx, dy), _mm_unpackhi_pd(dz, dz));
  }
}

}  // namespace hillray
