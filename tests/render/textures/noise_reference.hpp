#pragma once
// The lattice noise one corner at a time, as hillray computed it before SSE2, and turbulence
// as the octaves' loop of one point's noise after another (the references of noise_test.cpp's
// bit-for-bit comparisons; render/textures/noise.hpp and turbulence.hpp say what they are).

#include "render/geometry.hpp"

namespace hillray::noise_reference {

double latticeNoise(const Point3& p);
Vec3 latticeNoiseVector(const Point3& p);
double turbulence(const Point3& p);
Vec3 turbulenceVector(const Point3& p);

}  // namespace hillray::noise_reference
