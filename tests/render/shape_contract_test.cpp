// The contract every shape keeps (render/shapes/shape.hpp), checked on every ShapeKind with
// seeded random rays from around, far from and inside each shape, in the spirit of pbrt-v4's
// shape tests. Each hit is compared with the exact surface, recomputed independently in long
// double from the numbers that define the shape:
//
//   bounds           objectBounds() holds every hit point;
//   exact crossing   the exact crossing nearest the hit lies within the tolerance Booleans
//                    give the hit's t (render/csg.cpp: the error box and a few ulps of o + t d,
//                    along the ray, and across the surface over the incidence's cosine), and
//                    every exact crossing is reported (but the two of a ray touching it);
//   surface          the exact surface lies within the error box's extent along the normal,
//                    which is how far spawnRay moves an origin off it;
//   normals          face out: just outside the hit along the geometric normal is outside the
//                    solid and just inside is inside (closed solids, and the plane's
//                    half-space); along a ray, crossings alternate entering and leaving and
//                    end outside; the shading normal is on the geometric normal's side; a mesh
//                    is consistently oriented and encloses a positive volume;
//   re-intersection  a ray spawned off a hit as the tracer spawns it (spawnRay, with the shape
//                    placed in the world at random, scales 1/100 to 100 per axis) never meets
//                    the point it left again; off a flat shape it meets nothing, off a convex
//                    solid outwards nothing, and off a closed solid inwards it leaves the solid.
//
// pointError bounds how far `point` is from the surface, not from the exact crossing along the
// ray: the shapes put the point onto their surface (the sphere and the tapered cylinder's wall
// radially, the torus through its tube, faces along their normals), which leaves t's own error
// along the surface. So the exact crossing lies within pointError of `point` only for near
// origins and steep incidence; from 10^4 sizes away it is 10^3 to 10^6 times the bound on these
// rays (all shapes but the planes). What the tracer relies on is the tolerance of t and the
// surface in the box, and those are checked.
//
// The list of shapes is the closed enum itself (allShapeKinds): a new kind is tested once it
// has its example (tests/support/example_shapes.cpp) and its exact geometry (exactShape,
// tests/support/exact_shapes.cpp), both switches the compiler keeps complete.

#include "render/float_error.hpp"
#include "render/intersection.hpp"
#include "render/scene.hpp"
#include "render/shapes/shape.hpp"
#include "tests/support/exact_shapes.hpp"
#include "tests/support/example_shapes.hpp"
#include "tests/support/same_bits.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace hillray {
namespace {

using testing_support::ExactCrossing;
using testing_support::ExactRay;
using testing_support::ExactShape;
using testing_support::exactShape;
using testing_support::Real;
using testing_support::realInfinity;
using testing_support::RVec;
using testing_support::widen;

// ---- rays -------------------------------------------------------------------------------

// The shape's bounds made finite (the plane's: 4 x 4), for placing rays.
Bounds3 samplingBox(const Shape& shape) {
  Bounds3 box = shape.objectBounds();
  for (int axis = 0; axis < 3; ++axis) {
    if (!std::isfinite(box.lower[axis])) box.lower[axis] = -2.0;
    if (!std::isfinite(box.upper[axis])) box.upper[axis] = 2.0;
  }
  return box;
}

class RayMaker {
 public:
  RayMaker(const Shape& shape, std::uint64_t seed) : box_(samplingBox(shape)), random_(seed) {}

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(random_);
  }
  Vec3 unitVector() {
    for (;;) {
      const Vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      const double length2 = glm::dot(v, v);
      if (length2 > 1e-6 && length2 <= 1.0) return v / std::sqrt(length2);
    }
  }
  Point3 inBox(const Bounds3& box) {
    return Point3(uniform(box.lower.x, box.upper.x), uniform(box.lower.y, box.upper.y),
                  uniform(box.lower.z, box.upper.z));
  }

