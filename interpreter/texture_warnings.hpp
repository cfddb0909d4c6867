#pragma once
// Warnings about textures that would not render as written (sdl.md part 3: nothing silent),
// each located at the statement to change:
//
// * `texture n` with n negative but not a solid texture hillray knows (-1 checkerboard,
//   -2 wood, -3 marble): at the `texture` statement; objects made with it are untextured.
// * `parameters` a texture cannot read (a count or a value not of its form,
//   render/textures/): at the `parameters` statement, once per texture, shape projection and
//   values, when the first object is made with them (the two statements may come in either
//   order); the texture uses its defaults.
// * `texture n` with n positive (a picture) on a shape that takes no picture
//   (render/textures/image_texture.hpp): at the shape, once per shape statement; it is drawn
//   untextured.
// * `texture n` with n positive that no `makePixmap n` in the scene makes: at the `texture`
//   statement, once, at the end of the scene (a makePixmap may come after the objects);
//   objects made with it are drawn untextured.

#include <cstdint>
#include <map>
#include <set>
#include <tuple>
#include <vector>

#include "grammar/diagnostic.hpp"
#include "render/material.hpp"
#include "render/scene.hpp"
#include "render/shapes/shape.hpp"

namespace hillray {

class TextureWarnings {
 public:
  explicit TextureWarnings(std::vector<Diagnostic>& warnings) : warnings_(warnings) {}

  void textureStatement(int textureNumber, const SourceLocation& location);
  void parametersStatement(const SourceLocation& location) { parametersLocation_ = location; }
  // `defaultMaterials`: the parameters are gone with the material.
  void materialReset() { parametersLocation_ = SourceLocation{}; }
  // An object of `kind` is made with `material` by the statement at `location`.
  void objectMade(const Material& material, ShapeKind kind, const SourceLocation& location);
  // The end of the scene: pictures used that were never made.
  void sceneFinished(const Scene& scene);

 private:
  using Key = std::tuple<const SourceFile*, std::uint32_t, std::uint32_t>;
  static Key keyOf(const SourceLocation& location) {
    return {location.file, location.line, location.column};
  }
  void judgeParameters(const Material& material, int projection, const std::string& name,
                       const std::optional<std::string>& problem);

  std::vector<Diagnostic>& warnings_;
  SourceLocation parametersLocation_;
  SourceLocation textureLocation_;
  // (the `parameters` statement, texture, projection (-1 for solid textures), the values)
  // already judged.
  using Judged = std::tuple<Key, int, int, std::vector<double>>;
  std::set<Judged> judged_;
  std::set<Key> shapesWarned_;
  // Picture numbers objects were made with, and the `texture` statement that set each first.
  std::map<int, SourceLocation> picturesUsed_;
};

}  // namespace hillray
