#include "interpreter/texture_warnings.hpp"

#include <string>
#include <utility>

#include "render/textures/solid_texture.hpp"

namespace hillray {

void TextureWarnings::textureStatement(int textureNumber, const SourceLocation& location) {
  if (textureNumber >= 0 || solidTextureOf(textureNumber)) return;
  warnings_.push_back(
      Diagnostic{Severity::warning,
                 location,
                 "texture " + std::to_string(textureNumber) +
                     " is not a solid texture hillray knows (-1 checkerboard, -2 wood, -3 marble): "
                     "objects made with it are drawn untextured",
                 {}});
}

void TextureWarnings::objectMade(const Material& material) {
  const std::optional<SolidTexture> texture = solidTextureOf(material.texture);
  if (!texture || parametersLocation_.file == nullptr) return;
  Judged key{parametersLocation_.file, parametersLocation_.line, parametersLocation_.column,
             material.texture, material.textureParameters};
  if (!judged_.insert(std::move(key)).second) return;
  const std::optional<std::string> problem =
      solidTextureParametersProblem(*texture, material.textureParameters);
  if (!problem) return;
  const std::string name = solidTextureName(*texture);
  warnings_.push_back(Diagnostic{Severity::warning,
                                 parametersLocation_,
                                 "`parameters` do not fit the " + name + " (texture " +
                                     std::to_string(material.texture) + "): " + *problem +
                                     "; the defaults are used",
                                 {}});
}

}  // namespace hillray
