#include "render/textures/solid_texture.hpp"

#include "render/textures/checkerboard.hpp"
#include "render/textures/marble.hpp"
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

double solidTextureValue(const Material& material, const Point3& objectPoint) {
  const std::optional<SolidTexture> texture = solidTextureOf(material.texture);
  if (!texture) return 1.0;
  const std::vector<double>& p = material.textureParameters;
  switch (*texture) {
    case SolidTexture::checkerboard:
      return Checkerboard::fromParameters(p).value(objectPoint);
    case SolidTexture::wood:
      return Wood::fromParameters(p).value(objectPoint);
    case SolidTexture::marble:
      return Marble::fromParameters(p).value(objectPoint);
  }
  return 1.0;
}

}  // namespace hillray
