// The one ray-box test (render/accel/ray_box.hpp): rays parallel to a slab, origins in a
// slab's plane (the 0 * infinity case), tiny direction components, infinite boxes, and that it
// never rejects a box holding a point of the ray.
#include "render/accel/ray_box.hpp"
#include "render/lane_vectors.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace hillray {
namespace {

bool meets(const Bounds3& box, Point3 origin, Vec3 direction, double tMin = 0.0,
           double tMax = infinity) {
  return RayBoxTest(Ray{origin, direction}).meets(box, tMin, tMax);
}

const Bounds3 unitBox{Point3(-1.0), Point3(1.0)};

TEST(RayBoxTest, ParallelToASlabInsideOrOutsideIt) {
  // In the y slab: not clipped by it; outside it: missed, however far the ray runs.
  EXPECT_TRUE(meets(unitBox, {-5, 0.5, 0}, {1, 0, 0}));
  EXPECT_FALSE(meets(unitBox, {-5, 1.5, 0}, {1, 0, 0}));
  EXPECT_FALSE(meets(unitBox, {-5, -1.0000000000000002, 0}, {1, 0, 0}));
  // Parallel to two slabs at once.
  EXPECT_TRUE(meets(unitBox, {0.25, 0.5, -7}, {0, 0, 1}));
  EXPECT_FALSE(meets(unitBox, {0.25, 1.5, -7}, {0, 0, 1}));
  // Negative zero is zero: the same answers.
  EXPECT_TRUE(meets(unitBox, {-5, 0.5, 0}, {1, -0.0, -0.0}));
  EXPECT_FALSE(meets(unitBox, {-5, 1.5, 0}, {1, -0.0, 0}));
}

TEST(RayBoxTest, OriginInASlabsPlaneWithZeroDirectionIsInside) {
  // (plane - origin) * (1 / 0) would be 0 * infinity = NaN: the rule compares instead. The box
  // is closed: its faces, edges and corners belong to it.
  EXPECT_TRUE(meets(unitBox, {-5, 1.0, 0}, {1, 0, 0}));
  EXPECT_TRUE(meets(unitBox, {-5, -1.0, 0}, {1, 0, 0}));
  EXPECT_TRUE(meets(unitBox, {-5, 1.0, 1.0}, {1, 0, 0}));    // along an edge
  EXPECT_FALSE(meets(unitBox, {-5, 1.0, 1.0}, {-1, 0, 0}));  // away from it
  EXPECT_TRUE(meets(unitBox, {1.0, 1.0, 1.0}, {0, 0, -1}));  // from a corner along an edge
  // A flat box (a square's, lower == upper on one axis) seen edge-on from within its plane.
  const Bounds3 flat{Point3(-1, -1, 0), Point3(1, 1, 0)};
  EXPECT_TRUE(meets(flat, {-3, 0.5, 0}, {1, 0, 0}));
  EXPECT_FALSE(meets(flat, {-3, 0.5, 1e-300}, {1, 0, 0}));
  EXPECT_TRUE(meets(flat, {0.5, 0.5, 3}, {0, 0, -1}));
}

TEST(RayBoxTest, IntervalEndsAreClosed) {
  // The box is entered at t = 4 exactly.
  EXPECT_TRUE(meets(unitBox, {-5, 0, 0}, {1, 0, 0}, 0.0, 4.0));
  EXPECT_FALSE(meets(unitBox, {-5, 0, 0}, {1, 0, 0}, 0.0, 3.9));
  // And left at t = 6: a tMin there still meets it, beyond it does not.
  EXPECT_TRUE(meets(unitBox, {-5, 0, 0}, {1, 0, 0}, 6.0, infinity));
  EXPECT_FALSE(meets(unitBox, {-5, 0, 0}, {1, 0, 0}, 6.1, infinity));
  // Behind the origin.
  EXPECT_FALSE(meets(unitBox, {5, 0, 0}, {1, 0, 0}));
  // An origin inside: met from t = 0.
  EXPECT_TRUE(meets(unitBox, {0, 0, 0}, {0.3, -0.2, 0.9}, 0.0, 1e-300));
}

TEST(RayBoxTest, TinyDirectionComponentsDoNotClip) {
  // 1 / 1e-310 overflows: the ray is nearly parallel to the x slab. Its origin lies a
  // subnormal distance outside it, so the ray truly enters it, at t = 1e-320 / 1e-310 = 1e-10.
  const double tiny = 1e-310;
  ASSERT_FALSE(std::isfinite(1.0 / tiny));
  const Bounds3 box{Point3(0.0, -1, -1), Point3(1.0, 1, 1)};
  EXPECT_TRUE(meets(box, {-1e-320, 0, 0}, {tiny, 0, 1}, 0.0, 0.5));
  // In the slab's plane: no NaN either.
  EXPECT_TRUE(meets(box, {0.0, 0, -5}, {tiny, 0, 1}));
}

TEST(RayBoxTest, InfiniteBoxes) {
  // A half-space's box: met by a ray not parallel to its finite slab, or inside that slab.
  const Bounds3 halfSpace{Point3(-infinity), Point3(infinity, infinity, 0.0)};
  EXPECT_TRUE(meets(halfSpace, {3, 4, 5}, {0.1, 0.2, -1}));
  EXPECT_FALSE(meets(halfSpace, {3, 4, 5}, {0.1, 0.2, 1}));
  EXPECT_FALSE(meets(halfSpace, {3, 4, 5}, {1, 0, 0}));
  EXPECT_TRUE(meets(halfSpace, {3, 4, -5}, {1, 0, 0}));
  EXPECT_TRUE(meets(halfSpace, {3, 4, 0}, {1, 0, 0}));
  const Bounds3 plane{Point3(-infinity, -infinity, 0.0), Point3(infinity, infinity, 0.0)};
  EXPECT_TRUE(meets(plane, {3, 4, 5}, {0.1, 0.2, -1}));
  EXPECT_FALSE(meets(plane, {3, 4, 5}, {0.1, 0.2, -1}, 0.0, 4.0));
  EXPECT_FALSE(meets(plane, {3, 4, 5}, {1, 0, 0}));
  // Empty boxes are met by nothing that crosses or runs parallel to a slab.
  EXPECT_FALSE(meets(Bounds3{}, {0, 0, 0}, {1, 2, 3}));
  EXPECT_FALSE(meets(Bounds3{}, {0, 0, 0}, {1, 0, 0}));
}

// A box of one ulp round a point of the ray computed in long double holds a true point of the
// ray at that t: the test must never reject it, whatever the ray, and with tMax exactly that t.
TEST(RayBoxTest, NeverRejectsABoxHoldingAPointOfTheRay) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> coordinate(-1e3, 1e3);
  std::uniform_real_distribution<double> exponent(-30.0, 30.0);
  std::uniform_int_distribution<int> zeroAxis(0, 5);
  int rejectedFarBoxes = 0;
  for (int i = 0; i < 200000; ++i) {
    const Point3 o(coordinate(random), coordinate(random), coordinate(random));
    Vec3 d(coordinate(random), coordinate(random), coordinate(random));
    const int zero = zeroAxis(random);
    if (zero < 3) d[zero] = 0.0;
    const double t = std::exp2(exponent(random));
    Bounds3 box;
    for (int a = 0; a < 3; ++a) {
      const long double p = static_cast<long double>(o[a]) + static_cast<long double>(t) * d[a];
      const double rounded = static_cast<double>(p);
      box.lower[a] = std::nextafter(rounded, -infinity);
      box.upper[a] = std::nextafter(rounded, infinity);
    }
    const RayBoxTest test(Ray{o, d});
    ASSERT_TRUE(test.meets(box, 0.0, t)) << "ray " << i;
    ASSERT_TRUE(test.meets(box, t, infinity)) << "ray " << i;
    // The same box moved well off the ray is rejected (the test is not trivially true).
    Bounds3 off = box;
    const int axis = zero < 3 ? (zero + 1) % 3 : 0;
    const double shift = 1e-3 * (std::abs(box.lower[axis]) + 1.0);
    off.lower[axis] += shift;
    off.upper[axis] += shift;
    Vec3 unit(0.0);
    unit[axis] = 1.0;
    if (std::abs(glm::dot(glm::normalize(d), unit)) < 0.5 && !test.meets(off, 0.0, infinity))
      ++rejectedFarBoxes;
  }
  EXPECT_GT(rejectedFarBoxes, 10000);
}

