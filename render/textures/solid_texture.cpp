#include "render/textures/solid_texture.hpp"


#include "render/textures/checkerboard.hpp"
#include "render/textures/kept_parameters.hpp"
#include "render/textures/marble.hpp"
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

// Wood::value or Marble::value (their valueInPatternSpace), with the parameters read once for a
// run of hits. Lists of more than four numbers (which give the defaults) are read every time.
double noisePatternValue(SolidTexture texture, const std::vector<double>& parameters,
                         const Point3& objectPoint) {
  if (parameters.size() > KeptFromParameters<SolidTexture, NoisePatternNumbers>::maxCount) {
    return texture == SolidTexture::wood ? Wood::fromParameters(parameters).value(objectPoint)
                                         : Marble::fromParameters(parameters).value(objectPoint);
  }
  // Kept for a run of hits on a thread (kept_parameters.hpp).
  thread_local KeptFromParameters<SolidTexture, NoisePatternNumbers> kept;
  const NoisePatternNumbers& numbers =
      kept.lookUp(texture, parameters, [&] { return noisePatternNumbers(texture, parameters); });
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

}  // namespace hillray
