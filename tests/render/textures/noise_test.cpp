// hillray's noise, turbulence, wave and the wood and marble patterns against POV-Ray 3.7.0.10.
//
// How the reference numbers were obtained: the functions Noise (OriNoise), DNoise (OriDNoise),
// Turbulence, DTurbulence, cycloidal, Triangle_Wave, InitTextureTable and the RTable of
// source/backend/texture/texture.cpp, and marble_pattern and wood_pattern of
// source/backend/pattern/pattern.cpp, were cut unchanged out of POV-Ray's source at tag
// v3.7.0.10 into a throw-away program (outside this repository) with a few lines of stand-ins
// for POV-Ray's types, plus Evaluate_TPat's fold for frequency 1, phase 0 and the triangle
// wave, compiled with g++ -O2 for x86-64 (as Debian's POV-Ray is: no fused multiply-add) and
// run on the points below with octaves 6, omega 0.5, lambda 2, noise_generator 2 and
// turbulence <t, t, t>; it printed each result as a C hex float. hillray must give the same
// doubles to the last bit. (The same program and hillray also agreed bit for bit on 200 000
// random points: coordinates in [-3, 3], [-5000, 5000] and [-1e6, 1e6], and within 1e-16 to
// 1e-9 of integers, where the cell choice is delicate.)
#include "render/textures/noise.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "render/cpu_features.hpp"
#include "render/textures/marble.hpp"
#include "render/textures/noise_lanes.hpp"
#include "render/textures/noise_lattice.hpp"
#include "render/textures/turbulence.hpp"
#include "render/textures/waves.hpp"
#include "render/textures/wood.hpp"
#include "tests/render/textures/noise_reference.hpp"