TEST(RayBoxTest, PacketLanesAreEachRaysOwnTestBitForBit) {
  // A packet made straight from its rays, two divisions at a time, gives each ray the
  // reciprocals, signs and so the box answers of its own RayBoxTest, the special directions
  // included: +-0, a subnormal whose reciprocal overflows (NaN), infinite and NaN
  // components, huge and tiny ones.
  const double special[] = {0.0, -0.0, 5e-324, -4e-320, 1e-300, -1e300,
                            infinity, -infinity, std::numeric_limits<double>::quiet_NaN(), 1.0, -3.5};
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  std::uniform_int_distribution<int> pick(0, int(std::size(special)) + 3);
  const auto component = [&] {
    const int k = pick(random);
    return k < int(std::size(special)) ? special[k] : coordinate(random);
  };
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  for (int round = 0; round < 2000; ++round) {
    const int count = 1 + round % RayPacketBoxTest::capacity;
    std::vector<Ray> rays;
    for (int i = 0; i < count; ++i)
      rays.push_back(Ray{Point3(coordinate(random), coordinate(random), coordinate(random)),
                         Vec3(component(), component(), component())});
    const RayPacketBoxTest packet(rays.data(), count);
    for (int i = 0; i < count; ++i) {
      const RayBoxTest alone(rays[std::size_t(i)]);
      const RayBoxTest lane = packet.lane(i);
      for (int a = 0; a < 3; ++a) {
        ASSERT_EQ(bits(lane.reciprocal()[a]), bits(alone.reciprocal()[a]))
            << "round " << round << " ray " << i << " axis " << a << " d " << rays[std::size_t(i)].direction[a];
        ASSERT_EQ(lane.negative(a), alone.negative(a));
        ASSERT_EQ(bits(lane.origin()[a]), bits(alone.origin()[a]));
      }
      EXPECT_EQ(lane.meets(unitBox, 0.0, infinity), alone.meets(unitBox, 0.0, infinity));
    }
  }
}