  // A ray through a random point of the bounds, from near the shape, far from it or inside
  // its bounds, with a direction of random length.
  Ray next() {
    const Point3 target = inBox(box_);
    const Vec3 size = box_.upper - box_.lower;
    const double extent = std::max({size.x, size.y, size.z});
    Point3 origin;
    switch (std::uniform_int_distribution<int>(0, 2)(random_)) {
      case 0: {  // around the shape
        Bounds3 around{box_.centre() - Vec3(1.5 * extent), box_.centre() + Vec3(1.5 * extent)};
        origin = inBox(around);
        break;
      }
      case 1:  // far: 10 to 10^4 sizes away
        origin = box_.centre() + std::pow(10.0, uniform(1.0, 4.0)) * extent * unitVector();
        break;
      default:  // within the bounds
        origin = inBox(box_);
        break;
    }
    const double length = std::pow(10.0, uniform(-2.0, 2.0));
    return Ray{origin, length * glm::normalize(target - origin)};
  }

  // A random placement in the world: a rotation, a scale of each axis and a translation.
  Transform placement() {
    if (uniform(0, 1) < 0.25) return Transform();
    const Vec3 scale(std::pow(10.0, uniform(-2, 2)), std::pow(10.0, uniform(-2, 2)),
                     std::pow(10.0, uniform(-2, 2)));
    const Vec3 offset = std::pow(10.0, uniform(-2, 3)) * unitVector();
    return Transform::translate(offset) * Transform::rotate(uniform(0, 360), unitVector()) *
           Transform::scale(scale);
  }

 private:
  Bounds3 box_;
  std::mt19937_64 random_;
};

constexpr int raysPerShape = 2000;

// How far from a hit the probes of "just inside" and "just outside" are, in object units: far
// above every error bound (1e-15 of the shapes' size of 1) and far below their thinnest parts
// (the diamond's girdle, 0.06 thick).
constexpr Real probeDistance = 1e-7L;

std::string describe(const Ray& ray) {
  std::ostringstream out;
  out.precision(17);
  out << "ray {(" << ray.origin.x << ", " << ray.origin.y << ", " << ray.origin.z << "), ("
      << ray.direction.x << ", " << ray.direction.y << ", " << ray.direction.z << ")}";
  return out.str();
}

std::string describe(const ShapeHit& hit) {
  std::ostringstream out;
  out.precision(17);
  out << "hit t " << hit.t << " point (" << hit.point.x << ", " << hit.point.y << ", "
      << hit.point.z << ") error (" << hit.pointError.x << ", " << hit.pointError.y << ", "
      << hit.pointError.z << ") geometric normal (" << hit.geometricNormal.x << ", "
      << hit.geometricNormal.y << ", " << hit.geometricNormal.z << ")";
  return out.str();
}

// One property checked over many rays: how often it failed, and the first failure in full.
class Property {
 public:
  explicit Property(std::string name) : name_(std::move(name)) {}
  template <class Describe>
  void check(bool holds, const Describe& describeFailure) {
    ++checked_;
    if (holds) return;
    if (failures_++ == 0) first_ = describeFailure();
  }
  int checked() const { return checked_; }
  void expectHeld() const {
    EXPECT_EQ(failures_, 0) << name_ << ": failed " << failures_ << " of " << checked_
                            << " times; first: " << first_;
  }

 private:
  std::string name_;
  int checked_ = 0;
  int failures_ = 0;
  std::string first_;
};

