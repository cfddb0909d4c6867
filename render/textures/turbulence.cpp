#include "render/textures/turbulence.hpp"

#include <algorithm>

#include "render/textures/noise.hpp"

namespace hillray {
namespace {

// noise_generator 2 centres its noise for turbulence as 2 n - 0.5 (POV-Ray's constants).
double centredNoise(const Point3& p) { return 2.0 * latticeNoise(p) - 0.5; }

}  // namespace

double turbulence(const Point3& p) {
  double value = std::clamp(centredNoise(p), 0.0, 1.0);
  double frequency = turbulenceLambda;
  double weight = turbulenceOmega;
  for (int octave = 2; octave <= turbulenceOctaves; ++octave) {
    value += weight * centredNoise(p * frequency);
    frequency *= turbulenceLambda;
    weight *= turbulenceOmega;
  }
  return value;
}

Vec3 turbulenceVector(const Point3& p) {
  Vec3 value = latticeNoiseVector(p);
  double frequency = turbulenceLambda;
  double weight = turbulenceOmega;
  for (int octave = 2; octave <= turbulenceOctaves; ++octave) {
    value += weight * latticeNoiseVector(p * frequency);
    frequency *= turbulenceLambda;
    weight *= turbulenceOmega;
  }
  return value;
}

}  // namespace hillray