namespace hillray {
namespace {

struct PovRayReference {
  Point3 point;
  double turbulenceAmount;
  double noise;                // Noise(p, 2)
  Vec3 noiseVector;            // DNoise(p)
  double turbulence;           // Turbulence(p, 2)
  Vec3 turbulenceVector;       // DTurbulence(p)
  double marble, marbleIndex;  // marble_pattern(p) with turbulence t, and after the wave
  double wood, woodIndex;      // wood_pattern(p) with turbulence t, and after the wave
};

const PovRayReference povRayValues[] = {
    // (0.75, 1.25, -2.25), t = 0.25
    {{0x1.8p-1, 0x1.4p+0, -0x1.2p+1},
     0x1p-2,
     0x1.1f7b87666e62p-1,
     {0x1.8042f564302b5p-4, -0x1.3df1a8969a0acp-4, 0x1.0e1a59ef73c0bp-2},
     0x1.ef6540fa55955p-1,
     {-0x1.45fb9aa4710dfp-4, -0x1.95e2a676fe641p-3, 0x1.43b2bd5dd8225p-2},
     0x1.fbd9503e95655p-1,
     0x1.09abf05aa6acp-6,
     0x1.627613fe4de56p+1,
     0x1.d8a93c75e61cp-2},
    // (0.10000000000000001, 0.20000000000000001, 0.29999999999999999), t = 0.5
    {{0x1.999999999999ap-4, 0x1.999999999999ap-3, 0x1.3333333333333p-2},
     0x1.0000000000000p-1,
     0x1.ab346361a5e83p-2,
     {-0x1.9b2688a1f0ac6p-3, -0x1.9c912bba49373p-4, -0x1.d84ccc1ca4614p-2},
     0x1.fea422e5ce938p-1,
     {-0x1.92fbec2e6bff2p-5, -0x1.a84d1c5e00938p-3, -0x1.1c1898dfbf9a1p-1},
     0x1.328544a61a7cfp-1,
     0x1.9af576b3cb062p-1,
     0x1.41713c8399152p-2,
     0x1.41713c8399152p-1},
    // (-0.34999999999999998, 1.7, 2.2000000000000002), t = 1
    {{-0x1.6666666666666p-2, 0x1.b333333333333p+0, 0x1.199999999999ap+1},
     0x1.0000000000000p+0,
     0x1.b7ab282c10dc2p-2,
     {-0x1.6843279b273fcp-3, 0x1.ada165a9c712fp-4, 0x1.3cf4d6fb51922p-1},
     0x1.7c9b9cc3ce6c8p-1,
     {-0x1.3bd33fc745325p-2, -0x1.4a2424dcae78cp-4, 0x1.5f1ccaec7bb4fp-1},
     0x1.92d0d3213672ap-2,
     0x1.92d0d3213672ap-1,
     0x1.21293c70cac18p+0,
     0x1.0944a558f3d3p-2},
    // (3, -4, 5), t = 0.05
    {{0x1.8000000000000p+1, -0x1.0000000000000p+2, 0x1.4000000000000p+2},
     0x1.999999999999ap-5,
     0x1.68e8f39f662cbp-1,
     {0x1.8bdb7f1737543p-2, -0x1.146cfc829cfddp-3, -0x1.450d2806af46bp-3},
     0x1.6bbe4b1998e9ap+0,
     {0x1.884c91deba353p-2, -0x1.85ff972474539p-4, -0x1.57eefb2aae298p-2},
     0x1.8917f513d705dp+1,
     0x1.22df2d6a9364p-3,
     0x1.92c627142ad8ep+2,
     0x1.2c52b6ba86e3p-1},
    // (-9.9999999999999994e-12, 1.9999999999989999, -7), t = 0.3
    {{-0x1.5fd7fe1796495p-37, 0x1.fffffffffee68p+0, -0x1.c000000000000p+2},
     0x1.3333333333333p-2,
     0x1.c86dcaaf19c52p-2,
     {-0x1.23d5347a6e045p-3, -0x1.d629d84012e71p-4, -0x1.fb8800eadf645p-2},
     0x1.17339ce87c2dap+0,
     {0x1.7908c8fa01e93p-5, 0x1.06365cb517eb6p-5, -0x1.4b09dadfa53a8p-1},
     0x1.4f0abc4a02a22p-2,
     0x1.4f0abc4a02a22p-1,
     0x1.5e0422f019039p+0,
     0x1.780deca9b2f1cp-1},
    // (123.456, -654.32100000000003, 42), t = 0.5
    {{0x1.edd2f1a9fbe77p+6, -0x1.472916872b021p+9, 0x1.5000000000000p+5},
     0x1.0000000000000p-1,
     0x1.65d24ede812d6p-1,
     {0x1.7f3f6e14829e6p-2, -0x1.935428c4f9fap-3, -0x1.66d2568b1b065p-2},
     0x1.6edb82aa8b718p+0,
     {0x1.9503798689f9bp-2, -0x1.398450f1d53bcp-2, -0x1.45141505e3893p-2},
     0x1.f0b0a8af50fe5p+6,
     0x1.5ec740a66904p-2,
     0x1.4d5811e0c911ep+9,
     0x1.4642dac03525p-1},
    // (-2500.75, 10000.5, -10000.25), t = 2
    {{-0x1.3898000000000p+11, 0x1.3884000000000p+13, -0x1.3882000000000p+13},
     0x1.0000000000000p+1,
     0x1.deced27c5e3eep-2,
     {-0x1.90ed0c9107faap-4, -0x1.144c4284dfcdbp-6, -0x1.56144794ea076p-3},
     0x1.a391a1427e2d8p-1,
     {-0x1.d8943d7e0fd06p-3, -0x1.25e65b59c2e9ep-5, -0x1.f2e3c8711d798p-3},
     -0x1.38638dcbd7b04p+11,
     0x1.608a01cc7b2ap-3,
     0x1.421f9a196d215p+13,
     0x1.38fcf0184cebp-2},
    // (0.5, 0.5, 0.5), t = 0
    {{0x1.0000000000000p-1, 0x1.0000000000000p-1, 0x1.0000000000000p-1},
     0x0.0p+0,
     0x1.e47f618e9b3dp-2,
     {-0x1.627745dcae168p-4, -0x1.989ca0b516cd8p-3, 0x1.2d872d864b086p-4},
     0x1.21ad6a39cdc92p+0,
     {0x1.6799cd710c877p-4, -0x1.b9571814c9bb9p-3, 0x1.3216ea2750a7p-4},
     0x1p-1,
     0x1p+0,
     0x1.6a09e667f3bcdp-1,
     0x1.2bec333018866p-1},
    // (1234567.8899999999, -987654.321, 0.001), t = 0.7
    {{0x1.2d687e3d70a3dp+20, -0x1.e240ca45a1cacp+19, 0x1.0624dd2f1a9fcp-10},
     0x1.6666666666666p-1,
     0x1.2735c01bdc671p-1,
     {0x1.fe75f57afde46p-4, 0x1.cac718add76e6p-4, 0x1.39871f989df7ap-5},
     0x1.43a0d8008186cp+0,
     {0x1.c9083936e7ef4p-3, 0x1.d0594c47ceaf4p-3, 0x1.371ee162190f3p-4},
     0x1.2d688c6613b0ap+20,
     0x1.b7aa711b6332p-1,
     0x1.81fd9268a5fc6p+20,
     0x1.5cb63c287d1f8p-1},
};

// The same double, bit for bit, or both NaN: where a coordinate is infinite or NaN the noise
// is NaN, and which NaN (its sign) depends on the operand order the compiler picks for a
// commutative operation, not on the arithmetic; every NaN colour is quantised to 0 alike.
bool sameBitsOrBothNan(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return true;
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// The noises two corners at a time in SSE2 lanes (noise.cpp) against one corner at a time
// (noise_reference.cpp, the code they replaced): the same doubles, bit for bit, on 1.2 million
// random points of every kind.
// Random coordinates of every kind: near the origin, far out (past the lattice's period, past
// int's range), within 1e-16 to 1e-9 of integers on either side (where the cell choice and its
// tolerance decide), signed zeros, subnormals, infinities and NaN.
class NoiseCoordinates {
 public:
  explicit NoiseCoordinates(std::uint64_t seed) : random_(seed) {}

  double operator()() {
    switch (kind_(random_)) {
      case 0: return unit() * 3.0;
      case 1: return unit() * 5000.0;
      case 2: return unit() * 1e6;
      case 3: return unit() * 1e12;
      case 4: return std::round(unit() * 50.0) + unit() * std::pow(10.0, -9.0 - 7.0 * std::abs(unit()));
      case 5: return std::round(unit() * 50.0) - 1e-10 + unit() * 1e-12;
      case 6: return specials_[std::size_t(std::abs(unit()) * 12.999)];
      default: return unit() * 0.5 + 0.5;
    }
  }
  Point3 point() {
    const double x = (*this)(), y = (*this)();
    return Point3(x, y, (*this)());
  }

 private:
  double unit() { return unit_(random_); }

  std::mt19937_64 random_;
  std::uniform_real_distribution<double> unit_{-1.0, 1.0};
  std::uniform_int_distribution<int> kind_{0, 7};
  const double specials_[13] = {0.0, -0.0, 1e-310, -1e-310, std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(), std::nan(""), 4096.0,
                                -4096.0, 2147483647.5, -2147483649.5, 1e-10, -1e-10};
};

bool sameBitsOrBothNan(const Vec3& a, const Vec3& b) {
  return sameBitsOrBothNan(a.x, b.x) && sameBitsOrBothNan(a.y, b.y) && sameBitsOrBothNan(a.z, b.z);
}

TEST(NoiseTest, PairsOfCornersInSse2AreTheOneAtATimeNoiseBitForBit) {
  NoiseCoordinates coordinate(2026);
  int scalarDiffer = 0, vectorDiffer = 0;
  for (int i = 0; i < 1200000; ++i) {
    const Point3 p = coordinate.point();
    if (!sameBitsOrBothNan(latticeNoise(p), noise_reference::latticeNoise(p))) ++scalarDiffer;
    if (!sameBitsOrBothNan(latticeNoiseVector(p), noise_reference::latticeNoiseVector(p))) {
      ++vectorDiffer;
    }
  }
  EXPECT_EQ(scalarDiffer, 0);
  EXPECT_EQ(vectorDiffer, 0);
}

// The noises a point to a lane (noise_lanes.hpp), two to an SSE2 register and four to an AVX
// register, against one corner at a time (noise_reference.cpp): bit for bit on 600 000 random
// points of every kind, in runs of 1 to 9 points (each width's remainders); the vector noise
// also with its x and y alone.
TEST(NoiseLanesTest, PointsInLanesAreTheOneAtATimeNoiseBitForBit) {
  NoiseCoordinates coordinate(2027);
  const bool avx = processorHasAvx();
  if (!avx) std::printf("note: no AVX here; only the two-lane forms are checked\n");
  int differ[6] = {};  // noise two, four; vector two, four; its x and y two, four
  int points = 0;
  for (int run = 0; points < 600000; ++run) {
    const std::size_t n = 1 + run % 9;
    std::vector<Point3> p(n);
    for (Point3& q : p) q = coordinate.point();
    points += static_cast<int>(n);
    std::vector<double> noise(n);
    std::vector<Vec3> vectors(n);
    std::vector<glm::dvec2> xy(n);
    const auto count = [&](int two) {
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3 reference = noise_reference::latticeNoiseVector(p[i]);
        if (!sameBitsOrBothNan(noise[i], noise_reference::latticeNoise(p[i]))) ++differ[two];
        if (!sameBitsOrBothNan(vectors[i], reference)) ++differ[2 + two];
        if (!sameBitsOrBothNan(xy[i].x, reference.x) || !sameBitsOrBothNan(xy[i].y, reference.y)) {
          ++differ[4 + two];
        }
      }
    };
    noise_lanes::noiseTwoAtATime(p, noise);
    noise_lanes::vectorTwoAtATime(p, vectors);
    noise_lanes::vectorXYTwoAtATime(p, xy);
    count(0);
    if (!avx) continue;
    noise_lanes::noiseFourAtATime(p, noise);
    noise_lanes::vectorFourAtATime(p, vectors);
    noise_lanes::vectorXYFourAtATime(p, xy);
    count(1);
  }
  EXPECT_EQ(differ[0], 0) << "noise, two at a time";
  EXPECT_EQ(differ[1], 0) << "noise, four at a time";
  EXPECT_EQ(differ[2], 0) << "vector noise, two at a time";
  EXPECT_EQ(differ[3], 0) << "vector noise, four at a time";
  EXPECT_EQ(differ[4], 0) << "vector noise's x and y, two at a time";
  EXPECT_EQ(differ[5], 0) << "vector noise's x and y, four at a time";
}

// Turbulence with its octaves' noises in lanes (and the vector form's x and y alone) against
// the octaves' loop of one-corner noises:
// bit for bit on 200 000 random points of every kind (the octaves' points past int's range and
// overflowing to infinity among them).
TEST(NoiseLanesTest, TurbulenceIsTheOctaveLoopBitForBit) {
  NoiseCoordinates coordinate(2028);
  int differ = 0, vectorDiffer = 0;
  for (int i = 0; i < 200000; ++i) {
    Point3 p = coordinate.point();
    if (i % 97 == 0) p *= 1e307;  // octaves past the largest double
    if (!sameBitsOrBothNan(turbulence(p), noise_reference::turbulence(p))) ++differ;
    const Vec3 reference = noise_reference::turbulenceVector(p);
    const glm::dvec2 xy = turbulenceVectorXY(p);
    if (!sameBitsOrBothNan(turbulenceVector(p), reference) ||
        !sameBitsOrBothNan(xy.x, reference.x) || !sameBitsOrBothNan(xy.y, reference.y)) {
      ++vectorDiffer;
    }
  }
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(vectorDiffer, 0);
}

// Fours of points in one cell of the lattice's period (the form whose corners' table entries
// are broadcast to the four lanes): random cells, each lane a random offset in it or a whole
// period (4096 cells) away, the cell's sides themselves, coordinates a hair below an integer
// (POV-Ray's tolerance moves them to the cell above) and negative ones; and fours three of
// whose points share a cell. Against the one-corner reference, bit for bit.
TEST(NoiseLanesTest, FourPointsInOneCellAreTheOneAtATimeNoiseBitForBit) {
  if (!processorHasAvx()) GTEST_SKIP() << "the four-lane forms need AVX";
  std::mt19937_64 random(2029);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> cell(-3000, 3000);
  int differ[3] = {};
  int fours = 0;
  for (int i = 0; i < 100000; ++i) {
    const Point3 corner(cell(random), cell(random), cell(random));
    std::vector<Point3> p(4);
    for (std::size_t lane = 0; lane < 4; ++lane) {
      Point3 offset(unit(random), unit(random), unit(random));
      if (i % 5 == 1) offset = Point3(unit(random) < 0.5 ? 0.0 : 1e-11, 0.0, unit(random) * 1e-12);
      if (i % 5 == 2) offset = Point3(unit(random), -1e-11 * unit(random), unit(random));
      p[lane] = corner + offset;
      if (i % 7 == 3 && lane == 2) p[lane].x += noiseHashPeriod;
      if (i % 11 == 4 && lane == 1) p[lane].z -= noiseHashPeriod;
    }
    if (i % 13 == 5) p[3][std::size_t(i % 3)] += 1.0;  // three share a cell
    ++fours;
    std::vector<double> noise(4);
    std::vector<Vec3> vectors(4);
    std::vector<glm::dvec2> xy(4);
    noise_lanes::noiseFourAtATime(p, noise);
    noise_lanes::vectorFourAtATime(p, vectors);
    noise_lanes::vectorXYFourAtATime(p, xy);
    for (std::size_t lane = 0; lane < 4; ++lane) {
      const Vec3 reference = noise_reference::latticeNoiseVector(p[lane]);
      if (!sameBitsOrBothNan(noise[lane], noise_reference::latticeNoise(p[lane]))) ++differ[0];
      if (!sameBitsOrBothNan(vectors[lane], reference)) ++differ[1];
      if (!sameBitsOrBothNan(xy[lane].x, reference.x) || !sameBitsOrBothNan(xy[lane].y, reference.y)) ++differ[2];
    }
  }
  EXPECT_EQ(differ[0], 0) << "noise";
  EXPECT_EQ(differ[1], 0) << "vector noise";
  EXPECT_EQ(differ[2], 0) << "vector noise's x and y";
}

// Turbulence for several points at once (a packet's hits: runs of 1 to 20 points close
// together, and scattered ones of every kind) against turbulence(p) and turbulenceVectorXY(p)
// one point at a time, bit for bit.
TEST(NoiseLanesTest, TurbulenceOfPointsTogetherIsEachPointsOwnBitForBit) {
  NoiseCoordinates coordinate(2030);
  std::mt19937_64 random(2031);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int differ = 0, vectorDiffer = 0, points = 0;
  for (int run = 0; points < 200000; ++run) {
    const std::size_t n = 1 + std::size_t(run) % 20;
    std::vector<Point3> p(n);
    const Point3 centre = run % 3 == 0 ? coordinate.point() : Point3(5.0 * unit(random), 5.0 * unit(random), 5.0 * unit(random));
    const double spread = run % 4 == 0 ? 0.5 : 0.02;
    for (Point3& q : p) q = run % 3 == 0 ? coordinate.point() : centre + spread * Vec3(unit(random), unit(random), unit(random));
    points += int(n);
    std::vector<double> values(n);
    std::vector<glm::dvec2> displacements(n);
    turbulenceAtPoints(p, values);
    turbulenceVectorXYAtPoints(p, displacements);
    for (std::size_t i = 0; i < n; ++i) {
      if (!sameBitsOrBothNan(values[i], turbulence(p[i]))) ++differ;
      const glm::dvec2 alone = turbulenceVectorXY(p[i]);
      if (!sameBitsOrBothNan(displacements[i].x, alone.x) || !sameBitsOrBothNan(displacements[i].y, alone.y)) {
        ++vectorDiffer;
      }
    }
  }
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(vectorDiffer, 0);
}

// The octave forms (points as lanes by axis, scaled by the octave's frequency or not), every
// width the processor has, against the one-corner reference at each scaled point: runs of 1 to
// 16 points close together or of every kind, frequencies 1 to 2^40 (and past the largest
// double's reach).
TEST(NoiseLanesTest, OctavesOfPointLanesAreTheOneAtATimeNoiseBitForBit) {
  NoiseCoordinates coordinate(2032);
  std::mt19937_64 random(2033);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int widths = processorHasAvx512() ? 3 : processorHasAvx() ? 2 : 1;
  if (widths < 3) std::printf("note: no AVX-512 here; the eight-lane forms are not checked\n");
  int differ[2][3] = {};  // [noise, vector's x and y][two, four, eight]
  for (int run = 0; run < 20000; ++run) {
    const std::size_t n = 1 + std::size_t(run) % 16;
    std::vector<Point3> p(n);
    const Point3 centre(4.0 * unit(random), 4.0 * unit(random), 4.0 * unit(random));
    for (Point3& q : p) q = run % 3 == 0 ? coordinate.point() : centre + 0.01 * Vec3(unit(random), unit(random), unit(random));
    PointLanes lanes;
    lanes.set(p);
    const bool scaled = run % 5 != 0;
    const double frequency = std::ldexp(1.0, run % 7 == 6 ? 1020 : (run % 41));
    alignas(32) double noise[3][PointLanes::capacity];
    glm::dvec2 xy[3][PointLanes::capacity];
    noise_lanes::noiseOfLanesTwoAtATime(lanes, scaled, frequency, noise[0]);
    noise_lanes::vectorXYOfLanesTwoAtATime(lanes, scaled, frequency, xy[0]);
    if (widths > 1) {
      noise_lanes::noiseOfLanesFourAtATime(lanes, scaled, frequency, noise[1]);
      noise_lanes::vectorXYOfLanesFourAtATime(lanes, scaled, frequency, xy[1]);
    }
    if (widths > 2) {
      noise_lanes::noiseOfLanesEightAtATime(lanes, scaled, frequency, noise[2]);
      noise_lanes::vectorXYOfLanesEightAtATime(lanes, scaled, frequency, xy[2]);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Point3 q = scaled ? p[i] * frequency : p[i];
      const double reference = noise_reference::latticeNoise(q);
      const Vec3 vector = noise_reference::latticeNoiseVector(q);
      for (int width = 0; width < widths; ++width) {
        if (!sameBitsOrBothNan(noise[width][i], reference)) ++differ[0][width];
        if (!sameBitsOrBothNan(xy[width][i].x, vector.x) || !sameBitsOrBothNan(xy[width][i].y, vector.y)) {
          ++differ[1][width];
        }
      }
    }
  }
  const char* names[3] = {"two", "four", "eight"};
  for (int width = 0; width < 3; ++width) {
    EXPECT_EQ(differ[0][width], 0) << "noise, " << names[width] << " at a time";
    EXPECT_EQ(differ[1][width], 0) << "vector's x and y, " << names[width] << " at a time";
  }
}

// Eights of points whose two fours (lanes 0-3, 4-7) each lie in one cell of the lattice's
// period, the form whose corners' table entries are spread over each half's lanes: random
// cells for each half (the same one for both, or neighbours, at times), each lane a random
// offset in it or a whole period away, the cell's sides themselves, coordinates a hair below
// an integer and negative ones; and eights one of whose lanes leaves its half's cell (taken
// lane by lane). In runs of 5 to 8 points (the lanes past them copy lane 0, so a short run's
// second half is not in one cell). Against the one-corner reference, bit for bit.
TEST(NoiseLanesTest, EightPointsInTwoCellsAreTheOneAtATimeNoiseBitForBit) {
  if (!processorHasAvx512()) GTEST_SKIP() << "the eight-lane forms need AVX-512";
  std::mt19937_64 random(2034);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> cell(-3000, 3000);
  int differ[2] = {};
  for (int i = 0; i < 100000; ++i) {
    const std::size_t n = i % 4 == 0 ? 5 + std::size_t(i / 4) % 4 : 8;
    Point3 corners[2] = {Point3(cell(random), cell(random), cell(random)), Point3(0.0)};
    corners[1] = i % 6 == 0 ? corners[0] : i % 6 == 1 ? corners[0] + Vec3(0.0, 1.0, 0.0)
                                                      : Point3(cell(random), cell(random), cell(random));
    std::vector<Point3> p(n);
    for (std::size_t lane = 0; lane < n; ++lane) {
      Point3 offset(unit(random), unit(random), unit(random));
      if (i % 5 == 1) offset = Point3(unit(random) < 0.5 ? 0.0 : 1e-11, 0.0, unit(random) * 1e-12);
      if (i % 5 == 2) offset = Point3(unit(random), -1e-11 * unit(random), unit(random));
      p[lane] = corners[lane / 4] + offset;
      if (i % 7 == 3 && lane == 6) p[lane].x += noiseHashPeriod;
      if (i % 11 == 4 && lane == 1) p[lane].z -= noiseHashPeriod;
    }
    if (i % 13 == 5) p[std::size_t(i) % n][std::size_t(i % 3)] += 1.0;  // one lane leaves its cell
    PointLanes lanes;
    lanes.set(p);
    const bool scaled = i % 3 == 0;  // an octave's doubling keeps the halves' cells apart or not
    alignas(32) double noise[PointLanes::capacity];
    glm::dvec2 xy[PointLanes::capacity];
    noise_lanes::noiseOfLanesEightAtATime(lanes, scaled, 2.0, noise);
    noise_lanes::vectorXYOfLanesEightAtATime(lanes, scaled, 2.0, xy);
    for (std::size_t lane = 0; lane < n; ++lane) {
      const Point3 q = scaled ? p[lane] * 2.0 : p[lane];
      const Vec3 reference = noise_reference::latticeNoiseVector(q);
      if (!sameBitsOrBothNan(noise[lane], noise_reference::latticeNoise(q))) ++differ[0];
      if (!sameBitsOrBothNan(xy[lane].x, reference.x) || !sameBitsOrBothNan(xy[lane].y, reference.y)) ++differ[1];
    }
  }
  EXPECT_EQ(differ[0], 0) << "noise";
  EXPECT_EQ(differ[1], 0) << "vector noise's x and y";
}

TEST(NoiseTest, LatticeNoiseIsPovRaysToTheLastBit) {
  for (const PovRayReference& r : povRayValues) {
    SCOPED_TRACE(testing::Message()
                 << "p = (" << r.point.x << ", " << r.point.y << ", " << r.point.z << ")");
    EXPECT_EQ(latticeNoise(r.point), r.noise);
    EXPECT_EQ(latticeNoiseVector(r.point), r.noiseVector);
  }
}

TEST(NoiseTest, TurbulenceIsPovRaysToTheLastBit) {
  for (const PovRayReference& r : povRayValues) {
    SCOPED_TRACE(testing::Message()
                 << "p = (" << r.point.x << ", " << r.point.y << ", " << r.point.z << ")");
    EXPECT_EQ(turbulence(r.point), r.turbulence);
    EXPECT_EQ(turbulenceVector(r.point), r.turbulenceVector);
  }
}

TEST(NoiseTest, WoodAndMarblePatternsArePovRaysToTheLastBit) {
  for (const PovRayReference& r : povRayValues) {
    SCOPED_TRACE(testing::Message() << "p = (" << r.point.x << ", " << r.point.y << ", "
                                    << r.point.z << "), t = " << r.turbulenceAmount);
    const double marble = Marble::bands(r.point, r.turbulenceAmount);
    const double wood = Wood::rings(r.point, r.turbulenceAmount);
    EXPECT_EQ(marble, r.marble);
    EXPECT_EQ(colourMapIndex(marble), r.marbleIndex);
    EXPECT_EQ(wood, r.wood);
    EXPECT_EQ(colourMapIndex(wood), r.woodIndex);
  }
}

TEST(NoiseTest, HashIsPovRaysPermutationStoredTwice) {
  // Entries printed by the same program from POV-Ray's InitTextureTable.
  EXPECT_EQ(noiseHash[0], 2291);
  EXPECT_EQ(noiseHash[1], 2574);
  EXPECT_EQ(noiseHash[2], 3654);
  EXPECT_EQ(noiseHash[3], 1557);
  EXPECT_EQ(noiseHash[4095], 3088);
  std::array<bool, noiseHashPeriod> seen{};
  for (int i = 0; i < noiseHashPeriod; ++i) {
    ASSERT_LT(noiseHash[i], noiseHashPeriod);
    EXPECT_FALSE(seen[noiseHash[i]]) << "entry " << i << " repeats " << noiseHash[i];
    seen[noiseHash[i]] = true;
    EXPECT_EQ(noiseHash[noiseHashPeriod + i], noiseHash[i]);
  }
}

TEST(NoiseTest, NoiseIsInTheUnitIntervalAndContinuousAcrossCells) {
  for (int i = 0; i < 2000; ++i) {
    const Point3 p(0.37 * i - 300.0, 0.011 * i * i - 17.0, std::sin(0.1 * i) * 40.0);
    const double n = latticeNoise(p);
    EXPECT_GE(n, 0.0);
    EXPECT_LE(n, 1.0);
  }
  // Either side of a lattice plane, and of the plane x = 0 where POV-Ray's floor changes form,
  // the values meet.
  for (double x : {0.0, 1.0, -1.0, 17.0, -4096.0}) {
    const Point3 below(std::nextafter(x, -1e9) - 1e-9, 0.3, 0.6);
    const Point3 above(x + 1e-9, 0.3, 0.6);
    EXPECT_NEAR(latticeNoise(below), latticeNoise(above), 1e-8) << "x = " << x;
    EXPECT_LT(glm::length(latticeNoiseVector(below) - latticeNoiseVector(above)), 1e-8)
        << "x = " << x;
  }
}

TEST(NoiseTest, LatticeRepeatsEvery4096Cells) {
  const Point3 p(0.25, 0.5, 0.75);
  for (const Vec3& shift : {Vec3(4096, 0, 0), Vec3(0, -4096, 0), Vec3(0, 0, 8192)}) {
    EXPECT_NEAR(latticeNoise(p + shift), latticeNoise(p), 1e-12);
  }
  EXPECT_GT(std::abs(latticeNoise(p + Vec3(1, 0, 0)) - latticeNoise(p)), 1e-3);
}

TEST(WavesTest, TriangleWaveAndCycloidal) {
  EXPECT_EQ(triangleWave(0.0), 0.0);
  EXPECT_EQ(triangleWave(0.25), 0.5);
  EXPECT_EQ(triangleWave(0.5), 1.0);
  EXPECT_EQ(triangleWave(0.75), 0.5);
  EXPECT_EQ(triangleWave(1.25), 0.5);
  EXPECT_EQ(triangleWave(-0.25), 0.5);
  EXPECT_NEAR(cycloidal(0.25), 1.0, 1e-15);
  EXPECT_NEAR(cycloidal(-0.25), -1.0, 1e-15);
  EXPECT_NEAR(cycloidal(3.125), std::sin(0.25 * M_PI), 1e-15);
  EXPECT_EQ(cycloidal(0.0), 0.0);
}

// The fold without the library call below the modulus is fmod's own value, bit for bit: on
// random values of every size, either side of the modulus, signed zeros, subnormals,
// infinities and NaN.
TEST(WavesTest, FoldIsFmodBitForBit) {
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double modulus = 1.00001;
  std::vector<double> values = {0.0, -0.0, 1e-310, -1e-310, modulus, -modulus,
                                std::nextafter(modulus, 0.0), -std::nextafter(modulus, 0.0),
                                std::nextafter(modulus, 2.0), std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(), std::nan("")};
  for (int i = 0; i < 300000; ++i) {
    values.push_back(unit(random) * std::pow(10.0, 6.0 * unit(random)));
    values.push_back(modulus * (1.0 + unit(random) * 1e-12));
  }
  int differ = 0;
  for (double v : values) {
    if (!sameBitsOrBothNan(foldedPatternValue(v), std::fmod(v, modulus))) ++differ;
  }
  EXPECT_EQ(differ, 0);
}

// The colour map's index four values to an AVX register against colourMapIndex value by
// value, bit for bit: runs of 1 to 9 values of every kind (within the fold's modulus and past
// it, negative, +-0, NaN, infinite, on and a rounding off 0.5, integers and the modulus).
TEST(WavesTest, ColourMapIndicesInLanesAreEachValuesOwnBitForBit) {
  if (!processorHasAvx()) GTEST_SKIP() << "the four-lane form needs AVX";
  std::mt19937_64 random(91);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double specials[] = {0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 1.00001, -1.00001, std::nextafter(0.5, 0.0),
                             std::nextafter(-0.5, 0.0), std::nextafter(1.00001, 0.0), std::nextafter(-1.00001, 0.0),
                             1e-300, -1e-300, std::numeric_limits<double>::infinity(), std::nan(""), 0.999999999};
  int differ = 0;
  for (int run = 0; run < 200000; ++run) {
    const std::size_t n = 1 + std::size_t(run) % 9;
    std::vector<double> values(n), indices(n);
    for (double& v : values) {
      switch (random() % 5) {
        case 0: v = specials[random() % std::size(specials)]; break;
        case 1: v = 30.0 * unit(random); break;
        default: v = unit(random); break;
      }
    }
    waves::colourMapIndicesFourAtATime(values, indices);
    for (std::size_t i = 0; i < n; ++i) {
      const double alone = colourMapIndex(values[i]);
      if (std::bit_cast<std::uint64_t>(alone) != std::bit_cast<std::uint64_t>(indices[i]) &&
          !(std::isnan(alone) && std::isnan(indices[i]))) {
        ++differ;
      }
    }
  }
  EXPECT_EQ(differ, 0);
}

// The colour map's index eight values to an AVX-512 register, its fold's fmod made in the
// lanes, against colourMapIndex value by value (which calls fmod past the modulus), bit for
// bit: runs of 1 to 17 values of every kind, above all next to multiples of the modulus (where
// the rounded quotient truncates one too high), from small ones to 2^52 (the lanes' bound) and
// past it, of either sign, and the specials of the four-lane test.
TEST(WavesTest, ColourMapIndicesEightInLanesAreEachValuesOwnBitForBit) {
  if (!processorHasAvx512()) GTEST_SKIP() << "the eight-lane form needs AVX-512";
  std::mt19937_64 random(92);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double modulus = 1.00001;
  const double specials[] = {0.0, -0.0, 0.5, -0.5, 1.0, -1.0, modulus, -modulus, 2 * modulus, -3 * modulus,
                             std::nextafter(modulus, 0.0), std::nextafter(-modulus, 0.0), 1e-300, -1e-310,
                             0x1p52, -0x1p52, std::nextafter(0x1p52, 0.0), 1e300,
                             std::numeric_limits<double>::infinity(), std::nan(""), 0.999999999};
  int differ = 0, nearMultiples = 0;
  for (int run = 0; run < 200000; ++run) {
    const std::size_t n = 1 + std::size_t(run) % 17;
    std::vector<double> values(n), indices(n);
    for (double& v : values) {
      switch (random() % 6) {
        case 0: v = specials[random() % std::size(specials)]; break;
        case 1: v = 30.0 * unit(random); break;
        case 2: v = unit(random); break;
        default: {  // within a few ulps of k times the modulus, k up to 2^(0..52)
          const double k = std::floor(std::ldexp(std::abs(unit(random)), int(random() % 53)));
          v = k * modulus;
          for (int step = int(random() % 7) - 3; step != 0; step += step > 0 ? -1 : 1) {
            v = std::nextafter(v, step > 0 ? 1e308 : -1e308);
          }
          if (random() % 2 == 0) v = -v;
          ++nearMultiples;
        }
      }
    }
    waves::colourMapIndicesEightAtATime(values, indices);
    for (std::size_t i = 0; i < n; ++i) {
      if (!sameBitsOrBothNan(indices[i], colourMapIndex(values[i]))) ++differ;
    }
  }
  EXPECT_GT(nearMultiples, 500000);
  EXPECT_EQ(differ, 0);
}

TEST(WavesTest, ColourMapIndexRisesAndFallsOverEachUnit) {
  EXPECT_EQ(colourMapIndex(0.0), 0.0);
  EXPECT_EQ(colourMapIndex(0.25), 0.5);
  EXPECT_EQ(colourMapIndex(0.5), 1.0);
  EXPECT_NEAR(colourMapIndex(2.75), 0.5, 1e-4);   // the fold's modulus is 1.00001
  EXPECT_NEAR(colourMapIndex(-0.25), 0.5, 1e-4);  // negative values fold into [0, 1)
  for (int i = -400; i <= 400; ++i) {
    const double index = colourMapIndex(i * 0.0137);
    EXPECT_GE(index, 0.0);
    EXPECT_LE(index, 1.0);
  }
}

TEST(NoisePatternTest, ParametersByCount) {
  const NoisePatternParameters defaults{Vec3(0.25), 0.05};
  using P = NoisePatternParameters;
  EXPECT_EQ(P::fromParameters({}, defaults).scale, Vec3(0.25));
  EXPECT_EQ(P::fromParameters({0.5}, defaults).scale, Vec3(0.5));
  EXPECT_EQ(P::fromParameters({0.5}, defaults).turbulence, 0.05);
  EXPECT_EQ(P::fromParameters({0.5, 0.2}, defaults).turbulence, 0.2);
  EXPECT_EQ(P::fromParameters({1, 2, 3}, defaults).scale, Vec3(1, 2, 3));
  EXPECT_EQ(P::fromParameters({1, 2, 3, 0}, defaults).turbulence, 0.0);
  // Lists of another form give the defaults, with a reason for the warning.
  EXPECT_EQ(P::fromParameters({1, 2, 3, 4, 5}, defaults).scale, Vec3(0.25));
  EXPECT_EQ(P::fromParameters({-1, 0.1}, defaults).turbulence, 0.05);
  EXPECT_FALSE(P::parametersProblem({1, 2, 3, 0.5}));
  EXPECT_EQ(P::parametersProblem({1, 2, 3, 4, 5}).value_or(""),
            "it reads 0 to 4 numbers (s | s t | sx sy sz | sx sy sz t), not 5");
  EXPECT_EQ(P::parametersProblem({0}).value_or(""), "scale 0 is not a positive number");
  EXPECT_EQ(P::parametersProblem({1, -0.5}).value_or(""), "turbulence -0.5 is not a number >= 0");
}

TEST(NoisePatternTest, WoodRingsAroundZInTheScaledObjectSpace) {
  // Without turbulence the wood is the triangle wave of the distance from the z axis, in units
  // of the scale: rings every 0.25 by default.
  const Wood plain = Wood::fromParameters({0.25, 0.0});
  EXPECT_EQ(plain.value({0.0, 0.0, 0.7}), 0.0);
  EXPECT_NEAR(plain.value({0.125, 0.0, -3.0}), 1.0, 1e-12);
  EXPECT_NEAR(plain.value({0.0, 0.0625, 0.0}), 0.5, 1e-12);
  EXPECT_NEAR(plain.value({0.06, 0.08, 5.0}), plain.value({0.1, 0.0, -5.0}), 1e-12);
  // A per-axis scale stretches the rings into ellipses.
  const Wood oval = Wood::fromParameters({0.5, 0.25, 1.0, 0.0});
  EXPECT_NEAR(oval.value({0.25, 0.0, 0.0}), oval.value({0.0, 0.125, 0.0}), 1e-12);
  // The defaults: several rings between the axis and a unit sphere's rim.
  const Wood wood = Wood::fromParameters({});
  EXPECT_EQ(wood.parameters.scale, Vec3(0.25));
  EXPECT_EQ(wood.parameters.turbulence, 0.05);
  int crossings = 0;
  for (int i = 1; i <= 1000; ++i) {
    const double a = wood.value({0.001 * (i - 1), 0.0, 0.3}), b = wood.value({0.001 * i, 0.0, 0.3});
    if ((a - 0.5) * (b - 0.5) < 0.0) ++crossings;
  }
  EXPECT_GE(crossings, 6);  // each ring crosses the middle value twice
}

TEST(NoisePatternTest, MarbleBandsAcrossXInTheScaledObjectSpace) {
  const Marble plain = Marble::fromParameters({0.5, 0.0});
  EXPECT_EQ(plain.value({0.0, 0.3, 0.3}), 0.0);
  EXPECT_NEAR(plain.value({0.25, -2.0, 7.0}), 1.0, 1e-12);
  EXPECT_NEAR(plain.value({0.125, 0.0, 0.0}), 0.5, 1e-12);
  const Marble marble = Marble::fromParameters({});
  EXPECT_EQ(marble.parameters.scale, Vec3(0.5));
  EXPECT_EQ(marble.parameters.turbulence, 0.5);
  // Turbulence moves the bands: along y (where the plain bands are constant) the value varies.
  double lowest = 1.0, highest = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double v = marble.value({0.1, 0.01 * i, 0.2});
    lowest = std::min(lowest, v);
    highest = std::max(highest, v);
  }
  EXPECT_GT(highest - lowest, 0.3);
}

}  // namespace
}  // namespace hillray
