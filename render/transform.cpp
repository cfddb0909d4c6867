#include "render/transform.hpp"

#include <glm/gtc/matrix_transform.hpp>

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
