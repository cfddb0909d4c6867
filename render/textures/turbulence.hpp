#pragma once
// POV-Ray 3.7's turbulence: the lattice noise (render/textures/noise.hpp) summed over octaves,
// each at `lambda` times the frequency and `omega` times the weight of the one before, as
// POV-Ray 3.7.0.10 computes them (source/backend/texture/texture.cpp, Turbulence and
// DTurbulence), with POV-Ray's defaults, the only values hillray uses: 6 octaves, omega 0.5,
// lambda 2 (exported as such, povray/pov_material.cpp).
//
// * turbulence(p), for `noise_generator 2`: clamp(2 n(p) - 0.5, 0, 1) for the first octave,
//   plus omega^i (2 n(lambda^i p) - 0.5) for the others, unclamped (n = latticeNoise). Roughly
//   in [0, 2]. `marble` adds turbulence times its amount to x.
// * turbulenceVector(p): the same sum of the vector noise, sum of omega^i N(lambda^i p)
//   (N = latticeNoiseVector). `wood` displaces its point by it.
//
// The octaves' noises are taken at once, a point to a lane (render/textures/noise_lanes.hpp),
// the same values as one call after another, then summed in POV-Ray's order.

#include <span>

#include "render/geometry.hpp"

namespace hillray {

inline constexpr int turbulenceOctaves = 6;
inline constexpr double turbulenceOmega = 0.5;
inline constexpr double turbulenceLambda = 2.0;

double turbulence(const Point3& p);
Vec3 turbulenceVector(const Point3& p);
// turbulenceVector(p)'s x and y, bit for bit, without the work of its z (wood's displacement).
glm::dvec2 turbulenceVectorXY(const Point3& p);

// turbulence(points[i]) and turbulenceVectorXY(points[i]) for several points at once (the
// spans of one length, any), bit for bit: each octave's noises taken a point to a lane across
// the points, where neighbouring hits' points often share a lattice cell at the low octaves,
// whose corners' table entries then serve four lanes at once (render/textures/noise_lanes.hpp).
void turbulenceAtPoints(std::span<const Point3> points, std::span<double> values);
void turbulenceVectorXYAtPoints(std::span<const Point3> points, std::span<glm::dvec2> values);

}  // namespace hillray
