#include "interpreter/texture_warnings.hpp"

#include <string>
#include <utility>

#include "render/textures/image_texture.hpp"
#include "render/textures/solid_texture.hpp"

namespace hillray {

void TextureWarnings::textureStatement(int textureNumber, const SourceLocation& location) {
  textureLocation_ = location;
  if (textureNumber >= 0 || solidTextureOf(textureNumber)) return;
  warnings_.push_back(
      Diagnostic{Severity::warning,
                 location,
                 "texture " + std::to_string(textureNumber) +
                     " is not a solid texture hillray knows (-1 checkerboard, -2 wood, -3 marble): "
                     "objects made with it are drawn untextured",
                 {}});
}

void TextureWarnings::judgeParameters(const Material& material, int projection,
                                      const std::string& name,
                                      const std::optional<std::string>& problem) {
  if (parametersLocation_.file == nullptr) return;
  Judged key{keyOf(parametersLocation_), material.texture, projection, material.textureParameters};
  if (!judged_.insert(std::move(key)).second || !problem) return;
  warnings_.push_back(Diagnostic{Severity::warning,
                                 parametersLocation_,
                                 "`parameters` do not fit " + name + " (texture " +
                                     std::to_string(material.texture) + "): " + *problem +
                                     "; the defaults are used",
                                 {}});
}

void TextureWarnings::objectMade(const Material& material, ShapeKind kind,
                                 const SourceLocation& location) {
  if (material.texture > 0) {
    picturesUsed_.emplace(material.texture, textureLocation_);
    const std::optional<ImageProjection> projection = imageProjectionOf(kind);
    if (!projection) {
      if (!shapesWarned_.insert(keyOf(location)).second) return;
      warnings_.push_back(Diagnostic{
          Severity::warning, location,
          "a " + std::string(shapeKindName(kind)) + " takes no picture (texture " +
              std::to_string(material.texture) + " is pixmap " + std::to_string(material.texture) +
              "; pictures go on " + shapesTakingPictures() + "): it is drawn untextured",
          {}});
      return;
    }
    judgeParameters(material, static_cast<int>(*projection),
                    std::string("the picture on ") + imageProjectionName(*projection),
                    ImageWindow::parametersProblem(*projection, material.textureParameters));
    return;
  }
  const std::optional<SolidTexture> texture = solidTextureOf(material.texture);
  if (!texture) return;
  judgeParameters(material, -1, std::string("the ") + solidTextureName(*texture),
                  solidTextureParametersProblem(*texture, material.textureParameters));
}

void TextureWarnings::sceneFinished(const Scene& scene) {
  for (const auto& [index, location] : picturesUsed_) {
    if (scene.picture(index) != nullptr) continue;
    warnings_.push_back(Diagnostic{
        Severity::warning, location,
        "texture " + std::to_string(index) + " names pixmap " + std::to_string(index) +
            ", which no `makePixmap " + std::to_string(index) +
            " FILE` in the scene makes: objects made with it are drawn untextured",
        {}});
  }
}

}  // namespace hillray
