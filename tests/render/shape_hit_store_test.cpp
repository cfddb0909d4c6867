// storeShapeHit writes each field of a ShapeHit with the value given, and nothing else: the
// same hit as assigning the fields one by one.
#include "render/shapes/shape_hit_store.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

namespace hillray {
namespace {

bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool sameBits(const Vec3& a, const Vec3& b) { return sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.z, b.z); }

TEST(ShapeHitStoreTest, WritesEveryFieldAsAssigningIt) {
  const double t = 2.5;
  const Point3 point(-0.0, 1.0 / 3.0, -7.0);
  const Vec3 error(1e-300, 0.0, 4.4e-16);
  const Vec3 normal(0.0, -1.0, 0.5);
  const Vec3 geometric(std::nextafter(1.0, 2.0), -0.0, 3.0);
  ShapeHit stored;
  storeShapeHit(stored, t, point, error, normal, geometric);
  EXPECT_TRUE(sameBits(stored.t, t));
  EXPECT_TRUE(sameBits(stored.point, point));
  EXPECT_TRUE(sameBits(stored.pointError, error));
  EXPECT_TRUE(sameBits(stored.normal, normal));
  EXPECT_TRUE(sameBits(stored.geometricNormal, geometric));
}

}  // namespace
}  // namespace hillray
