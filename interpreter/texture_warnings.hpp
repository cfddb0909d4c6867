#pragma once
// Warnings about solid textures that would not render as written (sdl.md part 3: nothing
// silent), each located at the statement to change:
//
// * `texture n` with n negative but not a solid texture hillray knows (-1 checkerboard,
//   -2 wood, -3 marble): at the `texture` statement; objects made with it are untextured.
// * `parameters` a solid texture cannot read (a count or a value not of its form,
//   render/textures/): at the `parameters` statement, once per texture and values, when the
//   first object is made with them (the two statements may come in either order); the
//   texture uses its defaults.
//
// Positive texture numbers (pixmaps) are not judged here.

#include <cstdint>
#include <set>
#include <tuple>
#include <vector>

#include "grammar/diagnostic.hpp"
#include "render/material.hpp"

namespace hillray {

class TextureWarnings {
 public:
  explicit TextureWarnings(std::vector<Diagnostic>& warnings) : warnings_(warnings) {}

  void textureStatement(int textureNumber, const SourceLocation& location);
  void parametersStatement(const SourceLocation& location) { parametersLocation_ = location; }
  // `defaultMaterials`: the parameters are gone with the material.
  void materialReset() { parametersLocation_ = SourceLocation{}; }
  // An object is made with `material`.
  void objectMade(const Material& material);

 private:
  std::vector<Diagnostic>& warnings_;
  SourceLocation parametersLocation_;
  // (file, line, column of the `parameters` statement, texture, the values) already judged.
  using Judged =
      std::tuple<const SourceFile*, std::uint32_t, std::uint32_t, int, std::vector<double>>;
  std::set<Judged> judged_;
};

}  // namespace hillray
