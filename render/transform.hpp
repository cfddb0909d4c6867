#pragma once
// An affine transform kept together with its inverse, so that rays can be taken into object
// space and normals out of it (inverse transpose) without inverting per ray.

#include "render/geometry.hpp"

namespace hillray {

class Transform {
 public:
  Transform() = default;  // identity
  Transform(const Mat4& matrix, const Mat4& inverse) : matrix_(matrix), inverse_(inverse) {}

  static Transform translate(const Vec3& offset);
  static Transform scale(const Vec3& factors);  // every factor non-zero
  // Right-handed rotation by angleDegrees about axis (normalised here; must be non-zero).
  static Transform rotate(double angleDegrees, const Vec3& axis);

  // (this * other): `other` acts first, as Hill's post-multiplied current transform.
  Transform operator*(const Transform& other) const;

  const Mat4& matrix() const { return matrix_; }
  const Mat4& inverse() const { return inverse_; }
  Transform inverted() const { return Transform(inverse_, matrix_); }

  Point3 applyToPoint(const Point3& p) const { return Point3(matrix_ * glm::dvec4(p, 1.0)); }
  Vec3 applyToVector(const Vec3& v) const { return Vec3(matrix_ * glm::dvec4(v, 0.0)); }
  // Normals go by the inverse transpose; the result is not normalised.
  Vec3 applyToNormal(const Vec3& n) const {
    return Vec3(glm::transpose(inverse_) * glm::dvec4(n, 0.0));
  }
  // The inverse transform applied, without forming a new Transform.
  Ray applyInverseToRay(const Ray& ray) const {
    return Ray{Point3(inverse_ * glm::dvec4(ray.origin, 1.0)),
               Vec3(inverse_ * glm::dvec4(ray.direction, 0.0))};
  }
  Bounds3 applyToBounds(const Bounds3& bounds) const;

  bool operator==(const Transform&) const = default;

 private:
  Mat4 matrix_{1.0};
  Mat4 inverse_{1.0};
};

}  // namespace hillray
