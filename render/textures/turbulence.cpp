#include "render/textures/turbulence.hpp"

#include <algorithm>
#include <array>

#include "render/textures/noise_lanes.hpp"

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
    // turbulence's sum, point by point.
    for (std::size_t i = 0; i < n; ++i) {
      double value = std::clamp(centred(noise[0][i]), 0.0, 1.0);
      double weight = turbulenceOmega;
      for (int octave = 1; octave < turbulenceOctaves; ++octave) {
        value += weight * centred(noise[octave][i]);
        weight *= turbulenceOmega;
      }
      values[first + i] = value;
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
    for (std::size_t i = 0; i < n; ++i) {
      glm::dvec2 value = noise[0][i];
      double weight = turbulenceOmega;
      for (int octave = 1; octave < turbulenceOctaves; ++octave) {
        value += weight * noise[octave][i];
        weight *= turbulenceOmega;
      }
      values[first + i] = value;
    }
  }
}

}  // namespace hillray
