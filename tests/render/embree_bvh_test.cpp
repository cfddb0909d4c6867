// EmbreeBvh's float copies of a packet's rays (floatRays: four at a time to an AVX register,
// or one by one) are, bit for bit, the copies a lone ray gets (floatRay): over rays of every
// kind, at several scales, directions from 1e-310 to 1e308 (the four-wide form hands the ones
// beside double's normal range to floatRay), starts beyond the box of all primitives (box
// entry), non-finite rays, lane subsets of a packet, and own error bounds (object-space rays)
// on both sides of the one that still fits within the margin (beyond it: tested against every
// primitive, notRepresentable).

#include "render/accel/embree_bvh.hpp"
#include "render/cpu_features.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace hillray {
namespace {

bool sameCopy(const EmbreeBvh::FloatRay& a, const EmbreeBvh::FloatRay& b) {
  for (int i = 0; i < 3; ++i) {
    if (std::bit_cast<std::uint32_t>(a.origin[i]) != std::bit_cast<std::uint32_t>(b.origin[i])) return false;
    if (std::bit_cast<std::uint32_t>(a.direction[i]) != std::bit_cast<std::uint32_t>(b.direction[i])) return false;
  }
  return std::bit_cast<std::uint32_t>(a.sFar) == std::bit_cast<std::uint32_t>(b.sFar) &&
         std::bit_cast<std::uint64_t>(a.t0) == std::bit_cast<std::uint64_t>(b.t0) &&
         std::bit_cast<std::uint64_t>(a.length) == std::bit_cast<std::uint64_t>(b.length);
}

// A random ray near or far from a box of half-size `size` round the origin.
Ray randomRay(std::mt19937_64& rng, double size) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 11);
  Ray ray;
  ray.origin = 3.0 * size * Point3(u(rng), u(rng), u(rng));
  ray.direction = Vec3(u(rng), u(rng), u(rng));
  switch (kind(rng)) {
    case 0: ray.direction *= 1e-300; break;           // small but normal
    case 1: ray.direction *= 1e-310; break;           // subnormal: floatRay's own fallback
    case 2: ray.direction *= 1e300; break;            // large
    case 3: ray.direction *= std::ldexp(1.0, 1023); break;  // past the four-wide range
    case 4: ray.origin *= 1e6; break;                 // far out: the box entry
    case 5: ray.origin *= 1e12; break;                // too far for a copy within the margin
    case 6: ray.direction = Vec3(0.0); break;         // nothing to meet
    case 7: ray.direction.y = std::numeric_limits<double>::quiet_NaN(); break;
    case 8: ray.origin.x = std::numeric_limits<double>::infinity(); break;
    case 9: ray.direction = Vec3(0.0, 0.0, u(rng)); break;  // along an axis
    default: break;
  }
  return ray;
}

TEST(EmbreeBvh, PacketFloatCopiesAreEachRaysOwnBitForBit) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0, madeCount = 0, fourWide = 0, errorFits = 0, errorTooLarge = 0;
  for (const double size : {1e-20, 1.0, 3e5, 1e15}) {
    std::vector<Bounds3> boxes;
    for (int i = 0; i < 20; ++i) {
      const Point3 c = size * Point3(u(rng), u(rng), u(rng));
      boxes.push_back(Bounds3{c - Vec3(0.1 * size), c + Vec3(0.1 * size)});
    }
    const EmbreeBvh bvh(boxes.size(), [&](std::uint32_t i) { return boxes[i]; }, "a test BVH");
    for (int packet = 0; packet < 400; ++packet) {
      const unsigned n = 1 + unsigned(packet % 32);
      std::vector<Ray> rays(n);
      std::vector<double> tMax(n);
      const double tMin = packet % 3 == 0 ? 0.0 : 0.25 * (1.0 + u(rng));
      const bool shared = packet % 2 == 0;  // a camera packet: one origin
      const Ray first = randomRay(rng, size);
      for (unsigned i = 0; i < n; ++i) {
        rays[i] = randomRay(rng, size);
        if (shared) rays[i].origin = first.origin;
        tMax[i] = i % 4 == 0 ? infinity : std::abs(u(rng)) * 10.0;
        if (i % 4 == 1 || i % 4 == 2) {
          // An own error bound from 1/16 to 16 times margin / 8 (at the far t the bound is
          // taken at, (|origin| + S) / |direction| in max norm, for a direction error).
          const double bound = 0.125 * bvh.margin() * std::exp2(4.0 * u(rng));
          const Vec3 d = glm::abs(rays[i].direction);
          const double largest = std::max({d.x, d.y, d.z});
          const Vec3 o = glm::abs(rays[i].origin);
          const Vec3 b = glm::max(glm::abs(bvh.bounds().lower), glm::abs(bvh.bounds().upper));
          const double tFar = (std::max({o.x, o.y, o.z}) + std::max({b.x, b.y, b.z})) / largest;
          if (i % 4 == 1) {
            rays[i].originError = Vec3(bound, 0.5 * bound, 0.0);
          } else {
            rays[i].originError = Vec3(0.25 * bound);
            rays[i].directionError = Vec3(0.0, 0.75 * bound / tFar, 0.1 * bound / tFar);
          }
        }
      }
      // Lanes asked: all, or a random subset (as premakeCopies asks those with tMin < tMax).
      std::vector<unsigned> lanes;
      for (unsigned i = 0; i < n; ++i)
        if (packet % 5 != 0 || (rng() & 1) != 0)
          if (tMin < tMax[i]) lanes.push_back(i);
      for (const bool fourAtATime : {false, true}) {
        if (fourAtATime && !processorHasAvx()) continue;  // the AVX form would not run here
        std::vector<EmbreeBvh::FloatRay> copies(n);
        std::vector<EmbreeBvh::Copy> made(n);
        bvh.floatRays(rays, tMin, tMax, lanes.data(), unsigned(lanes.size()), fourAtATime, copies.data(),
                      made.data());
        for (const unsigned i : lanes) {
          EmbreeBvh::FloatRay alone;
          std::memset(&alone, 0, sizeof alone);
          const EmbreeBvh::Copy aloneMade = bvh.floatRay(rays[i], tMin, tMax[i], alone);
          ASSERT_EQ(int(made[i]), int(aloneMade)) << "size " << size << " packet " << packet << " lane " << i;
          ++compared;
          fourWide += fourAtATime;
          if (rays[i].originError != Vec3(0.0)) {
            EmbreeBvh::FloatRay without;
            if (bvh.floatRay(Ray{rays[i].origin, rays[i].direction}, tMin, tMax[i], without) ==
                EmbreeBvh::Copy::made) {
              (aloneMade == EmbreeBvh::Copy::made ? errorFits : errorTooLarge) += 1;
            }
          }
          if (aloneMade != EmbreeBvh::Copy::made) continue;  // nothing else is read
          ++madeCount;
          ASSERT_TRUE(sameCopy(copies[i], alone))
              << "size " << size << " packet " << packet << " lane " << i << (fourAtATime ? " (AVX)" : "");
        }
      }
    }
  }
  // Not vacuous: most lanes are made and compared field by field.
  EXPECT_GT(madeCount, compared / 4);
  EXPECT_GT(errorFits, compared / 20);  // rays with error on both sides of the threshold
  EXPECT_GT(errorTooLarge, compared / 20);
  if (processorHasAvx()) {
    EXPECT_GT(fourWide, compared / 3);
  }
}

}  // namespace
}  // namespace hillray
