#include "render/textures/waves.hpp"

#include <cmath>

namespace hillray {
namespace {

// POV-Ray's 2 pi (base/configbase.h), and the resolution it rounds cycloidal's argument
// through (it multiplies and divides by it, which can change the last bit).
constexpr double povTwoPi = 6.283185307179586476925286766560;
constexpr double cycloidalResolution = 50000.0;
// POV-Ray's frequency-and-phase fold modulus (hillray's patterns keep frequency 1, phase 0).
constexpr double foldModulus = 1.00001;

}  // namespace

double triangleWave(double value) {
  const double offset =
      value >= 0.0 ? value - std::floor(value) : value + 1.0 + std::floor(std::fabs(value));
  return offset >= 0.5 ? 2.0 * (1.0 - offset) : 2.0 * offset;
}

double cycloidal(double value) {
  if (value >= 0.0) {
    const double fraction = value - std::floor(value);
    return std::sin(fraction * cycloidalResolution / cycloidalResolution * povTwoPi);
  }
  const double fraction = 0.0 - (value + std::floor(0.0 - value));
  return 0.0 - std::sin(fraction * cycloidalResolution / cycloidalResolution * povTwoPi);
}

double foldedPatternValue(double patternValue) {
  // fmod is exact, and x itself when |x| is below the modulus (most pattern values: marble's
  // and wood's before their rings repeat): that case without the library call.
  return std::fabs(patternValue) < foldModulus ? patternValue : std::fmod(patternValue, foldModulus);
}

double colourMapIndex(double patternValue) {
  double value = foldedPatternValue(patternValue);
  if (value < 0.0) value -= std::floor(value);
  return triangleWave(value);
}

}  // namespace hillray
