#include "render/transform.hpp"

#include "render/lane_vectors.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <emmintrin.h>  // SSE2: part of every x86-64
#include <immintrin.h>  // AVX, in applyInverseToLanesFourAtATime only (chosen at run time)

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <new>
#include <utility>

namespace hillray {
namespace {

// sin and cos of an angle in degrees, exact at multiples of 90 degrees (rotate 90 0 0 1 must
// map x to y exactly, not to (6e-17, 1, 0)), otherwise from the angle reduced to [0, 360).
std::pair<double, double> sinCosDegrees(double degrees) {
  const double reduced = std::fmod(degrees, 360.0) + (degrees < 0.0 ? 360.0 : 0.0);
  if (reduced == 0.0 || reduced == 360.0) return {0.0, 1.0};
  if (reduced == 90.0) return {1.0, 0.0};
  if (reduced == 180.0) return {0.0, -1.0};
  if (reduced == 270.0) return {-1.0, 0.0};
  const double radians = reduced * (M_PI / 180.0);
  return {std::sin(radians), std::cos(radians)};
}

}  // namespace

namespace {

// glm::abs of both lanes, bit for bit: x >= 0 ? x : -x (so -0 stays -0 and a NaN's sign flips,
// where std::abs would clear the sign bit), without a branch.
__m128d glmAbs(__m128d x) {
  const __m128d nonNegative = _mm_cmpge_pd(x, _mm_setzero_pd());
  const __m128d negated = _mm_xor_pd(x, _mm_set1_pd(-0.0));
  return _mm_or_pd(_mm_and_pd(nonNegative, x), _mm_andnot_pd(nonNegative, negated));
}

__m128d load(const double (&pair)[2]) { return _mm_load_pd(pair); }

// ((a0 b0 + a1 b1) + a2 b2) per lane: glm::dot's order.
__m128d dot3(const double (&a)[3][2], __m128d b0, __m128d b1, __m128d b2) {
  return _mm_add_pd(_mm_add_pd(_mm_mul_pd(load(a[0]), b0), _mm_mul_pd(load(a[1]), b1)),
                    _mm_mul_pd(load(a[2]), b2));
}

}  // namespace

void Transform::prepareRayInverse() {
  RayInverse& r = rayInverse_;
  for (int column = 0; column < 3; ++column) {
    for (int lane = 0; lane < 2; ++lane) {
      r.xy[column][lane] = inverse_[column][lane];
      r.z[column][lane] = inverse_[column][2];
      r.absXy[column][lane] = std::abs(inverse_[column][lane]);
      r.absZ[column][lane] = std::abs(inverse_[column][2]);
    }
  }
  const Vec3 translation(inverse_[3]);
  for (int lane = 0; lane < 2; ++lane) {
    r.translationXy[lane] = translation[lane];
    r.translationXyZero[lane] = translation[lane] * 0.0;
    r.absTranslationXy[lane] = std::abs(translation[lane]);
  }
  r.translationZ[0] = translation.z;
  r.translationZ[1] = translation.z * 0.0;
  r.absTranslationZ[0] = std::abs(translation.z);
  r.absTranslationZ[1] = -0.0;
}

// What `inverse_ * dvec4(origin, 1)`, `inverse_ * dvec4(direction, 0)` and the bounds
// gamma(4) (dot(|row|, glm::abs(origin)) + |translation|) and gamma(4) dot(|row|,
// glm::abs(direction)) (plus (1 + gamma(4)) dot(|row|, error in), for a ray carrying error)
// compute, each operation the same, two lanes at a time: rows x and y of one vector, or row z of
// the origin and of the direction. glm's product is (m0 v0 + m1 v1) + (m2 v2 + m3 v3); its w
// row, which a ray drops, is not computed.
Ray Transform::applyInverseToRay(const Ray& ray) const {
  const RayInverse& m = rayInverse_;
  const __m128d o0 = _mm_set1_pd(ray.origin.x), o1 = _mm_set1_pd(ray.origin.y), o2 = _mm_set1_pd(ray.origin.z);
  const __m128d d0 = _mm_set1_pd(ray.direction.x), d1 = _mm_set1_pd(ray.direction.y),
                d2 = _mm_set1_pd(ray.direction.z);
  // (origin, direction) per coordinate, for row z.
  const __m128d od0 = _mm_unpacklo_pd(o0, d0), od1 = _mm_unpacklo_pd(o1, d1), od2 = _mm_unpacklo_pd(o2, d2);
  const auto product = [](const double (&column)[3][2], __m128d v0, __m128d v1, __m128d v2,
                          __m128d translationTerm) {
    return _mm_add_pd(_mm_add_pd(_mm_mul_pd(load(column[0]), v0), _mm_mul_pd(load(column[1]), v1)),
                      _mm_add_pd(_mm_mul_pd(load(column[2]), v2), translationTerm));
  };
  const __m128d originXy = product(m.xy, o0, o1, o2, load(m.translationXy));
  const __m128d directionXy = product(m.xy, d0, d1, d2, load(m.translationXyZero));
  const __m128d zs = product(m.z, od0, od1, od2, load(m.translationZ));

  const __m128d g = _mm_set1_pd(gamma(4));
  const __m128d ao0 = glmAbs(o0), ao1 = glmAbs(o1), ao2 = glmAbs(o2);
  const __m128d ad0 = glmAbs(d0), ad1 = glmAbs(d1), ad2 = glmAbs(d2);
  __m128d originErrorXy = _mm_mul_pd(g, _mm_add_pd(dot3(m.absXy, ao0, ao1, ao2), load(m.absTranslationXy)));
  __m128d directionErrorXy = _mm_mul_pd(g, dot3(m.absXy, ad0, ad1, ad2));
  __m128d errorZs = _mm_mul_pd(g, _mm_add_pd(dot3(m.absZ, _mm_unpacklo_pd(ao0, ad0), _mm_unpacklo_pd(ao1, ad1),
                                                  _mm_unpacklo_pd(ao2, ad2)),
                                             load(m.absTranslationZ)));
  const bool exactRay = ray.originError == Vec3(0.0) && ray.directionError == Vec3(0.0);
  if (!exactRay) {
    const __m128d k = _mm_set1_pd(1.0 + gamma(4));
    const __m128d e0 = _mm_set1_pd(ray.originError.x), e1 = _mm_set1_pd(ray.originError.y),
                  e2 = _mm_set1_pd(ray.originError.z);
    const __m128d f0 = _mm_set1_pd(ray.directionError.x), f1 = _mm_set1_pd(ray.directionError.y),
                  f2 = _mm_set1_pd(ray.directionError.z);
    originErrorXy = _mm_add_pd(originErrorXy, _mm_mul_pd(k, dot3(m.absXy, e0, e1, e2)));
    directionErrorXy = _mm_add_pd(directionErrorXy, _mm_mul_pd(k, dot3(m.absXy, f0, f1, f2)));
    errorZs = _mm_add_pd(errorZs, _mm_mul_pd(k, dot3(m.absZ, _mm_unpacklo_pd(e0, f0), _mm_unpacklo_pd(e1, f1),
                                                      _mm_unpacklo_pd(e2, f2))));
  }
  Ray result;
  _mm_storeu_pd(&result.origin.x, originXy);
  _mm_store_sd(&result.origin.z, zs);
  _mm_storeu_pd(&result.direction.x, directionXy);
  _mm_storeh_pd(&result.direction.z, zs);
  _mm_storeu_pd(&result.originError.x, originErrorXy);
  _mm_store_sd(&result.originError.z, errorZs);
  _mm_storeu_pd(&result.directionError.x, directionErrorXy);
  _mm_storeh_pd(&result.directionError.z, errorZs);
  return result;
}

// Two lanes at a time, without a branch on the values (their signs are the rays', which no
// branch predictor foresees), and only the lanes applyInverseToLanesFourAtATime reads (the
// count rounded up to four): the directions by coordinate; whether every origin has ray 0's
// bits and every error coordinate is a zero (of either sign), as the bits' OR over the rays; the
// origins by coordinate only where they are not shared.
WorldRayLanes::WorldRayLanes(const Ray* rays, int count) : rays_(rays), count_(count) {
  const int filled = (count + 3) & ~3;
  const Ray& first = rays[0];
  const __m128i firstXy = _mm_loadu_si128(reinterpret_cast<const __m128i*>(&first.origin.x));
  const __m128i firstZ = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(&first.origin.z));
  __m128i originDiffers = _mm_setzero_si128(), errorBits = _mm_setzero_si128();
  for (int i = 0; i < count; ++i) {
    const Ray& ray = rays[i];
    const auto* origin = reinterpret_cast<const __m128i*>(&ray.origin.x);
    originDiffers = _mm_or_si128(originDiffers, _mm_xor_si128(_mm_loadu_si128(origin), firstXy));
    originDiffers = _mm_or_si128(
        originDiffers, _mm_xor_si128(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(&ray.origin.z)), firstZ));
    const auto* errors = reinterpret_cast<const __m128i*>(&ray.originError.x);  // six doubles
    errorBits = _mm_or_si128(errorBits, _mm_or_si128(_mm_loadu_si128(errors),
                                                     _mm_or_si128(_mm_loadu_si128(errors + 1), _mm_loadu_si128(errors + 2))));
  }
  const __m128i magnitudes = _mm_set1_epi64x(0x7fffffffffffffff);
  const auto allZero = [](__m128i v) { return _mm_movemask_epi8(_mm_cmpeq_epi8(v, _mm_setzero_si128())) == 0xffff; };
  sharedOrigin_ = allZero(originDiffers);
  exact_ = allZero(_mm_and_si128(errorBits, magnitudes));
  layDirections();
  if (sharedOrigin_) return;
  for (int i = 0; i < filled; i += 2) {
    const Ray& a = rays[i < count ? i : 0];
    const Ray& b = rays[i + 1 < count ? i + 1 : 0];
    for (int c = 0; c < 3; ++c) {
      const __m128d o = _mm_set_pd(b.origin[c], a.origin[c]);
      _mm_store_pd(&origin_[c][i], o);
      _mm_store_pd(&absOrigin_[c][i], glmAbs(o));
    }
  }
}

