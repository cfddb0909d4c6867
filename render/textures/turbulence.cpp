#include "render/textures/turbulence.hpp"

#include <algorithm>
#include <array>

#include "render/textures/noise_lanes.hpp"

#include <emmintrin.h>

namespace hillray {
namespace {

// The octaves' points, lambda^i p (i = 0 ... octaves - 1), the frequency made as POV-Ray makes
// it (a product of lambdas, exact powers of two here).
std::array<Point3, turbulenceOctaves> octavePoints(const Point3& p) {
  std::array<Point3, turbulenceOctaves> points;
  points[0] = p;
  double frequency = turbulenceLambda;
  for (int octave = 1; octave < turbulenceOctaves; ++octave) {
    points[octave] = p * frequency;
    frequency *= turbulenceLambda;
  }
  return points;
}

// noise_generator 2 centres its noise for turbulence as 2 n - 0.5 (POV-Ray's constants).
double centred(double noise) { return 2.0 * noise - 0.5; }

}  // namespace

// The octaves' noises are independent of one another: they are taken at once, a point to a
// lane (render/textures/noise_lanes.hpp), then summed in POV-Ray's order.
double turbulence(const Point3& p) {
  const std::array<Point3, turbulenceOctaves> points = octavePoints(p);
  std::array<double, turbulenceOctaves> noise;
  latticeNoiseAtPoints(points, noise);
  double value = std::clamp(centred(noise[0]), 0.0, 1.0);
  double weight = turbulenceOmega;
  for (int octave = 1; octave < turbulenceOctaves; ++octave) {
    value += weight * centred(noise[octave]);
    weight *= turbulenceOmega;
  }
  return value;
}

Vec3 turbulenceVector(const Point3& p) {
  const std::array<Point3, turbulenceOctaves> points = octavePoints(p);
  std::array<Vec3, turbulenceOctaves> noise;
  latticeNoiseVectorAtPoints(points, noise);
  Vec3 value = noise[0];
  double weight = turbulenceOmega;
  for (int octave = 1; octave < turbulenceOctaves; ++octave) {
    value += weight * noise[octave];
    weight *= turbulenceOmega;
  }
  return value;
}

glm::dvec2 turbulenceVectorXY(const Point3& p) {
  const std::array<Point3, turbulenceOctaves> points = octavePoints(p);
  std::array<glm::dvec2, turbulenceOctaves> noise;
  latticeNoiseVectorXYAtPoints(points, noise);
  glm::dvec2 value = noise[0];
  double weight = turbulenceOmega;
  for (int octave = 1; octave < turbulenceOctaves; ++octave) {
    value += weight * noise[octave];
    weight *= turbulenceOmega;
  }
  return value;
}

// The octaves' points lambda^i p as octavePoints makes them: p itself, then p times each
// frequency (PointLanes scales the lanes as Point3 * double does).
void turbulenceAtPoints(std::span<const Point3> points, std::span<double> values) {
  for (std::size_t first = 0; first < points.size(); first += PointLanes::capacity) {
    const std::size_t n = std::min(PointLanes::capacity, points.size() - first);
    PointLanes lanes;
    lanes.set(points.subspan(first, n));
    alignas(32) double noise[turbulenceOctaves][PointLanes::capacity];
    double frequency = turbulenceLambda;
    latticeNoiseOfLanes(lanes, false, 1.0, noise[0]);
    for (int octave = 1; octave < turbulenceOctaves; ++octave) {
      latticeNoiseOfLanes(lanes, true, frequency, noise[octave]);
      frequency *= turbulenceLambda;
    }
    // turbulence's sum, two points at a time in SSE2 lanes: the same operations in the same
    // order (centred's 2 n - 0.5; std::clamp(v, 0, 1) as max(0, v) then min(1, v), which
    // return v for a NaN v and for v = -0, as clamp does).
    for (std::size_t i = 0; i < n; i += 2) {
      const auto centredPair = [&](int octave) {
        return _mm_sub_pd(_mm_mul_pd(_mm_set1_pd(2.0), _mm_load_pd(&noise[octave][i])), _mm_set1_pd(0.5));
      };
      __m128d value = _mm_min_pd(_mm_set1_pd(1.0), _mm_max_pd(_mm_setzero_pd(), centredPair(0)));
      double weight = turbulenceOmega;
      for (int octave = 1; octave < turbulenceOctaves; ++octave) {
        value = _mm_add_pd(value, _mm_mul_pd(_mm_set1_pd(weight), centredPair(octave)));
        weight *= turbulenceOmega;
      }
      alignas(16) double pair[2];
      _mm_store_pd(pair, value);
      values[first + i] = pair[0];
      if (i + 1 < n) values[first + i + 1] = pair[1];
    }
  }
}

void turbulenceVectorXYAtPoints(std::span<const Point3> points, std::span<glm::dvec2> values) {
  for (std::size_t first = 0; first < points.size(); first += PointLanes::capacity) {
    const std::size_t n = std::min(PointLanes::capacity, points.size() - first);
    PointLanes lanes;
    lanes.set(points.subspan(first, n));
    glm::dvec2 noise[turbulenceOctaves][PointLanes::capacity];
    double frequency = turbulenceLambda;
    latticeNoiseVectorXYOfLanes(lanes, false, 1.0, noise[0]);
    for (int octave = 1; octave < turbulenceOctaves; ++octave) {
      latticeNoiseVectorXYOfLanes(lanes, true, frequency, noise[octave]);
      frequency *= turbulenceLambda;
    }
    // The sum, x and y of a point in the two lanes of an SSE2 register (glm's operations).
    for (std::size_t i = 0; i < n; ++i) {
      __m128d value = _mm_loadu_pd(&noise[0][i].x);
      double weight = turbulenceOmega;
      for (int octave = 1; octave < turbulenceOctaves; ++octave) {
        value = _mm_add_pd(value, _mm_mul_pd(_mm_set1_pd(weight), _mm_loadu_pd(&noise[octave][i].x)));
        weight *= turbulenceOmega;
      }
      _mm_storeu_pd(&values[first + i].x, value);
    }
  }
}

}  // namespace hillray