TEST(RayBoxTest, PacketTestsGiveEachRayItsOwnAnswer) {
  // RayPacketBoxTest::meets, four rays to a register where the processor has AVX and two
  // otherwise, answers for each asked ray exactly what its RayBoxTest::meets(box, 0, tMax)
  // does: boxes around, beside and far from the rays, infinite and flat ones, rays parallel to
  // slabs, tiny components, tMax of 0, finite and infinite; the packet's rays share their
  // direction signs, as the packet requires.
  std::mt19937_64 random(13);
  std::uniform_real_distribution<double> coordinate(-4.0, 4.0);
  std::uniform_real_distribution<double> magnitude(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 9);
  int met = 0, missed = 0;
  for (int round = 0; round < 10000; ++round) {
    const int count = 1 + round % RayPacketBoxTest::capacity;
    const Vec3 sign(pick(random) < 5 ? -1.0 : 1.0, pick(random) < 5 ? -1.0 : 1.0, pick(random) < 5 ? -1.0 : 1.0);
    const Point3 eye(coordinate(random), coordinate(random), coordinate(random));
    Ray rays[RayPacketBoxTest::capacity];
    RayBoxTest tests[RayPacketBoxTest::capacity];
    double tMax[RayPacketBoxTest::capacity];
    for (int i = 0; i < RayPacketBoxTest::capacity; ++i) {
      Vec3 d = sign * Vec3(magnitude(random), magnitude(random), magnitude(random));
      const int special = pick(random);
      if (special == 0) d.x = sign.x * 0.0;           // parallel to the x slabs (a signed zero)
      if (special == 1 && sign.y > 0.0) d.y = 4e-320;  // reciprocal overflows: NaN
      if (special == 2 && round % 5 == 0) d.z = -d.z;   // now and then a packet of mixed signs
      rays[i] = Ray{eye + 0.3 * Vec3(coordinate(random), coordinate(random), coordinate(random)), d};
      tests[i] = RayBoxTest(rays[i]);
      tMax[i] = pick(random) == 0 ? infinity : pick(random) == 0 ? 0.0 : 10.0 * magnitude(random);
    }
    // Made straight from the rays, the packet has the same lanes and the same sign check.
    const RayPacketBoxTest fromRays(rays, count);
    ASSERT_EQ(fromRays.sameSigns(), RayPacketBoxTest::sameSigns(tests, count)) << "round " << round;
    for (int i = 0; i < count; ++i) {
      const RayBoxTest lane = fromRays.lane(i);
      for (int a = 0; a < 3; ++a) {
        ASSERT_EQ(std::bit_cast<std::uint64_t>(lane.reciprocal()[a]),
                  std::bit_cast<std::uint64_t>(tests[i].reciprocal()[a]));
        ASSERT_EQ(lane.negative(a), tests[i].negative(a));
        ASSERT_EQ(lane.origin()[a], tests[i].origin()[a]);
      }
    }
    if (!RayPacketBoxTest::sameSigns(tests, count)) continue;
    const RayPacketBoxTest packet(tests, count);
    // Often around a point of the first ray, so that some rays meet it and some do not.
    const Point3 corner = pick(random) < 6 ? rays[0].at(3.0 * magnitude(random)) - Vec3(0.5)
                                          : Point3(coordinate(random), coordinate(random), coordinate(random));
    Bounds3 box{corner, Point3(0.0)};
    box.upper = box.lower + Vec3(magnitude(random), magnitude(random), magnitude(random)) * 1.5;
    if (pick(random) == 0) box.upper.y = box.lower.y;     // flat
    if (pick(random) == 0) box.lower.z = -infinity;       // a half-space's box
    if (pick(random) == 0) box.upper.x = infinity;
    const std::uint32_t active = std::uint32_t(random()) & ((1u << count) - 1u);
    const std::uint32_t answer = packet.meets(box, tMax, active);
    ASSERT_EQ(answer, packet.meetsTwoAtATime(box, tMax, active)) << "round " << round;
    ASSERT_EQ(answer, fromRays.meets(box, tMax, active)) << "round " << round;
    for (int i = 0; i < count; ++i) {
      const bool asked = ((active >> i) & 1u) != 0;
      const bool alone = tests[i].meets(box, 0.0, tMax[i]);
      ASSERT_EQ(((answer >> i) & 1u) != 0, asked && alone) << "round " << round << " ray " << i;
      if (asked) (alone ? met : missed) += 1;
    }
    ASSERT_EQ(answer >> count, 0u);
  }
  EXPECT_GT(met, 2000);  // the test tests something
  EXPECT_GT(missed, 2000);
}

