// float_error_rows.hpp: the world hit's error bounds two rows at a time are, bit for bit,
// float_error.hpp's scalar ones, over placements of every kind (rotations, anisotropic and
// tiny or huge scales, translations, negative zeros) and points near and far.
#include "render/float_error_rows.hpp"
#include "render/transform.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace hillray {
namespace {

bool sameBits(const Vec3& a, const Vec3& b) {
  for (int i = 0; i < 3; ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}

TEST(FloatErrorRowsTest, TwoRowsAtATimeAreTheScalarBoundsBitForBit) {
  std::mt19937_64 random(14);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> exponent(-12.0, 12.0);
  std::uniform_int_distribution<int> pick(0, 7);
  for (int i = 0; i < 20000; ++i) {
    const Vec3 scale(std::exp2(exponent(random)), std::exp2(exponent(random) / 4.0), pick(random) == 0 ? -1.0 : 1.0);
    const Transform where = Transform::translate(Vec3(unit(random), unit(random), unit(random)) * std::exp2(exponent(random))) *
                            Transform::rotate(180.0 * unit(random), Vec3(unit(random), unit(random), 1.0)) *
                            Transform::scale(scale);
    Point3 p = Point3(unit(random), unit(random), unit(random)) * std::exp2(exponent(random));
    if (pick(random) == 0) p.y = -0.0;
    const Vec3 pError = glm::abs(p) * (pick(random) == 0 ? 0.0 : 1e-15 * std::exp2(exponent(random)));
    Vec3 scalarError, rowsError;
    const Point3 scalar = transformPointWithError(where.matrix(), p, pError, scalarError);
    const Point3 rows = transformPointWithErrorByRows(where.matrix(), p, pError, rowsError);
    ASSERT_TRUE(sameBits(scalar, rows)) << "point " << i;
    ASSERT_TRUE(sameBits(scalarError, rowsError)) << "point " << i;
    ASSERT_TRUE(sameBits(objectRoundTripError(where.matrix(), where.inverse(), scalar, p),
                         objectRoundTripErrorByRows(where.matrix(), where.inverse(), scalar, p)))
        << "point " << i;
  }
}

// SceneIntersector::finish's four-rows form (AVX): the world point and its whole bound (the
// transformed error plus the round trip's) are the scalar functions', bit for bit, on the
// same placements and points, and on special values (zeros of both signs, infinities, NaN).
// finish's choice, four rows at a time where the processor has AVX (as here), two otherwise.
TEST(FloatErrorRowsTest, FourRowsAtATimeAreTheScalarPointAndBoundBitForBit) {
  std::mt19937_64 random(15);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> exponent(-12.0, 12.0);
  std::uniform_int_distribution<int> pick(0, 7);
  const double specials[] = {0.0, -0.0, std::numeric_limits<double>::infinity(), -1e300, 1e-310,
                             std::numeric_limits<double>::quiet_NaN()};
  int nonzeroRoundTrips = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 scale(std::exp2(exponent(random)), std::exp2(exponent(random) / 4.0), pick(random) == 0 ? -1.0 : 1.0);
    const Transform where = Transform::translate(Vec3(unit(random), unit(random), unit(random)) * std::exp2(exponent(random))) *
                            Transform::rotate(180.0 * unit(random), Vec3(unit(random), unit(random), 1.0)) *
                            Transform::scale(scale);
    Point3 p = Point3(unit(random), unit(random), unit(random)) * std::exp2(exponent(random));
    if (pick(random) == 0) p.y = -0.0;
    if (i % 97 == 0) p[i % 3] = specials[(i / 97) % 6];
    Vec3 pError = glm::abs(p) * (pick(random) == 0 ? 0.0 : 1e-15 * std::exp2(exponent(random)));
    if (i % 89 == 0) pError[i % 3] = std::numeric_limits<double>::infinity();
    Vec3 scalarError;
    const Point3 scalar = transformPointWithError(where.matrix(), p, pError, scalarError);
    const Vec3 roundTrip = objectRoundTripError(where.matrix(), where.inverse(), scalar, p);
    scalarError += roundTrip;
    nonzeroRoundTrips += roundTrip != Vec3(0.0) ? 1 : 0;
    Vec3 fourRowsError;
    const Point3 fourRows = worldPointWithError(where.matrix(), where.inverse(), p, pError, fourRowsError);
    const auto same = [](const Vec3& a, const Vec3& b) {  // as sameBits, or NaN in both
      for (int c = 0; c < 3; ++c)
        if (!(std::isnan(a[c]) && std::isnan(b[c])) && std::bit_cast<std::uint64_t>(a[c]) != std::bit_cast<std::uint64_t>(b[c]))
          return false;
      return true;
    };
    ASSERT_TRUE(same(scalar, fourRows)) << "point " << i;
    ASSERT_TRUE(same(scalarError, fourRowsError)) << "point " << i;
  }
  EXPECT_GT(nonzeroRoundTrips, 10000);
}

}  // namespace
}  // namespace hillray
