#include "render/transform.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <emmintrin.h>  // SSE2: part of every x86-64

#include <algorithm>
#include <cmath>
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
