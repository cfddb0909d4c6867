#include "render/textures/solid_texture.hpp"

#include <algorithm>


#include "render/textures/checkerboard.hpp"
#include "render/textures/kept_parameters.hpp"
#include "render/textures/marble.hpp"
#include "render/textures/turbulence.hpp"
#include "render/textures/waves.hpp"
#include "render/textures/wood.hpp"

namespace hillray {

static_assert(static_cast<int>(SolidTexture::checkerboard) == checkerboardTexture);
static_assert(static_cast<int>(SolidTexture::wood) == woodTexture);
static_assert(static_cast<int>(SolidTexture::marble) == marbleTexture);

std::optional<SolidTexture> solidTextureOf(int textureNumber) {
  switch (textureNumber) {
    case checkerboardTexture:
      return SolidTexture::checkerboard;
    case woodTexture:
      return SolidTexture::wood;
    case marbleTexture:
      return SolidTexture::marble;
    default:
      return std::nullopt;
  }
}

const char* solidTextureName(SolidTexture texture) {
  switch (texture) {
    case SolidTexture::checkerboard:
      return "checkerboard";
    case SolidTexture::wood:
      return "wood";
    case SolidTexture::marble:
      return "marble";
  }
  return "?";
}

std::optional<std::string> solidTextureParametersProblem(SolidTexture texture,
                                                         const std::vector<double>& parameters) {
  switch (texture) {
    case SolidTexture::checkerboard:
      return Checkerboard::parametersProblem(parameters);
    case SolidTexture::wood:
    case SolidTexture::marble:
      return NoisePatternParameters::parametersProblem(parameters);
  }
  return std::nullopt;
}

namespace {

// What Wood::value and Marble::value make of their parameters at every call: the pattern's
// inverse scale (three divisions) and the turbulence amount.
struct NoisePatternNumbers {
  Vec3 inverseScale{1.0};
  double turbulence = 0.0;
};

NoisePatternNumbers noisePatternNumbers(SolidTexture texture, const std::vector<double>& parameters) {
  const NoisePatternParameters read = texture == SolidTexture::wood
                                          ? Wood::fromParameters(parameters).parameters
                                          : Marble::fromParameters(parameters).parameters;
  return {read.inverseScale(), read.turbulence};
}

using KeptNumbers = KeptFromParameters<SolidTexture, NoisePatternNumbers>;

// The numbers of wood's or marble's parameters (at most KeptNumbers::maxCount of them), kept
// for a run of hits on a thread (kept_parameters.hpp).
const NoisePatternNumbers& keptNumbers(SolidTexture texture, const std::vector<double>& parameters) {
  thread_local KeptNumbers kept;
  return kept.lookUp(texture, parameters, [&] { return noisePatternNumbers(texture, parameters); });
}

// Wood::value or Marble::value (their valueInPatternSpace), with the parameters read once for a
// run of hits. Lists of more than four numbers (which give the defaults) are read every time.
double noisePatternValue(SolidTexture texture, const std::vector<double>& parameters,
                         const Point3& objectPoint) {
  if (parameters.size() > KeptNumbers::maxCount) {
    return texture == SolidTexture::wood ? Wood::fromParameters(parameters).value(objectPoint)
                                         : Marble::fromParameters(parameters).value(objectPoint);
  }
  const NoisePatternNumbers& numbers = keptNumbers(texture, parameters);
  const Point3 q = objectPoint * numbers.inverseScale;  // patternPoint, with the scale's reciprocal kept
  return texture == SolidTexture::wood ? Wood::valueInPatternSpace(q, numbers.turbulence)
                                       : Marble::valueInPatternSpace(q, numbers.turbulence);
}

}  // namespace

double solidTextureValue(const Material& material, const Point3& objectPoint) {
  const std::optional<SolidTexture> texture = solidTextureOf(material.texture);
  if (!texture) return 1.0;
  const std::vector<double>& p = material.textureParameters;
  switch (*texture) {
    case SolidTexture::checkerboard:
      return Checkerboard::fromParameters(p).value(objectPoint);
    case SolidTexture::wood:
    case SolidTexture::marble:
      return noisePatternValue(*texture, p, objectPoint);
  }
  return 1.0;
}

void solidTextureValues(std::span<const Material* const> materials,
                        std::span<const Point3> objectPoints, std::span<double> values) {
  constexpr std::size_t atOnce = 16;  // a packet's hits
  for (std::size_t first = 0; first < materials.size(); first += atOnce) {
    const std::size_t n = std::min(atOnce, materials.size() - first);
    // The points whose value takes turbulence, by pattern: their pattern-space points, their
    // turbulence amounts and where their values go. The others are valued one by one.
    Point3 marblePoints[atOnce], woodPoints[atOnce];
    double marbleAmounts[atOnce], woodAmounts[atOnce];
    std::size_t marbleAt[atOnce], woodAt[atOnce];
    std::size_t marbles = 0, woods = 0;
    for (std::size_t k = first; k < first + n; ++k) {
      const Material& material = *materials[k];
      const std::optional<SolidTexture> texture = solidTextureOf(material.texture);
      const bool noisy = texture == SolidTexture::wood || texture == SolidTexture::marble;
      if (!noisy || material.textureParameters.size() > KeptNumbers::maxCount) {
        values[k] = solidTextureValue(material, objectPoints[k]);
        continue;
      }
      const NoisePatternNumbers& numbers = keptNumbers(*texture, material.textureParameters);
      const Point3 q = objectPoints[k] * numbers.inverseScale;  // as noisePatternValue
      if (numbers.turbulence == 0.0) {  // no noise: the pattern alone
        values[k] = *texture == SolidTexture::wood ? Wood::valueInPatternSpace(q, 0.0)
                                                   : Marble::valueInPatternSpace(q, 0.0);
      } else if (*texture == SolidTexture::marble) {
        marblePoints[marbles] = q;
        marbleAmounts[marbles] = numbers.turbulence;
        marbleAt[marbles++] = k;
      } else {
        woodPoints[woods] = q;
        woodAmounts[woods] = numbers.turbulence;
        woodAt[woods++] = k;
      }
    }
    if (marbles > 0) {
      double noise[atOnce];
      turbulenceAtPoints(std::span<const Point3>(marblePoints, marbles), std::span<double>(noise, marbles));
      double bands[atOnce], indices[atOnce];
      for (std::size_t j = 0; j < marbles; ++j) {
        bands[j] = Marble::bandsOfTurbulence(marblePoints[j], marbleAmounts[j], noise[j]);
      }
      colourMapIndices(std::span<const double>(bands, marbles), std::span<double>(indices, marbles));
      for (std::size_t j = 0; j < marbles; ++j) values[marbleAt[j]] = indices[j];
    }
    if (woods > 0) {
      glm::dvec2 displacement[atOnce];
      turbulenceVectorXYAtPoints(std::span<const Point3>(woodPoints, woods),
                                 std::span<glm::dvec2>(displacement, woods));
      double rings[atOnce], indices[atOnce];
      for (std::size_t j = 0; j < woods; ++j) {
        rings[j] = Wood::ringsOfDisplacement(woodPoints[j], woodAmounts[j], displacement[j]);
      }
      colourMapIndices(std::span<const double>(rings, woods), std::span<double>(indices, woods));
      for (std::size_t j = 0; j < woods; ++j) values[woodAt[j]] = indices[j];
    }
  }
}

}  // namespace hillray
