// Transform::applyInverseToRay computes two lanes at a time from a layout prepared with the
// transform; it must give, bit for bit, what glm's matrix-times-vector, dot and abs give, which
// is what it computed before (and what POV-Ray parity was established with).
#include "render/transform.hpp"
#include "render/lane_vectors.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace hillray {
namespace {

// The formula as glm writes it, kept here as the reference.
Ray referenceInverseRay(const Transform& transform, const Ray& ray) {
  const Mat4& m = transform.inverse();
  Ray result{Point3(m * glm::dvec4(ray.origin, 1.0)), Vec3(m * glm::dvec4(ray.direction, 0.0))};
  const bool exactRay = ray.originError == Vec3(0.0) && ray.directionError == Vec3(0.0);
  const Vec3 absOrigin = glm::abs(ray.origin);
  const Vec3 absDirection = glm::abs(ray.direction);
  for (int row = 0; row < 3; ++row) {
    const Vec3 entries(std::abs(m[0][row]), std::abs(m[1][row]), std::abs(m[2][row]));
    result.originError[row] = gamma(4) * (glm::dot(entries, absOrigin) + std::abs(m[3][row]));
    result.directionError[row] = gamma(4) * glm::dot(entries, absDirection);
    if (!exactRay) {
      result.originError[row] += (1.0 + gamma(4)) * glm::dot(entries, ray.originError);
      result.directionError[row] += (1.0 + gamma(4)) * glm::dot(entries, ray.directionError);
    }
  }
  return result;
}

// The same bits, or both NaN: which NaN an operation on two NaNs (or on infinities of opposite
// signs) gives depends on the order of its operands, which the compiler may swap for a
// commutative one, so its sign and payload are not the arithmetic's to keep.
bool sameBits(const Vec3& a, const Vec3& b) {
  for (int i = 0; i < 3; ++i) {
    if (std::isnan(a[i]) && std::isnan(b[i])) continue;
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  }
  return true;
}

bool sameBits(const Ray& a, const Ray& b) {
  return sameBits(a.origin, b.origin) && sameBits(a.direction, b.direction) &&
         sameBits(a.originError, b.originError) && sameBits(a.directionError, b.directionError);
}

struct Random {
  std::uint64_t state = 0x9e3779b97f4a7c15u;
  std::uint64_t next() {
    state = state * 6364136223846793005u + 1442695040888963407u;
    return state >> 11;
  }
  double uniform() { return double(next()) * 0x1.0p-53; }  // [0, 1)
  // Mostly ordinary values, with the zeros (of both signs), exact integers, tiny and huge
  // values that make rounding and signs of zero matter.
  double value() {
    switch (next() % 10) {
      case 0: return 0.0;
      case 1: return -0.0;
      case 2: return double(int(next() % 7) - 3);
      case 3: return (uniform() - 0.5) * 1e-300;
      case 4: return (uniform() - 0.5) * 1e200;
      default: return (uniform() - 0.5) * 20.0;
    }
  }
  Vec3 vector() { return Vec3(value(), value(), value()); }
};

Transform randomTransform(Random& random) {
  Transform t;
  const int steps = int(random.next() % 4);
  for (int i = 0; i < steps; ++i) {
    switch (random.next() % 3) {
      case 0: t = Transform::translate(random.vector()) * t; break;
      case 1: {
        Vec3 f = random.vector();
        for (int a = 0; a < 3; ++a)
          if (f[a] == 0.0) f[a] = a == 0 ? -2.0 : 0.5;
        t = Transform::scale(f) * t;
        break;
      }
      default: {
        Vec3 axis = random.vector();
        if (glm::dot(axis, axis) == 0.0 || !std::isfinite(glm::dot(axis, axis))) axis = Vec3(0, 0, 1);
        t = Transform::rotate(random.uniform() * 720.0 - 360.0, axis) * t;
        break;
      }
    }
  }
  return t;
}

TEST(TransformTest, InverseRayIsGlmsArithmeticBitForBit) {
  Random random;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Transform> transforms = {Transform(), Transform::translate({-0.0, 0.0, -0.0}),
                                       Transform::translate({1, -2, 3}), Transform::scale({-1, 2, 1e-9}),
                                       Transform::rotate(90, {0, 0, 1})};
  while (transforms.size() < 300) {
    const Transform t = randomTransform(random);
    if (t.isFinite()) transforms.push_back(t);  // as the interpreter's placements (others are refused)
  }
  int compared = 0, mismatches = 0, carried = 0;
  for (const Transform& t : transforms) {
    for (int r = 0; r < 200; ++r) {
      Ray ray{random.vector(), random.vector()};
      if (r % 3 == 1) {  // an object-space ray carrying error in (a Boolean's operand)
        ray.originError = glm::abs(random.vector());
        ray.directionError = glm::abs(random.vector());
        ++carried;
      }
      if (r == 7) ray.origin.y = nan;
      if (r == 8) ray.direction = Vec3(-0.0, -0.0, -0.0);
      if (r == 9) ray.direction.z = -inf;
      if (r == 10) ray.originError.x = nan;
      const Ray expected = referenceInverseRay(t, ray);
      const Ray got = t.applyInverseToRay(ray);
      ++compared;
      if (!sameBits(expected, got)) {
        if (++mismatches <= 5) {
          auto show = [](const char* what, const Vec3& a, const Vec3& b) {
            return std::string(what) + " " + std::to_string(a.x) + "," + std::to_string(a.y) + "," + std::to_string(a.z) +
                   " vs " + std::to_string(b.x) + "," + std::to_string(b.y) + "," + std::to_string(b.z) + "\n";
          };
          ADD_FAILURE() << "ray " << r << " of transform " << compared / 200 << "\n"
                        << show("o", expected.origin, got.origin) << show("d", expected.direction, got.direction)
                        << show("oe", expected.originError, got.originError)
                        << show("de", expected.directionError, got.directionError) << "finite " << t.isFinite();
        }
      }
    }
  }
  EXPECT_EQ(mismatches, 0) << "of " << compared;
  EXPECT_GT(carried, 10000);
}

// The layout is kept with the transform: products, inverses and copies carry their own.
TEST(TransformTest, ProductsAndInversesApplyTheirOwnInverse) {
  const Transform a = Transform::translate({1, 2, 3}) * Transform::rotate(30, {1, 1, 0});
  const Transform b = Transform::scale({2, 3, 4});
  const Ray ray{{0.5, -1, 2}, {0.3, 0.4, -0.5}};
  for (const Transform& t : {a * b, b * a, a.inverted(), Transform(a), Transform()}) {
    EXPECT_TRUE(sameBits(t.applyInverseToRay(ray), referenceInverseRay(t, ray)));
  }
  Transform assigned;
  assigned = a;
  EXPECT_TRUE(sameBits(assigned.applyInverseToRay(ray), referenceInverseRay(a, ray)));
  EXPECT_EQ(assigned, a);
  EXPECT_FALSE(assigned == b);
}

// Transform::applyInverseToLanes, four lanes to an AVX register (and its one-at-a-time form),
// gives each lane of a packet exactly what applyInverseToRay gives its ray, and leaves the
// lanes it is not asked for alone: packets of 1 to 16 rays with a shared origin (camera rays)
// or scattered ones (shadow feelers), some carrying error in, with zeros of both signs, NaN,
// infinities, tiny and huge coordinates, under random rotations, scales and translations; and,
// with AVX, the same packets' rays that carry no error laid out by coordinate (WorldRayLanes
// from LaneVectors, the shadow feelers' form).
TEST(TransformTest, LanesIntoObjectSpaceAreEachRaysOwnBitForBit) {
  Random random;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Transform> transforms = {Transform(), Transform::translate({-0.0, 0.0, -0.0}),
                                       Transform::scale({-1, 2, 1e-9}), Transform::rotate(90, {0, 0, 1}),
                                       Transform::scale({1e150, 1e-150, 3}) * Transform::rotate(33, {1, 2, 3})};
  while (transforms.size() < 200) {
    const Transform t = randomTransform(random);
    if (t.isFinite()) transforms.push_back(t);
  }
  int compared = 0, mismatches = 0, shared = 0, untouchedWrong = 0, cameraPackets = 0, laidOutPackets = 0,
      givenImages = 0, unusedImages = 0, laidOutOneAtATime = 0, cameraOneAtATime = 0;
  for (const Transform& t : transforms) {
    for (int p = 0; p < 40; ++p) {
      const int count = 1 + int(random.next() % WorldRayLanes::capacity);
      const bool commonOrigin = p % 2 == 0;
      const Point3 origin = random.vector();
      std::vector<Ray> rays(static_cast<std::size_t>(count));
      for (Ray& ray : rays) {
        ray.origin = commonOrigin ? origin : random.vector();
        ray.direction = random.vector();
      }
      if (p % 7 == 3) rays[std::size_t(count - 1)].directionError = glm::abs(random.vector());
      if (p % 11 == 5) rays[0].direction = Vec3(-0.0, -0.0, -0.0);
      if (p % 13 == 6) rays[std::size_t(count / 2)].direction.y = nan;
      if (p % 17 == 8) rays[std::size_t(count / 2)].direction.x = -inf;
      if (p % 19 == 9) rays[0].origin.z = -inf;
      if (p % 23 == 10) rays[std::size_t(count - 1)].origin.x = nan;
      const WorldRayLanes lanes(rays.data(), count);
      shared += lanes.sharedOrigin() ? 1 : 0;
      // Camera rays: the lanes made without looking at the origins and bounds, where the rays
      // do share their origin and carry no error.
      const bool cameraLike = lanes.sharedOrigin() && lanes.exact();
      // (directions is made below, its lanes past count other rays' directions.)
      LaneVectors directions;
      for (int i = 0; i < filledLanes(count); ++i)
        directions.set(i, i < count ? rays[std::size_t(i)].direction : random.vector());
      const WorldRayLanes cameraLanes(rays[0].origin, directions, count);
      const std::uint32_t all = (1u << count) - 1u;
      const std::uint32_t which = p % 3 == 0 ? all : std::uint32_t(random.next()) & all;
      // Rays carrying no error laid out by coordinate (a packet's shadow feelers); the lanes
      // past count hold other rays, never asked about. Through AVX's lanes, and one at a time
      // (each lane's ray made from its coordinates, as without AVX).
      LaneVectors origins;
      for (int i = 0; i < filledLanes(count); ++i) origins.set(i, i < count ? rays[std::size_t(i)].origin : random.vector());
      const bool laidOut = lanes.exact() && Transform::fourWide();
      const WorldRayLanes laneLanes(origins, directions, count);
      // Forms: 0 the lanes, 1 one at a time, 2 the camera's lanes, 3 those laid out by
      // coordinate, 4 the camera's lanes with the shared origin's image given (made once for
      // many packets), 5 lanes that are not a camera's (no shared origin, or carrying error)
      // given another point's image, which must go unused, 6 those laid out by coordinate one
      // at a time (each lane's ray made from its coordinates, as without AVX), 7 the camera's
      // lanes one at a time (each lane's ray the shared origin and its direction).
      for (int form = 0; form < 8; ++form) {
        if ((form == 2 || form == 4 || form == 7) && !cameraLike) continue;
        if (form == 3 && !laidOut) continue;
        if (form == 5 && cameraLike) continue;
        if (form == 6 && !lanes.exact()) continue;
        Ray out[WorldRayLanes::capacity];
        const Vec3 untouched(12345.0, -6789.0, 0.5);
        for (Ray& ray : out) ray = Ray{untouched, untouched, untouched, untouched};
        if (form == 0) t.applyInverseToLanes(lanes, which, out);
        else if (form == 1) t.applyInverseToLanesOneAtATime(lanes, which, out);
        else if (form == 2) t.applyInverseToLanes(cameraLanes, which, out), ++cameraPackets;
        else if (form == 3) t.applyInverseToLanes(laneLanes, which, out), ++laidOutPackets;
        else if (form == 4)
          t.applyInverseToLanes(cameraLanes, which, t.imageOfExactOrigin(rays[0].origin), out), ++givenImages;
        else if (form == 5)
          t.applyInverseToLanes(lanes, which, t.imageOfExactOrigin(random.vector()), out), ++unusedImages;
        else if (form == 6) t.applyInverseToLanesOneAtATime(laneLanes, which, out), ++laidOutOneAtATime;
        else t.applyInverseToLanesOneAtATime(cameraLanes, which, out), ++cameraOneAtATime;
        for (int i = 0; i < WorldRayLanes::capacity; ++i) {
          if (((which >> i) & 1u) == 0) {
            if (!sameBits(out[i], Ray{untouched, untouched, untouched, untouched})) ++untouchedWrong;
            continue;
          }
          ++compared;
          if (!sameBits(out[i], t.applyInverseToRay(rays[std::size_t(i)])) && ++mismatches <= 5) {
            ADD_FAILURE() << "lane " << i << " of " << count << ", packet " << p << ", form " << form;
          }
        }
      }
    }
  }
  EXPECT_EQ(mismatches, 0) << "of " << compared;
  EXPECT_EQ(untouchedWrong, 0);
  EXPECT_GT(shared, 3000);  // the camera's case, worked out once per packet, was exercised
  EXPECT_GT(cameraPackets, 2000);
  if (Transform::fourWide()) {
    EXPECT_GT(laidOutPackets, 5000);
  }
  EXPECT_GT(givenImages, 2000);
  EXPECT_GT(unusedImages, 2000);
  EXPECT_GT(laidOutOneAtATime, 5000);
  EXPECT_GT(cameraOneAtATime, 2000);
  EXPECT_GT(compared, 50000);
}

}  // namespace
}  // namespace hillray