// How far the hit's t may be from the exact crossing along this ray: the tolerance Booleans
// give a crossing (render/csg.cpp), for an exact object ray. The hit point's error box, with
// a few ulps of o + t d, taken along the ray, and across the surface over the cosine of the
// incidence.
double crossingTolerance(const ShapeHit& hit, const Ray& ray) {
  const Vec3& o = ray.origin;
  const Vec3& d = ray.direction;
  Vec3 coordinateError;
  for (int axis = 0; axis < 3; ++axis) {
    coordinateError[axis] =
        hit.pointError[axis] + gamma(5) * (std::abs(o[axis]) + std::abs(hit.t) * std::abs(d[axis]));
  }
  const double along = glm::dot(coordinateError, glm::abs(d)) / glm::dot(d, d);
  const double across = glm::dot(coordinateError, glm::abs(hit.geometricNormal)) /
                        std::abs(glm::dot(hit.geometricNormal, d));
  return std::max(along, across);
}

// Every crossing the shape reports along the ray, each the nearest beyond the last (as
// Booleans gather them), with its tolerance.
struct ReportedCrossing {
  ShapeHit hit;
  double tolerance;
};
std::vector<ReportedCrossing> reportedCrossings(const Shape& shape, const Ray& ray) {
  std::vector<ReportedCrossing> result;
  double tMin = 0.0;
  ShapeHit hit;
  while (result.size() < 64 && shape.intersect(ray, tMin, infinity, hit)) {
    result.push_back({hit, crossingTolerance(hit, ray)});
    if (!(hit.t > tMin)) break;  // reported below; never loop
    tMin = hit.t;
  }
  return result;
}

class ShapeContractTest : public ::testing::TestWithParam<ShapeKind> {
 protected:
  void SetUp() override {
    shape_ = testing_support::exampleShape(GetParam());
    ASSERT_NE(shape_, nullptr);
    ASSERT_EQ(shape_->kind(), GetParam());
    exact_ = exactShape(*shape_);
    ASSERT_NE(exact_, nullptr);
  }
  std::uint64_t seed() const { return 1000 + static_cast<std::uint64_t>(GetParam()); }
  // Whether the shape has an inside to probe: a closed solid, or the plane's half-space.
  bool hasInside() const { return exact_->closed; }

  std::shared_ptr<const Shape> shape_;
  std::unique_ptr<ExactShape> exact_;
};

// ---- the contract -------------------------------------------------------------------------