WorldRayLanes::WorldRayLanes(const Point3& origin, const LaneVectors& directions, int count)
    : rays_(nullptr), count_(count), exact_(true), sharedOrigin_(true), cameraOrigin_(origin) {
  layDirections(directions);
}

WorldRayLanes::WorldRayLanes(const LaneVectors& origins, const LaneVectors& directions, int count)
    : rays_(nullptr), count_(count), exact_(true), sharedOrigin_(false) {
  const double* const from[3] = {origins.x, origins.y, origins.z};
  for (int c = 0; c < 3; ++c) {
    for (int i = 0; i < filledLanes(count); i += 2) {
      const __m128d o = _mm_load_pd(from[c] + i);
      _mm_store_pd(&origin_[c][i], o);
      _mm_store_pd(&absOrigin_[c][i], glmAbs(o));
    }
  }
  layDirections(directions);
}

Ray WorldRayLanes::ray(int i) const {
  if (rays_ != nullptr) return rays_[i];
  const Vec3 direction(direction_[0][i], direction_[1][i], direction_[2][i]);
  if (sharedOrigin_) return Ray{cameraOrigin_, direction};
  return Ray{Point3(origin_[0][i], origin_[1][i], origin_[2][i]), direction};
}

void WorldRayLanes::layDirections(const LaneVectors& directions) {
  const double* const along[3] = {directions.x, directions.y, directions.z};
  for (int c = 0; c < 3; ++c) {
    for (int i = 0; i < filledLanes(count_); i += 2) {
      const __m128d d = _mm_load_pd(along[c] + i);
      _mm_store_pd(&direction_[c][i], d);
      _mm_store_pd(&absDirection_[c][i], glmAbs(d));
    }
  }
}

