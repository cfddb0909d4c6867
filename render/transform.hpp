#pragma once
// An affine transform kept together with its inverse, so that rays can be taken into object
// space and normals out of it (inverse transpose) without inverting per ray.

#include "render/cpu_features.hpp"
#include "render/float_error.hpp"
#include "render/geometry.hpp"

#include <cmath>
#include <cstdint>

namespace hillray {

struct LaneVectors;  // render/lane_vectors.hpp

// A packet's world rays (at most `capacity`) laid out by coordinate for
// Transform::applyInverseToLanes, made once per packet and used for every object its rays
// meet: each coordinate of the origins and directions and their magnitudes (glm::abs: x >= 0 ?
// x : -x, so -0 stays -0), lanes past the count copying ray 0's. Camera rays of a perspective
// camera share their origin bit for bit: its image in an object's space is then worked out
// once for the packet (the same operations on the same doubles as for each ray, so the same
// bits). Refers to the rays, which must outlive it.
class WorldRayLanes {
 public:
  static constexpr int capacity = 16;
  WorldRayLanes(const Ray* rays, int count);
  // Camera rays from one eye, as the camera writes their directions (render/lane_vectors.hpp,
  // PerspectiveCamera::directionsThrough): lane i is the ray from `origin` along
  // directions[i], for i below count, carrying no error; the lanes below filledLanes(count)
  // must be set. The origin is shared: its image in an object's space is worked out once per
  // call of applyInverseToLanes, or given. No Rays lie behind these lanes (rays() is null),
  // as for the lanes below.
  WorldRayLanes(const Point3& origin, const LaneVectors& directions, int count);
  // Straight from rays laid out by coordinate (render/lane_vectors.hpp), each carrying no
  // error (shadow feelers as spawnRay makes them, from a packet's shading): lane i is the
  // ray from origins[i] along directions[i], for i below count; the lanes below
  // filledLanes(count) must be set. No Rays lie behind these lanes (rays() is null): where
  // a lane goes through applyInverseToRay (no AVX), its ray is made from its coordinates
  // (ray(i)). (Shared origins are not looked for: a shared origin's image made once has the
  // bits each lane's makes.)
  WorldRayLanes(const LaneVectors& origins, const LaneVectors& directions, int count);

  // The rays behind the lanes, or null for lanes made from coordinates.
  const Ray* rays() const { return rays_; }
  // Lane i's ray: rays()[i], or for lanes made from coordinates the ray of lane i's origin
  // and direction, carrying no error.
  Ray ray(int i) const;
  int count() const { return count_; }
  // Whether no ray carries error in (world rays: camera and spawned rays), the case the
  // lanes' arithmetic is written for; otherwise each ray goes through applyInverseToRay.
  bool exact() const { return exact_; }
  // Whether every ray's origin has ray 0's bits.
  bool sharedOrigin() const { return sharedOrigin_; }