TEST_P(ShapeContractTest, HitsAreExactCrossingsWithinTheirErrorBounds) {
  RayMaker rays(*shape_, seed());
  const Bounds3 bounds = shape_->objectBounds();
  Property inBounds("objectBounds holds the hit point");
  Property ahead("each hit lies beyond tMin, with a non-negative error bound");
  Property exactCrossing("an exact crossing lies within the hit's tolerance along the ray");
  Property onSurface("the exact surface lies within the error box along the normal");
  Property noneMissed("every exact crossing is reported");
  for (int i = 0; i < raysPerShape; ++i) {
    const Ray ray = rays.next();
    const ExactRay exactRay{widen(ray.origin), widen(ray.direction)};
    const std::vector<ExactCrossing> exact = exact_->crossings(exactRay);
    const std::vector<ReportedCrossing> reported = reportedCrossings(*shape_, ray);
    double tMin = 0.0;
    for (const ReportedCrossing& crossing : reported) {
      const ShapeHit& hit = crossing.hit;
      const auto where = [&] { return describe(ray) + ", " + describe(hit); };
      bool contained = true;
      for (int axis = 0; axis < 3; ++axis) {
        contained = contained && hit.point[axis] >= bounds.lower[axis] &&
                    hit.point[axis] <= bounds.upper[axis];
      }
      inBounds.check(contained, where);
      ahead.check(hit.t > tMin && hit.pointError.x >= 0.0 && hit.pointError.y >= 0.0 &&
                      hit.pointError.z >= 0.0,
                  where);
      tMin = hit.t;

      // The exact crossing it is, the nearest in t.
      Real nearest = realInfinity;
      for (const ExactCrossing& c : exact) nearest = std::min(nearest, std::abs(c.t - hit.t));
      exactCrossing.check(nearest <= crossing.tolerance, [&] {
        std::ostringstream out;
        out << where() << ": |t - exact t| = " << double(nearest) << " > tolerance "
            << crossing.tolerance;
        return out.str();
      });

      // The exact surface passes through the error box: its distance from the point is at most
      // the box's extent along the normal, which is how far a spawned ray's origin is moved.
      const RVec q = exact_->nearestSurfacePoint(widen(hit.point));
      const Real distance = glm::length(widen(hit.point) - q);
      const Real extent = glm::dot(glm::abs(glm::normalize(hit.geometricNormal)), hit.pointError);
      onSurface.check(distance <= extent, [&] {
        std::ostringstream out;
        out << where() << ": distance to the exact surface " << double(distance)
            << " > the error box's extent along the normal " << double(extent);
        return out.str();
      });
    }
    // Every exact crossing ahead of the origin is reported, except the two of a ray that
    // touches the surface (closer together than their tolerance: a tangent point, an edge).
    for (std::size_t e = 0; e < exact.size(); ++e) {
      const Real t = exact[e].t;
      bool found = false;
      double tolerance = 0.0;
      for (const ReportedCrossing& r : reported) {
        tolerance = std::max(tolerance, r.tolerance);
        found = found || std::abs(Real(r.hit.t) - t) <= r.tolerance;
      }
      if (found) continue;
      // Without a reported crossing near it, its tolerance is that of a hit there with no
      // error box of its own.
      ShapeHit atExact;
      atExact.t = double(t);
      atExact.geometricNormal = Vec3(exact[e].normal);
      const double own = crossingTolerance(atExact, ray);
      const bool touching = (e > 0 && t - exact[e - 1].t <= 2 * own) ||
                            (e + 1 < exact.size() && exact[e + 1].t - t <= 2 * own);
      const bool atOrigin = t <= own;
      noneMissed.check(t < 0 || atOrigin || touching, [&] {
        std::ostringstream out;
        out.precision(17);
        out << describe(ray) << ": exact crossing at t " << double(t) << " not reported ("
            << reported.size() << " reported)";
        return out.str();
      });
    }
  }
  for (const Property* p : {&inBounds, &ahead, &exactCrossing, &onSurface, &noneMissed}) {
    p->expectHeld();
  }
  EXPECT_GT(exactCrossing.checked(), raysPerShape / 2) << "too few rays hit the shape";
}

TEST_P(ShapeContractTest, NormalsFaceOut) {
  RayMaker rays(*shape_, seed());
  Property probes("just outside along the normal is outside, just inside is inside");
  Property alternate("along a ray, crossings alternate entering and leaving");
  Property shading("the shading normal is on the geometric normal's side");
  for (int i = 0; i < raysPerShape; ++i) {
    const Ray ray = rays.next();
    const std::vector<ReportedCrossing> reported = reportedCrossings(*shape_, ray);
    for (const ReportedCrossing& crossing : reported) {
      const ShapeHit& hit = crossing.hit;
      const auto where = [&] { return describe(ray) + ", " + describe(hit); };
      shading.check(glm::dot(hit.normal, hit.geometricNormal) > 0.0, where);
      if (!hasInside()) continue;
      const RVec n = glm::normalize(widen(hit.geometricNormal));
      const RVec p = widen(hit.point);
      probes.check(exact_->inside(p - probeDistance * n) && !exact_->inside(p + probeDistance * n),
                   where);
    }
    if (!hasInside() || exact_->flat) continue;
    // The winding count along the ray: +1 entering (the normal against the ray), -1 leaving,
    // from 1 if the origin is inside; a crossing reported twice within its tolerance (a ray
    // through an edge two triangles share) counts once. It stays 0 or 1 and ends at 0.
    int winding = exact_->inside(widen(ray.origin)) ? 1 : 0;
    const ReportedCrossing* last = nullptr;
    bool alternates = true;
    for (const ReportedCrossing& crossing : reported) {
      const int step = glm::dot(crossing.hit.geometricNormal, ray.direction) < 0.0 ? 1 : -1;
      if (last != nullptr && crossing.hit.t - last->hit.t <= crossing.tolerance + last->tolerance &&
          step == (glm::dot(last->hit.geometricNormal, ray.direction) < 0.0 ? 1 : -1)) {
        continue;
      }
      winding += step;
      alternates = alternates && (winding == 0 || winding == 1);
      last = &crossing;
    }
    alternate.check(alternates && winding == 0, [&] {
      std::ostringstream out;
      out << describe(ray) << ": " << reported.size() << " crossings, winding " << winding;
      for (const ReportedCrossing& c : reported) out << "; " << describe(c.hit);
      return out.str();
    });
  }
  for (const Property* p : {&probes, &alternate, &shading}) p->expectHeld();
  EXPECT_TRUE(exact_->facesOutAsAWhole());
}