void WorldRayLanes::layDirections() {
  const int filled = (count_ + 3) & ~3;
  for (int i = 0; i < filled; i += 2) {
    const Ray& a = rays_[i < count_ ? i : 0];
    const Ray& b = rays_[i + 1 < count_ ? i + 1 : 0];
    for (int c = 0; c < 3; ++c) {
      const __m128d d = _mm_set_pd(b.direction[c], a.direction[c]);
      _mm_store_pd(&direction_[c][i], d);
      _mm_store_pd(&absDirection_[c][i], glmAbs(d));
    }
  }
}

void Transform::applyInverseToLanes(const WorldRayLanes& lanes, std::uint32_t which, Ray* out) const {
  if (lanes.exact() && fourWide()) {
    applyInverseToLanesFourAtATime(lanes, which, nullptr, out);
    return;
  }
  applyInverseToLanesOneAtATime(lanes, which, out);
}

Transform::OriginImage Transform::imageOfExactOrigin(const Point3& origin) const {
  // Any direction: the origin's coordinates and bounds are worked out from the origin alone.
  const Ray image = applyInverseToRay(Ray{origin, Vec3(0.0, 0.0, 1.0), Vec3(0.0), Vec3(0.0)});
  return OriginImage{image.origin, image.originError};
}

void Transform::applyInverseToLanes(const WorldRayLanes& lanes, std::uint32_t which,
                                    const OriginImage& sharedOrigin, Ray* out) const {
  if (lanes.exact() && fourWide()) {
    applyInverseToLanesFourAtATime(lanes, which, lanes.sharedOrigin() ? &sharedOrigin : nullptr, out);
    return;
  }
  applyInverseToLanesOneAtATime(lanes, which, out);
}

