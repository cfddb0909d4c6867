#include "render/textures/marble.hpp"

#include "render/textures/turbulence.hpp"
#include "render/textures/waves.hpp"

namespace hillray {

NoisePatternParameters Marble::defaults() { return {Vec3(0.5), 0.5}; }

Marble Marble::fromParameters(const std::vector<double>& parameters) {
  return Marble{NoisePatternParameters::fromParameters(parameters, defaults())};
}

double Marble::bands(const Point3& q, double turbulence) {
  if (turbulence == 0.0) return q.x;
  return bandsOfTurbulence(q, turbulence, hillray::turbulence(q));
}

double Marble::valueInPatternSpace(const Point3& patternPoint, double turbulence) {
  return colourMapIndex(bands(patternPoint, turbulence));
}

double Marble::value(const Point3& objectPoint) const {
  return valueInPatternSpace(parameters.patternPoint(objectPoint), parameters.turbulence);
}

}  // namespace hillray