TEST_P(ShapeContractTest, SpawnedRaysNeverMeetTheSameSurfacePointAgain) {
  RayMaker rays(*shape_, seed());
  Property notAgain("a spawned ray does not meet the point it left");
  Property flat("a ray spawned off a flat shape meets nothing");
  Property convexOut("a ray spawned outwards off a convex solid meets nothing");
  Property closedIn("a ray spawned inwards off a closed solid leaves it");
  int spawned = 0;
  for (int i = 0; i < raysPerShape / 4; ++i) {
    // The shape placed in the world at random, intersected and spawned from as the tracer does.
    Scene scene;
    SceneObject object;
    object.shape = shape_;
    object.worldFromObject = rays.placement();
    scene.objects.push_back(object);
    const SceneIntersector intersector(scene);
    const Ray objectRay = rays.next();
    const Ray worldRay{object.worldFromObject.applyToPoint(objectRay.origin),
                       object.worldFromObject.applyToVector(objectRay.direction)};
    SurfaceInteraction first;
    if (!intersector.intersect(worldRay, infinity, first)) continue;
    for (int j = 0; j < 8; ++j) {
      const Vec3 w = rays.unitVector();
      const Ray ray = spawnRay(first, w);
      ++spawned;
      SurfaceInteraction again;
      const bool hit = intersector.intersect(ray, infinity, again);
      const auto where = [&] {
        std::ostringstream out;
        out.precision(17);
        out << "first " << describe(worldRay) << " at (" << first.point.x << ", "
            << first.point.y << ", " << first.point.z << ") error (" << first.pointError.x
            << ", " << first.pointError.y << ", " << first.pointError.z << "), spawned "
            << describe(ray);
        if (hit) {
          out << " meets t " << again.t << " at (" << again.point.x << ", " << again.point.y
              << ", " << again.point.z << ")";
        }
        const Mat4& m = object.worldFromObject.matrix();
        out << "; worldFromObject columns";
        for (int column = 0; column < 4; ++column) {
          out << " (" << m[column][0] << ", " << m[column][1] << ", " << m[column][2] << ")";
        }
        const Mat4& mi = object.worldFromObject.inverse();
        out << "; objectFromWorld columns";
        for (int column = 0; column < 4; ++column) {
          out << " (" << mi[column][0] << ", " << mi[column][1] << ", " << mi[column][2] << ")";
        }
        const Ray objectSpawned = object.worldFromObject.applyInverseToRay(ray);
        out << "; in object space: first " << describe(objectRay) << ", spawned "
            << describe(objectSpawned);
        ShapeHit objectHit;
        if (shape_->intersect(objectRay, 0.0, infinity, objectHit)) {
          out << ", first " << describe(objectHit);
        }
        if (shape_->intersect(objectSpawned, 0.0, infinity, objectHit)) {
          out << ", again " << describe(objectHit);
        }
        return out.str();
      };
      const bool outwards = glm::dot(w, first.geometricNormal) > 0.0;
      if (hit) {
        bool samePoint = true;
        for (int axis = 0; axis < 3; ++axis) {
          samePoint = samePoint && std::abs(again.point[axis] - first.point[axis]) <=
                                       again.pointError[axis] + first.pointError[axis];
        }
        notAgain.check(!samePoint, where);
      }
      if (exact_->flat) flat.check(!hit, where);
      if (exact_->closed && exact_->convex && outwards) convexOut.check(!hit, where);
      if (exact_->closed && !exact_->flat && !outwards) {
        closedIn.check(hit && glm::dot(again.geometricNormal, w) > 0.0, where);
      }
    }
  }
  for (const Property* p : {&notAgain, &flat, &convexOut, &closedIn}) p->expectHeld();
  EXPECT_GT(spawned, raysPerShape);
}