TEST(RayBoxTest, PacketsTestedWholeGiveEachRayItsOwnAnswer) {
  // With AVX, a packet of finite rays is first tested as a whole from its lanes' ranges
  // (RayPacketBoxTest::wholePacketVerdict) and only the lanes that decides nothing about are
  // tested one by one. Every lane's answer must still be its own RayBoxTest's: camera fans
  // from one eye (narrow and wide), feelers from scattered points towards one light (tMax the
  // light's distance, or 1 with the unnormalised direction), nearly parallel rays; boxes with
  // a corner or a face on a lane's own computed point (grazed within rounding), boxes around
  // the packet's path, huge, flat and half-infinite boxes; tMax infinite, random, NaN, and a
  // lane's own entry t and its neighbours.
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> magnitude(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 9);
  const bool fourWide = RayPacketBoxTest::fourWide();
  int lanesMet = 0, lanesMissed = 0, wholeMisses = 0, wholeMeets = 0, undecidedLanes = 0, boxes = 0;
  for (int round = 0; round < 6000; ++round) {
    const int count = 1 + round % RayPacketBoxTest::capacity;
    const int kind = round % 3;
    Ray rays[RayPacketBoxTest::capacity];
    double lightDistance[RayPacketBoxTest::capacity];
    const Point3 centre(4.0 * unit(random), 4.0 * unit(random), 4.0 * unit(random));
    const Vec3 heading = glm::normalize(Vec3(unit(random), unit(random), unit(random)) + Vec3(0.0, 0.0, 1e-3));
    const double spread = std::exp2(-2.0 - 14.0 * magnitude(random));
    const Point3 light = centre + 6.0 * heading + Vec3(unit(random), unit(random), unit(random));
    const bool normalised = pick(random) < 5;
    for (int i = 0; i < count; ++i) {
      if (kind == 0) {  // a camera fan
        rays[i] = Ray{centre, glm::normalize(heading + spread * Vec3(unit(random), unit(random), unit(random)))};
      } else if (kind == 1) {  // feelers towards one light
        const Point3 from = centre + spread * 4.0 * Vec3(unit(random), unit(random), unit(random));
        const Vec3 towards = light - from;
        lightDistance[i] = normalised ? glm::length(towards) : 1.0;
        rays[i] = Ray{from, normalised ? glm::normalize(towards) : towards};
      } else {  // nearly parallel to a slab, its component's sign kept
        Vec3 d = heading + spread * Vec3(unit(random), unit(random), unit(random));
        const int axis = pick(random) % 3;
        d[axis] = std::copysign(std::exp2(-20.0 - 900.0 * magnitude(random)), heading[axis]);
        rays[i] = Ray{centre + spread * Vec3(unit(random), unit(random), unit(random)), d};
      }
    }
    const RayPacketBoxTest packet(rays, count);
    if (!packet.sameSigns()) continue;
    RayBoxTest tests[RayPacketBoxTest::capacity];
    for (int i = 0; i < count; ++i) tests[i] = RayBoxTest(rays[i]);
    for (int b = 0; b < 8; ++b) {
      const int j = int(random() % std::uint64_t(count));  // the lane a box is placed by
      const Point3 onLane = rays[j].at(8.0 * magnitude(random));
      Bounds3 box;
      Vec3 size(std::exp2(-12.0 * magnitude(random)), std::exp2(-12.0 * magnitude(random)),
                std::exp2(-12.0 * magnitude(random)));
      switch (b) {
        case 0:  // a corner on the lane's computed point
        case 1:
          for (int a = 0; a < 3; ++a) {
            const bool below = pick(random) < 5;
            box.lower[a] = below ? onLane[a] - size[a] : onLane[a];
            box.upper[a] = below ? onLane[a] : onLane[a] + size[a];
          }
          break;
        case 2: {  // a face on it, the box beside the lane
          const int a = pick(random) % 3;
          box = Bounds3{onLane - size, onLane + size};
          if (pick(random) < 5) box.lower[a] = onLane[a]; else box.upper[a] = onLane[a];
          break;
        }
        case 3:  // around the packet's path
          box = Bounds3{onLane - 2.0 * size * magnitude(random), onLane + 2.0 * size * magnitude(random)};
          break;
        case 4:  // huge
          box = Bounds3{Point3(-1e3), Point3(1e3 * magnitude(random))};
          break;
        case 5:  // flat
          box = Bounds3{onLane - size, onLane + size};
          box.upper[b % 3] = box.lower[b % 3];
          break;
        case 6:  // half infinite
          box = Bounds3{onLane - size, onLane + size};
          box.lower[pick(random) % 3] = -infinity;
          if (pick(random) < 3) box.upper[pick(random) % 3] = infinity;
          break;
        default:  // anywhere near
          box.lower = centre + 6.0 * Vec3(unit(random), unit(random), unit(random));
          box.upper = box.lower + 3.0 * size;
      }
      ++boxes;
      double tMax[RayPacketBoxTest::capacity];
      for (int i = 0; i < RayPacketBoxTest::capacity; ++i) {
        const int choice = pick(random);
        double entry = 0.0, exit = infinity;
        const bool clipped = i < count && tests[i].clip(box, entry, exit);
        tMax[i] = choice < 3 ? infinity
                  : choice == 3 ? std::numeric_limits<double>::quiet_NaN()
                  : choice < 6 && clipped ? std::nextafter(entry, choice == 4 ? -infinity : infinity)
                  : choice == 6 && clipped ? entry
                  : kind == 1 && i < count ? lightDistance[i]
                  : 10.0 * magnitude(random);
      }
      const std::uint32_t lanes = (1u << count) - 1u;
      const std::uint32_t active = pick(random) < 5 ? lanes : std::uint32_t(random()) & lanes;
      const std::uint32_t answer = packet.meets(box, tMax, active);
      ASSERT_EQ(answer, packet.meetsTwoAtATime(box, tMax, active)) << "round " << round << " box " << b;
      for (int i = 0; i < count; ++i) {
        const bool asked = ((active >> i) & 1u) != 0;
        const bool alone = tests[i].meets(box, 0.0, tMax[i]);
        ASSERT_EQ(((answer >> i) & 1u) != 0, asked && alone) << "round " << round << " box " << b << " ray " << i;
        if (asked) (alone ? lanesMet : lanesMissed) += 1;
      }
      ASSERT_EQ(answer >> count, 0u);
      if (!fourWide) continue;
      // The whole test's verdict alone is right wherever it decides.
      const RayPacketBoxTest::WholePacketVerdict verdict = packet.wholePacketVerdict(box, tMax, active);
      ASSERT_EQ(verdict.met & ~active, 0u);
      ASSERT_EQ(verdict.undecided & ~active, 0u);
      ASSERT_EQ(verdict.met & verdict.undecided, 0u);
      ASSERT_EQ(verdict.met & ~answer, 0u) << "round " << round << " box " << b;
      ASSERT_EQ(answer & ~(verdict.met | verdict.undecided), 0u) << "round " << round << " box " << b;
      if (verdict.undecided == 0) (verdict.met != 0 ? wholeMeets : wholeMisses) += 1;
      undecidedLanes += std::popcount(verdict.undecided);
    }
  }
  EXPECT_GT(boxes, 20000);
  EXPECT_GT(lanesMet, 20000);  // the test tests something
  EXPECT_GT(lanesMissed, 20000);
  if (fourWide) {
    // The whole test decides many packets both ways, and leaves lanes to their own tests.
    EXPECT_GT(wholeMeets, 2000);
    EXPECT_GT(wholeMisses, 2000);
    EXPECT_GT(undecidedLanes, 10000);
  }
}