 private:
  friend class Transform;
  void layDirections();
  void layDirections(const LaneVectors& directions);
  const Ray* rays_;
  int count_;
  bool exact_ = true;
  bool sharedOrigin_ = true;
  Point3 cameraOrigin_{0.0};  // the shared origin of lanes made from a camera's directions
  alignas(32) double origin_[3][capacity];
  alignas(32) double absOrigin_[3][capacity];
  alignas(32) double direction_[3][capacity];
  alignas(32) double absDirection_[3][capacity];
};

// The largest condition number (Transform::conditionBound) of a transform that places an object:
// 2^40, about 1.1e12 (a scale of 1e-12 on one axis). The bound on a spawned ray's offset
// grows as the condition number times the unit roundoff (1.1e-16) times the point's size;
// at 2^40 it is about 1.2e-4 of the point's size, below a pixel in images up to some 4000 pixels across, and
// at 1e16 it is the object's size itself: the flat shape shadows itself and its silhouette
// speckles (issue: a sphere under `scale 1 1e-16 1`; at 1e-160 curved shapes overflow their
// quadratics and vanish). Beyond it the interpreter refuses the transform (docs/language.md).
inline constexpr double maxPlacementCondition = 1099511627776.0;

class Transform {
 public:
  Transform() : Transform(Mat4(1.0), Mat4(1.0)) {}  // identity
  Transform(const Mat4& matrix, const Mat4& inverse) : matrix_(matrix), inverse_(inverse) {
    prepareRayInverse();
  }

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
  // The inverse transform applied, without forming a new Transform, with the bound on what it
  // rounds (and on the error the ray carried in) as the result's originError and
  // directionError (render/geometry.hpp). Each coordinate is a sum of four terms, the product
  // and three additions of the first rounded: gamma(4) of the terms' magnitudes. A world ray
  // (a camera ray, a spawned one) carries no error in: the terms for it would add zeros to
  // non-negative sums, which changes no bit, so they are left out.
  Ray applyInverseToRay(const Ray& ray) const;
  // out[i] = applyInverseToRay(lanes.ray(i)) for each lane i of `which` (bit i: lane i),
  // bit for bit; out's other slots are left as they are. Four lanes to an AVX register where
  // the processor has AVX (the same operations in the same order, no fused multiply-add),
  // each lane through applyInverseToRay otherwise or where a ray carries error.
  void applyInverseToLanes(const WorldRayLanes& lanes, std::uint32_t which, Ray* out) const;
  // What applyInverseToRay makes of a ray's origin when the ray carries no error: its origin
  // and originError, which depend on the origin alone (not on the direction).
  struct OriginImage {
    Point3 origin{0.0};
    Vec3 originError{0.0};
  };
  OriginImage imageOfExactOrigin(const Point3& origin) const;
  // applyInverseToLanes for lanes whose rays share one origin and carry no error
  // (lanes.sharedOrigin() and lanes.exact(): a camera packet), that origin's image given
  // (imageOfExactOrigin, made once for many packets: the eye's, once per tile cell) instead of
  // worked out for each call: the same bits. For other lanes, as applyInverseToLanes.
  void applyInverseToLanes(const WorldRayLanes& lanes, std::uint32_t which, const OriginImage& sharedOrigin,
                           Ray* out) const;
  // applyInverseToLanes as if the processor had no AVX: for tests.
  void applyInverseToLanesOneAtATime(const WorldRayLanes& lanes, std::uint32_t which, Ray* out) const;
  // Whether this processor runs AVX (render/cpu_features.hpp).
  static bool fourWide() { return processorHasAvx(); }
  Bounds3 applyToBounds(const Bounds3& bounds) const;

  // Whether every entry of the matrix and of its inverse is a finite number: not so when scales
  // multiplied past the largest double (the matrix overflows) or below the smallest (it
  // underflows towards zero, and its inverse overflows).
  bool isFinite() const;
  // An upper bound on the linear part's condition number, how many times more it stretches
  // one direction than another: ||A||_F ||A^-1||_F >= sigma_max / sigma_min, within a factor 3
  // of it. What rounding does to a point taken into object space and back grows with it
  // (render/float_error.hpp, objectRoundTripError).
  double conditionBound() const;

  bool operator==(const Transform&) const = default;

 private:
  // inverse_'s first three rows laid out for applyInverseToRay's two-lane arithmetic, which
  // is glm's (matrix times vector, dot, abs) operation for operation, lane by lane.
  struct RayInverse {
    alignas(16) double xy[3][2];     // column c's rows x and y
    alignas(16) double z[3][2];      // column c's row z, twice
    alignas(16) double absXy[3][2];  // their magnitudes
    alignas(16) double absZ[3][2];
    alignas(16) double translationXy[2];      // the translation's x and y (times the point's w = 1)
    alignas(16) double translationXyZero[2];  // the same times a vector's w = 0 (as glm multiplies)
    alignas(16) double translationZ[2];       // its z times 1 and times 0
    alignas(16) double absTranslationXy[2];
    alignas(16) double absTranslationZ[2];  // |its z|, and -0 (adds nothing to a direction's bound)
    bool operator==(const RayInverse&) const = default;
  };
  void prepareRayInverse();
  // sharedOrigin: the lanes' shared origin's image, or null to work it out from a lane's ray.
  void applyInverseToLanesFourAtATime(const WorldRayLanes& lanes, std::uint32_t which,
                                      const OriginImage* sharedOrigin, Ray* out) const;

  Mat4 matrix_;
  Mat4 inverse_;
  RayInverse rayInverse_;
};

}  // namespace hillray
