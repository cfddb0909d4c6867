#pragma once
// The lattice noise one corner at a time, as hillray computed it before SSE2 (the reference
// of noise_test.cpp's bit-for-bit comparison; render/textures/noise.hpp says what it is).

#include "render/geometry.hpp"

namespace hillray::noise_reference {

double latticeNoise(const Point3& p);
Vec3 latticeNoiseVector(const Point3& p);

}  // namespace hillray::noise_reference
