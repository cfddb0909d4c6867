#include "render/textures/noise_pattern_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hillray {
namespace {

bool validScale(double s) { return std::isfinite(s) && s > 0.0; }
bool validTurbulence(double t) { return std::isfinite(t) && t >= 0.0; }

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

std::optional<std::string> NoisePatternParameters::parametersProblem(const std::vector<double>& p) {
  const size_t n = p.size();
  if (n > 4) {
    return "it reads 0 to 4 numbers (s | s t | sx sy sz | sx sy sz t), not " + std::to_string(n);
  }
  const size_t scales = n >= 3 ? 3 : std::min<size_t>(n, 1);  // s, or sx sy sz
  for (size_t i = 0; i < scales; ++i) {
    if (!validScale(p[i])) return "scale " + formatNumber(p[i]) + " is not a positive number";
  }
  if ((n == 2 || n == 4) && !validTurbulence(p[n - 1])) {
    return "turbulence " + formatNumber(p[n - 1]) + " is not a number >= 0";
  }
  return std::nullopt;
}

NoisePatternParameters NoisePatternParameters::fromParameters(
    const std::vector<double>& p, const NoisePatternParameters& defaults) {
  if (parametersProblem(p)) return defaults;
  NoisePatternParameters result = defaults;
  switch (p.size()) {
    case 1:
      result.scale = Vec3(p[0]);
      break;
    case 2:
      result.scale = Vec3(p[0]);
      result.turbulence = p[1];
      break;
    case 3:
      result.scale = Vec3(p[0], p[1], p[2]);
      break;
    case 4:
      result.scale = Vec3(p[0], p[1], p[2]);
      result.turbulence = p[3];
      break;
    default:
      break;
  }
  return result;
}

Point3 NoisePatternParameters::patternPoint(const Point3& objectPoint) const {
  return objectPoint * inverseScale();
}

// The reciprocal, as POV-Ray's `scale` transform applies its inverse.
Vec3 NoisePatternParameters::inverseScale() const { return 1.0 / scale; }

}  // namespace hillray
