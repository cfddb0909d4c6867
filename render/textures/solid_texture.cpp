#include "render/textures/solid_texture.hpp"

#include <array>
#include <bit>
#include <cstdint>

#include "render/textures/checkerboard.hpp"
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

// Wood's or marble's parameters as the last hit on a thread read them (most hits in a row are
// on the same object): their bits, and what Wood::value and Marble::value make of them at
// every call, the pattern's inverse scale (three divisions) and the turbulence amount.
struct NoisePatternCache {
  bool valid = false;
  SolidTexture texture = SolidTexture::wood;
  std::size_t count = 0;
  std::array<std::uint64_t, 4> bits{};
  Vec3 inverseScale{1.0};
  double turbulence = 0.0;

  // Whether these are the texture and parameters held; if not, they are taken.
  void lookUp(SolidTexture t, const std::vector<double>& parameters) {
    bool same = valid && texture == t && count == parameters.size();
    for (std::size_t i = 0; same && i < count; ++i) {
      same = bits[i] == std::bit_cast<std::uint64_t>(parameters[i]);
    }
    if (same) return;
    const NoisePatternParameters read = t == SolidTexture::wood
                                            ? Wood::fromParameters(parameters).parameters
                                            : Marble::fromParameters(parameters).parameters;
    valid = true;
    texture = t;
    count = parameters.size();
    for (std::size_t i = 0; i < count; ++i) bits[i] = std::bit_cast<std::uint64_t>(parameters[i]);
    inverseScale = read.inverseScale();
    turbulence = read.turbulence;
  }
};

// Wood::value or Marble::value (their valueInPatternSpace), with the parameters read once for a
// run of hits. Lists of more than four numbers (which give the defaults) are read every time.
double noisePatternValue(SolidTexture texture, const std::vector<double>& parameters,
                         const Point3& objectPoint) {
  if (parameters.size() > 4) {
    return texture == SolidTexture::wood ? Wood::fromParameters(parameters).value(objectPoint)
                                         : Marble::fromParameters(parameters).value(objectPoint);
  }
  thread_local NoisePatternCache cache;
  cache.lookUp(texture, parameters);
  const Point3 q = objectPoint * cache.inverseScale;  // patternPoint, with the scale's reciprocal kept
  return texture == SolidTexture::wood ? Wood::valueInPatternSpace(q, cache.turbulence)
                                       : Marble::valueInPatternSpace(q, cache.turbulence);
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