TEST(RayBoxTest, PacketsFromLanesAreThoseOfTheirAskedRays) {
  // A packet made from rays laid out by coordinate (a packet's shadow feelers, some lanes not
  // wanted) is, for the lanes asked about, the packet made from an array of just those rays:
  // each lane's reciprocals, signs and origin bit for bit (the special components too: +-0,
  // subnormals whose reciprocal overflows, infinities, NaN of both signs), the sign check,
  // and, with AVX, the whole packet's verdict from its ranges and every box answer. The
  // lanes not asked about hold rays of other signs, huge or NaN components, which must change
  // nothing. A packet the whole test bounds divides its lanes' reciprocals only where a lane's
  // own test first needs them (a group of four at a time): a second packet of the same lanes,
  // asked about the boxes before anything else, must give the same answers, and its lanes'
  // reciprocals made late the same bits.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double special[] = {0.0, -0.0, 5e-324, -4e-320, 1e-300, -1e300, infinity, -infinity, nan, -nan};
  std::mt19937_64 random(19);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> magnitude(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 9);
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  constexpr int capacity = RayPacketBoxTest::capacity;
  int agreeing = 0, wholeVerdicts = 0, lanesMet = 0, lanesMissed = 0, lateLaneTests = 0;
  for (int round = 0; round < 6000; ++round) {
    const int count = 1 + round % capacity;
    const Point3 light(4.0 * unit(random), 4.0 * unit(random), 4.0 + 4.0 * unit(random));
    const Point3 around(4.0 * unit(random), 4.0 * unit(random), 4.0 * unit(random));
    const double spread = std::exp2(-1.0 - 12.0 * magnitude(random));
    LaneVectors origins, directions;
    for (int i = 0; i < filledLanes(count); ++i) {
      Point3 from = around + spread * Vec3(unit(random), unit(random), unit(random));
      Vec3 towards = light - from;
      if (pick(random) == 0) towards[pick(random) % 3] = special[std::size_t(random() % std::size(special))];
      if (round % 7 == 0 && pick(random) == 0) from[pick(random) % 3] = special[std::size_t(random() % std::size(special))];
      origins.set(i, from);
      directions.set(i, towards);
    }
    const std::uint32_t lanes = (1u << count) - 1u;
    std::uint32_t rays = pick(random) < 4 ? lanes : std::uint32_t(random()) & lanes;
    if (rays == 0) rays = 1u << (random() % std::uint64_t(count));
    // The lanes not asked about: now and then other signs, huge and NaN values.
    for (int i = 0; i < filledLanes(count); ++i) {
      if (((rays >> i) & 1u) != 0 || pick(random) < 5) continue;
      directions.set(i, Vec3(unit(random), unit(random), unit(random)) * (pick(random) == 0 ? 1e300 : 1.0));
      if (pick(random) == 0) origins.set(i, Point3(nan, -infinity, 1e300));
    }
    Ray asked[capacity];
    int lane[capacity];
    int askedCount = 0;
    for (std::uint32_t left = rays; left != 0; left &= left - 1) {
      const int i = std::countr_zero(left);
      lane[askedCount] = i;
      asked[askedCount++] = Ray{origins[i], directions[i]};
    }
    const RayPacketBoxTest fromLanes(origins, directions, count, rays);
    const RayPacketBoxTest untouched(origins, directions, count, rays);  // asked about boxes first
    const RayPacketBoxTest fromRays(asked, askedCount);
    ASSERT_EQ(fromLanes.sameSigns(), fromRays.sameSigns()) << "round " << round;
    ASSERT_EQ(fromLanes.count(), count);
    for (int f = 0; f < askedCount; ++f) {
      const RayBoxTest mine = fromLanes.lane(lane[f]), theirs = fromRays.lane(f);
      for (int a = 0; a < 3; ++a) {
        ASSERT_EQ(bits(mine.reciprocal()[a]), bits(theirs.reciprocal()[a]))
            << "round " << round << " lane " << lane[f] << " axis " << a << " d " << directions[lane[f]][a];
        ASSERT_EQ(mine.negative(a), theirs.negative(a));
        ASSERT_EQ(bits(mine.origin()[a]), bits(theirs.origin()[a]));
      }
    }
    if (!fromRays.sameSigns()) continue;
    ++agreeing;
    for (int a = 0; a < 3; ++a) ASSERT_EQ(fromLanes.negative(a), fromRays.negative(a));
    for (int b = 0; b < 6; ++b) {
      const Point3 onLane = asked[random() % std::uint64_t(askedCount)].at(magnitude(random));
      const Vec3 size(std::exp2(-8.0 * magnitude(random)), std::exp2(-8.0 * magnitude(random)),
                      std::exp2(-8.0 * magnitude(random)));
      Bounds3 box = b < 4 ? Bounds3{onLane - size * magnitude(random), onLane + size * magnitude(random)}
                          : Bounds3{around + 4.0 * Vec3(unit(random), unit(random), unit(random)), Point3(0.0)};
      if (b >= 4) box.upper = box.lower + 2.0 * size;
      if (b == 3) box.lower[pick(random) % 3] = -infinity;
      double laneLimits[capacity], rayLimits[capacity];
      for (int i = 0; i < capacity; ++i) laneLimits[i] = pick(random) < 7 ? 1.0 : 2.0 * magnitude(random);
      for (int f = 0; f < capacity; ++f) rayLimits[f] = f < askedCount ? laneLimits[lane[f]] : laneLimits[lane[0]];
      const std::uint32_t active = pick(random) < 5 ? rays : std::uint32_t(random()) & rays;
      std::uint32_t activeRays = 0;
      for (int f = 0; f < askedCount; ++f)
        if (((active >> lane[f]) & 1u) != 0) activeRays |= 1u << f;
      const auto toLanes = [&](std::uint32_t rayBits) {
        std::uint32_t laneBits = 0;
        for (int f = 0; f < askedCount; ++f)
          if (((rayBits >> f) & 1u) != 0) laneBits |= 1u << lane[f];
        return laneBits;
      };
      const std::uint32_t answer = fromLanes.meets(box, laneLimits, active);
      ASSERT_EQ(answer, toLanes(fromRays.meets(box, rayLimits, activeRays))) << "round " << round << " box " << b;
      ASSERT_EQ(untouched.meets(box, laneLimits, active), answer) << "round " << round << " box " << b;
      ASSERT_EQ(answer, fromLanes.meetsTwoAtATime(box, laneLimits, active)) << "round " << round << " box " << b;
      for (int f = 0; f < askedCount; ++f) {
        if (((active >> lane[f]) & 1u) == 0) continue;
        const bool alone = RayBoxTest(asked[f]).meets(box, 0.0, laneLimits[lane[f]]);
        ASSERT_EQ(((answer >> lane[f]) & 1u) != 0, alone) << "round " << round << " box " << b << " lane " << lane[f];
        (alone ? lanesMet : lanesMissed) += 1;
      }
      if (!RayPacketBoxTest::fourWide()) continue;
      // The ranges are those of the asked lanes: the same verdict as the rays' packet.
      const RayPacketBoxTest::WholePacketVerdict mine = fromLanes.wholePacketVerdict(box, laneLimits, active);
      const RayPacketBoxTest::WholePacketVerdict theirs = fromRays.wholePacketVerdict(box, rayLimits, activeRays);
      ASSERT_EQ(mine.met, toLanes(theirs.met)) << "round " << round << " box " << b;
      ASSERT_EQ(mine.undecided, toLanes(theirs.undecided)) << "round " << round << " box " << b;
      if (theirs.undecided != activeRays) ++wholeVerdicts;
      if (mine.undecided != 0 && mine.undecided != active) ++lateLaneTests;  // some lanes' own tests after all
    }
    for (int f = 0; f < askedCount; ++f) {
      const RayBoxTest late = untouched.lane(lane[f]), theirs = fromRays.lane(f);
      for (int a = 0; a < 3; ++a)
        ASSERT_EQ(bits(late.reciprocal()[a]), bits(theirs.reciprocal()[a])) << "round " << round << " lane " << lane[f];
    }
  }
  EXPECT_GT(agreeing, 3000);  // the test tests something
  EXPECT_GT(lanesMet, 10000);
  EXPECT_GT(lanesMissed, 10000);
  if (RayPacketBoxTest::fourWide()) {
    EXPECT_GT(wholeVerdicts, 5000);
    EXPECT_GT(lateLaneTests, 500);
  }
}

}  // namespace
}  // namespace hillray
