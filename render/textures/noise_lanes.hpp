#pragma once
// The lattice noises of render/textures/noise.hpp at several points at once: each point in a
// lane of its own, four to an AVX register where the processor has AVX (chosen at run time,
// render/cpu_features.hpp), two to an SSE2 register otherwise; the octave forms below eight
// to an AVX-512 register where the processor has that. Turbulence
// (render/textures/turbulence.hpp) takes its six octaves' noises this way.
//
// Each lane does the single point's arithmetic (latticeNoise, latticeNoiseVector), the same
// multiplications and additions of the same doubles in the same order, its eight corners
// summed in POV-Ray's order; SIMD arithmetic on doubles rounds as scalar arithmetic does and
// no operation is fused (render/CMakeLists.txt builds the noise without contraction), so every
// value is the single point's to the last bit. What the lanes save is the per-point work that
// did not vectorise across a point's corners: the cell and the smooth weights along each axis,
// and the sums' lane-by-lane extraction.

#include <span>

#include "render/geometry.hpp"

namespace hillray {

// noise[i] = latticeNoise(points[i]) and vectors[i] = latticeNoiseVector(points[i]), bit for
// bit; the spans have the same length (any).
void latticeNoiseAtPoints(std::span<const Point3> points, std::span<double> noise);
void latticeNoiseVectorAtPoints(std::span<const Point3> points, std::span<Vec3> vectors);
// The vector noise's x and y components alone, bit for bit latticeNoiseVector's (each
// component is a sum of its own), without the work of z: wood's displacement uses no other.
void latticeNoiseVectorXYAtPoints(std::span<const Point3> points, std::span<glm::dvec2> vectors);

// Up to `capacity` points a point to a lane, by axis (the octave forms below read them four at
// a time: the lanes past count, to the next multiple of four, are set to copy lane 0).
struct PointLanes {
  static constexpr std::size_t capacity = 16;
  alignas(32) double x[capacity];
  alignas(32) double y[capacity];
  alignas(32) double z[capacity];
  std::size_t count = 0;

  void set(std::span<const Point3> points);  // count = points.size() <= capacity
};

// noise[i] = latticeNoise(q_i) and vectors[i] = latticeNoiseVector(q_i)'s x and y, bit for bit,
// for i < points.count, where q_i is point i times `frequency` (Point3 * double), or point i
// itself when `scaled` is false: turbulence's octaves. The outputs have room for
// points.count rounded up to a multiple of four.
void latticeNoiseOfLanes(const PointLanes& points, bool scaled, double frequency, double* noise);
void latticeNoiseVectorXYOfLanes(const PointLanes& points, bool scaled, double frequency,
                                 glm::dvec2* vectors);

// The widths on their own, for the tests (the four-lane forms need a processor with AVX, the
// eight-lane ones AVX-512).
namespace noise_lanes {
void noiseTwoAtATime(std::span<const Point3> points, std::span<double> noise);
void noiseFourAtATime(std::span<const Point3> points, std::span<double> noise);
void vectorTwoAtATime(std::span<const Point3> points, std::span<Vec3> vectors);
void vectorFourAtATime(std::span<const Point3> points, std::span<Vec3> vectors);
void vectorXYTwoAtATime(std::span<const Point3> points, std::span<glm::dvec2> vectors);
void vectorXYFourAtATime(std::span<const Point3> points, std::span<glm::dvec2> vectors);
void noiseOfLanesTwoAtATime(const PointLanes& points, bool scaled, double frequency, double* noise);
void noiseOfLanesFourAtATime(const PointLanes& points, bool scaled, double frequency, double* noise);
void vectorXYOfLanesTwoAtATime(const PointLanes& points, bool scaled, double frequency, glm::dvec2* vectors);
void vectorXYOfLanesFourAtATime(const PointLanes& points, bool scaled, double frequency, glm::dvec2* vectors);
// Eight to an AVX-512 register (the octave forms alone: a packet's sixteen hits are two eights).
void noiseOfLanesEightAtATime(const PointLanes& points, bool scaled, double frequency, double* noise);
void vectorXYOfLanesEightAtATime(const PointLanes& points, bool scaled, double frequency, glm::dvec2* vectors);
}  // namespace noise_lanes

}  // namespace hillray
