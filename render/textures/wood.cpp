#include "render/textures/wood.hpp"

#include <cmath>

#include "render/textures/turbulence.hpp"
#include "render/textures/waves.hpp"

namespace hillray {

NoisePatternParameters Wood::defaults() { return {Vec3(0.25), 0.05}; }

Wood Wood::fromParameters(const std::vector<double>& parameters) {
  return Wood{NoisePatternParameters::fromParameters(parameters, defaults())};
}

double Wood::rings(const Point3& q, double turbulence) {
  if (turbulence != 0.0) return ringsOfDisplacement(q, turbulence, turbulenceVectorXY(q));  // its z is not used
  return std::sqrt(q.x * q.x + q.y * q.y);
}

double Wood::ringsOfDisplacement(const Point3& q, double turbulence, const glm::dvec2& displacement) {
  const double x = cycloidal((q.x + displacement.x) * turbulence) + q.x;
  const double y = cycloidal((q.y + displacement.y) * turbulence) + q.y;
  return std::sqrt(x * x + y * y);
}

double Wood::valueInPatternSpace(const Point3& patternPoint, double turbulence) {
  return colourMapIndex(rings(patternPoint, turbulence));
}

double Wood::value(const Point3& objectPoint) const {
  return valueInPatternSpace(parameters.patternPoint(objectPoint), parameters.turbulence);
}

}  // namespace hillray