void Transform::applyInverseToLanesOneAtATime(const WorldRayLanes& lanes, std::uint32_t which, Ray* out) const {
  const Ray* const rays = lanes.rays();
  for (std::uint32_t left = which; left != 0; left &= left - 1) {
    const int i = std::countr_zero(left);
    // Made in place (a copy of the returned ray would read it back while its stores were in
    // flight).
    if (rays != nullptr) new (&out[i]) Ray(applyInverseToRay(rays[i]));
    else new (&out[i]) Ray(applyInverseToRay(lanes.ray(i)));
  }
}

// A ray's twelve doubles in order (origin, direction, originError, directionError): each lane's
// ray is stored as three groups of four, one 4x4 transpose of the lanes' coordinates each.
static_assert(sizeof(Ray) == 12 * sizeof(double) && offsetof(Ray, direction) == 3 * sizeof(double) &&
              offsetof(Ray, originError) == 6 * sizeof(double) &&
              offsetof(Ray, directionError) == 9 * sizeof(double));

namespace {

// applyInverseToLanesFourAtATime's pieces, for AVX alone too (and always inlined into it).
#define HILLRAY_AVX __attribute__((target("avx"), always_inline)) inline

// (a0 v0 + a1 v1) + (a2 v2 + t): glm's product.
HILLRAY_AVX __m256d product4(const __m256d (&row)[3], __m256d v0, __m256d v1, __m256d v2, __m256d t) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(row[0], v0), _mm256_mul_pd(row[1], v1)),
                       _mm256_add_pd(_mm256_mul_pd(row[2], v2), t));
}

// ((a0 v0 + a1 v1) + a2 v2): glm::dot.
HILLRAY_AVX __m256d dot4(const __m256d (&row)[3], __m256d v0, __m256d v1, __m256d v2) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(row[0], v0), _mm256_mul_pd(row[1], v1)),
                       _mm256_mul_pd(row[2], v2));
}

#undef HILLRAY_AVX

}  // namespace