std::string kindName(const ::testing::TestParamInfo<ShapeKind>& info) {
  return std::string(shapeKindName(info.param));
}

// A shadow feeler's question (Shape::occludes, overridden where it can stop early) has the
// nearest hit's answer on every interval: the whole ray, up to just before and just after the
// nearest hit, and from it on.
TEST_P(ShapeContractTest, OccludesAgreesWithIntersect) {
  RayMaker rays(*shape_, seed());
  int met = 0;
  for (int i = 0; i < raysPerShape; ++i) {
    const Ray ray = rays.next();
    ShapeHit nearest;
    const bool any = shape_->intersect(ray, 0.0, infinity, nearest);
    met += any;
    std::vector<std::pair<double, double>> intervals = {{0.0, infinity}};
    if (any) {
      intervals.push_back({0.0, nearest.t});
      intervals.push_back({0.0, std::nextafter(nearest.t, infinity)});
      intervals.push_back({0.0, 0.5 * nearest.t});
      intervals.push_back({nearest.t, infinity});
      intervals.push_back({nearest.t, 2.0 * nearest.t + 1.0});
    }
    for (const auto& [tMin, tMax] : intervals) {
      ShapeHit hit;
      ASSERT_EQ(shape_->occludes(ray, tMin, tMax), shape_->intersect(ray, tMin, tMax, hit))
          << describe(ray) << " on (" << tMin << ", " << tMax << ")";
    }
  }
  EXPECT_GT(met, raysPerShape / 2) << "too few rays hit the shape";
}

// A Boolean keeps one batch of hits per thread and resets only its first entry for each leaf
// (render/csg.cpp): hitsInOrder's hits must not depend on what the entries past hits[0] held.
TEST_P(ShapeContractTest, HitsInOrderDoNotDependOnTheEntriesPastTheFirst) {
  RayMaker rays(*shape_, seed());
  int met = 0;
  for (int i = 0; i < raysPerShape; ++i) {
    const Ray ray = rays.next();
    std::vector<ShapeHit> fresh(8), stale(8);
    for (std::size_t j = 1; j < stale.size(); ++j) {
      const double junk = (j % 2) ? std::nan("") : -1e300 * double(j);
      stale[j].t = junk;
      stale[j].point = stale[j].pointError = Point3(junk);
      stale[j].normal = stale[j].geometricNormal = Vec3(-junk);
    }
    const std::size_t count = shape_->hitsInOrder(ray, 0.0, fresh);
    ASSERT_EQ(shape_->hitsInOrder(ray, 0.0, stale), count) << describe(ray);
    for (std::size_t j = 0; j < count; ++j) {
      ASSERT_TRUE(testing_support::sameBits(fresh[j], stale[j])) << describe(ray) << " hit " << j;
    }
    met += count > 0;
  }
  EXPECT_GT(met, raysPerShape / 2) << "too few rays hit the shape";
}

INSTANTIATE_TEST_SUITE_P(EveryShape, ShapeContractTest, ::testing::ValuesIn(allShapeKinds),
                         kindName);

}  // namespace
}  // namespace hillray