// applyInverseToRay's arithmetic with the lanes four to a register instead of the rows two to
// one: every lane's each coordinate the same operations in the same order on the same doubles
// (the prepared layout's entries broadcast), so the same bits. For exact rays only (no error
// carried in). The target attribute enables AVX for this function alone, not FMA, so nothing
// is contracted. Called only where fourWide() found AVX.
__attribute__((target("avx"))) void Transform::applyInverseToLanesFourAtATime(const WorldRayLanes& lanes,
                                                                              std::uint32_t which,
                                                                              const OriginImage* given,
                                                                              Ray* out) const {
  const RayInverse& m = rayInverse_;
  // Row r's entry of column c, its magnitude, and the translation's terms, as the two-lane
  // form holds them: rows 0 and 1 from the xy pairs, row 2 from the z pairs' first lane.
  if (which == 0) return;
  __m256d a[3][3], absA[3][3], translation[3], translationZero[3], absTranslation[3];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      a[r][c] = _mm256_broadcast_sd(r < 2 ? &m.xy[c][r] : &m.z[c][0]);
      absA[r][c] = _mm256_broadcast_sd(r < 2 ? &m.absXy[c][r] : &m.absZ[c][0]);
    }
    translation[r] = _mm256_broadcast_sd(r < 2 ? &m.translationXy[r] : &m.translationZ[0]);
    translationZero[r] = _mm256_broadcast_sd(r < 2 ? &m.translationXyZero[r] : &m.translationZ[1]);
    absTranslation[r] = _mm256_broadcast_sd(r < 2 ? &m.absTranslationXy[r] : &m.absTranslationZ[0]);
  }
  // Row z of a direction's bound adds -0 (the two-lane form's pair), rows x and y add nothing.
  const __m256d directionZTerm = _mm256_broadcast_sd(&m.absTranslationZ[1]);
  const __m256d g = _mm256_set1_pd(gamma(4));
  // A shared origin's image once: given, or from a lane's ray itself (the origin's
  // coordinates and bounds depend on the origin alone).
  __m256d sharedOrigin[3], sharedOriginError[3];
  const bool shared = lanes.sharedOrigin();
  if (given != nullptr) {
    for (int r = 0; r < 3; ++r) {
      sharedOrigin[r] = _mm256_broadcast_sd(&given->origin[r]);
      sharedOriginError[r] = _mm256_broadcast_sd(&given->originError[r]);
    }
  } else if (shared) {
    const Ray first = applyInverseToRay(lanes.ray(std::countr_zero(which)));
    for (int r = 0; r < 3; ++r) {
      sharedOrigin[r] = _mm256_set1_pd(first.origin[r]);
      sharedOriginError[r] = _mm256_set1_pd(first.originError[r]);
    }
  }
  for (int i = 0; i < lanes.count(); i += 4) {
    const std::uint32_t four = (which >> i) & 15u;
    if (four == 0) continue;
    const __m256d d0 = _mm256_load_pd(&lanes.direction_[0][i]), d1 = _mm256_load_pd(&lanes.direction_[1][i]),
                  d2 = _mm256_load_pd(&lanes.direction_[2][i]);
    const __m256d ad0 = _mm256_load_pd(&lanes.absDirection_[0][i]), ad1 = _mm256_load_pd(&lanes.absDirection_[1][i]),
                  ad2 = _mm256_load_pd(&lanes.absDirection_[2][i]);
    __m256d v[12];  // the twelve coordinates, each over the four lanes
    for (int r = 0; r < 3; ++r) {
      v[3 + r] = product4(a[r], d0, d1, d2, translationZero[r]);
      const __m256d bound = dot4(absA[r], ad0, ad1, ad2);
      v[9 + r] = _mm256_mul_pd(g, r == 2 ? _mm256_add_pd(bound, directionZTerm) : bound);
    }
    if (shared) {
      for (int r = 0; r < 3; ++r) {
        v[r] = sharedOrigin[r];
        v[6 + r] = sharedOriginError[r];
      }
    } else {
      const __m256d o0 = _mm256_load_pd(&lanes.origin_[0][i]), o1 = _mm256_load_pd(&lanes.origin_[1][i]), o2 = _mm256_load_pd(&lanes.origin_[2][i]);
      const __m256d ao0 = _mm256_load_pd(&lanes.absOrigin_[0][i]), ao1 = _mm256_load_pd(&lanes.absOrigin_[1][i]),
                    ao2 = _mm256_load_pd(&lanes.absOrigin_[2][i]);
      for (int r = 0; r < 3; ++r) {
        v[r] = product4(a[r], o0, o1, o2, translation[r]);
        v[6 + r] = _mm256_mul_pd(g, _mm256_add_pd(dot4(absA[r], ao0, ao1, ao2), absTranslation[r]));
      }
    }
    // Lane k's doubles 4 q .. 4 q + 3 are coordinates 4 q .. 4 q + 3 of the lanes' vectors.
    __m256d rows[3][4];
    for (int q = 0; q < 3; ++q) {
      const __m256d t0 = _mm256_unpacklo_pd(v[4 * q], v[4 * q + 1]);
      const __m256d t1 = _mm256_unpackhi_pd(v[4 * q], v[4 * q + 1]);
      const __m256d t2 = _mm256_unpacklo_pd(v[4 * q + 2], v[4 * q + 3]);
      const __m256d t3 = _mm256_unpackhi_pd(v[4 * q + 2], v[4 * q + 3]);
      rows[q][0] = _mm256_permute2f128_pd(t0, t2, 0x20);
      rows[q][1] = _mm256_permute2f128_pd(t1, t3, 0x20);
      rows[q][2] = _mm256_permute2f128_pd(t0, t2, 0x31);
      rows[q][3] = _mm256_permute2f128_pd(t1, t3, 0x31);
    }
    for (int k = 0; k < 4; ++k) {
      if (((four >> k) & 1u) == 0) continue;
      double* const ray = reinterpret_cast<double*>(&out[i + k]);
      for (int q = 0; q < 3; ++q) _mm256_storeu_pd(ray + 4 * q, rows[q][k]);
    }
  }
}

Transform Transform::translate(const Vec3& offset) {
  return Transform(glm::translate(Mat4(1.0), offset), glm::translate(Mat4(1.0), -offset));
}

Transform Transform::scale(const Vec3& factors) {
  return Transform(glm::scale(Mat4(1.0), factors), glm::scale(Mat4(1.0), 1.0 / factors));
}

Transform Transform::rotate(double angleDegrees, const Vec3& axis) {
  // Rodrigues' formula on the normalised axis. The inverse of a rotation is its transpose,
  // exactly, so no numerical inversion is needed.
  const Vec3 u = glm::normalize(axis);
  const auto [s, c] = sinCosDegrees(angleDegrees);
  const double k = 1.0 - c;
  Mat4 m(1.0);  // glm is column-major: m[column][row]
  m[0][0] = c + u.x * u.x * k;
  m[0][1] = u.y * u.x * k + u.z * s;
  m[0][2] = u.z * u.x * k - u.y * s;
  m[1][0] = u.x * u.y * k - u.z * s;
  m[1][1] = c + u.y * u.y * k;
  m[1][2] = u.z * u.y * k + u.x * s;
  m[2][0] = u.x * u.z * k + u.y * s;
  m[2][1] = u.y * u.z * k - u.x * s;
  m[2][2] = c + u.z * u.z * k;
  return Transform(m, glm::transpose(m));
}

Transform Transform::operator*(const Transform& other) const {
  return Transform(matrix_ * other.matrix_, other.inverse_ * inverse_);
}

bool Transform::isFinite() const {
  for (int column = 0; column < 4; ++column) {
    for (int row = 0; row < 4; ++row) {
      if (!std::isfinite(matrix_[column][row]) || !std::isfinite(inverse_[column][row])) return false;
    }
  }
  return true;
}

double Transform::conditionBound() const {
  double matrixSquares = 0.0, inverseSquares = 0.0;
  for (int column = 0; column < 3; ++column) {
    for (int row = 0; row < 3; ++row) {
      matrixSquares += matrix_[column][row] * matrix_[column][row];
      inverseSquares += inverse_[column][row] * inverse_[column][row];
    }
  }
  // Each sum of squares may overflow where the product of the norms would not: take the roots
  // first, and of the largest entry's multiple where a square overflows.
  const auto norm = [](const Mat4& m, double squares) {
    if (std::isfinite(squares) && squares > 0.0) return std::sqrt(squares);
    double largest = 0.0;
    for (int column = 0; column < 3; ++column)
      for (int row = 0; row < 3; ++row) largest = std::max(largest, std::abs(m[column][row]));
    return 3.0 * largest;  // ||A||_F <= 3 max |a_ij|
  };
  return norm(matrix_, matrixSquares) * norm(inverse_, inverseSquares);
}

Bounds3 Transform::applyToBounds(const Bounds3& bounds) const {
  Bounds3 result;
  if (bounds.empty()) return result;
  // Corner by corner, with 0 * infinity taken as 0: a plane's box is infinite in x and y, and
  // a matrix entry that ignores an axis must not turn that infinity into NaN.
  bool unbounded[3] = {false, false, false};
  auto term = [](double matrixEntry, double coordinate) {
    return matrixEntry == 0.0 ? 0.0 : matrixEntry * coordinate;
  };
  for (int corner = 0; corner < 8; ++corner) {
    const Point3 p((corner & 1) ? bounds.upper.x : bounds.lower.x,
                   (corner & 2) ? bounds.upper.y : bounds.lower.y,
                   (corner & 4) ? bounds.upper.z : bounds.lower.z);
    Point3 transformed;
    for (int row = 0; row < 3; ++row) {
      transformed[row] = term(matrix_[0][row], p.x) + term(matrix_[1][row], p.y) +
                         term(matrix_[2][row], p.z) + matrix_[3][row];
      // Infinities of opposite sign met (a rotated plane): the box spans the whole axis.
      if (std::isnan(transformed[row])) unbounded[row] = true;
    }
    result.include(transformed);
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (unbounded[axis]) {
      result.lower[axis] = -infinity;
      result.upper[axis] = infinity;
    }
  }
  return result;
}

}  // namespace hillray
