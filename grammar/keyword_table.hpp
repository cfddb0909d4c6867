#pragma once
// The one place that spells the fixed-arity statements and the camera settings. The grammar
// (rules.hpp) builds its keyword rules from these tables at compile time, and keywordInfo()
// answers from them at run time, so a spelling or arity is never written twice.

#include "grammar/ast.hpp"

#include <array>
#include <cstddef>
#include <string_view>

namespace hillray::ast {

inline constexpr std::array<KeywordInfo, 17> keywordTable{{
    {Keyword::light, "light", 6},
    {Keyword::translate, "translate", 3},
    {Keyword::scale, "scale", 3},
    {Keyword::rotate, "rotate", 4},
    {Keyword::push, "push", 0},
    {Keyword::pop, "pop", 0},
    {Keyword::identityAffine, "identityAffine", 0},
    {Keyword::background, "background", 3},
    {Keyword::globalAmbient, "globalAmbient", 3},
    {Keyword::ambient, "ambient", 3},
    {Keyword::diffuse, "diffuse", 3},
    {Keyword::specular, "specular", 3},
    {Keyword::emissive, "emissive", 3},
    {Keyword::specularExponent, "specularExponent", 1},
    {Keyword::exponent, "exponent", 1},
    {Keyword::cube, "cube", 0},
    {Keyword::sphere, "sphere", 0},
}};

// What the arguments of each keyword mean, for "usage:" notes in error messages.
inline constexpr std::array<std::string_view, keywordTable.size()> keywordParameters{{
    "x y z r g b",
    "dx dy dz",
    "sx sy sz",
    "angle ux uy uz",
    "",
    "",
    "",
    "r g b",
    "r g b",
    "r g b",
    "r g b",
    "r g b",
    "r g b",
    "f",
    "f",
    "",
    "",
}};

inline constexpr std::array<CameraFieldInfo, 4> cameraFieldTable{{
    {CameraField::eye, "eye", 3},
    {CameraField::look, "look", 3},
    {CameraField::up, "up", 3},
    {CameraField::viewAngle, "viewAngle", 1},
}};

inline constexpr std::array<std::string_view, cameraFieldTable.size()> cameraFieldParameters{{
    "x y z",
    "x y z",
    "x y z",
    "degrees",
}};

constexpr const KeywordInfo& keywordTableEntry(Keyword keyword) {
  return keywordTable[static_cast<std::size_t>(keyword)];
}

constexpr const CameraFieldInfo& cameraFieldTableEntry(CameraField field) {
  return cameraFieldTable[static_cast<std::size_t>(field)];
}

// The tables are indexed by the enumerators' values.
constexpr bool tablesAreInEnumOrder() {
  for (std::size_t i = 0; i < keywordTable.size(); ++i) {
    if (static_cast<std::size_t>(keywordTable[i].keyword) != i) return false;
  }
  for (std::size_t i = 0; i < cameraFieldTable.size(); ++i) {
    if (static_cast<std::size_t>(cameraFieldTable[i].field) != i) return false;
  }
  return static_cast<std::size_t>(Keyword::sphere) + 1 == keywordTable.size() &&
         static_cast<std::size_t>(CameraField::viewAngle) + 1 == cameraFieldTable.size();
}
static_assert(tablesAreInEnumOrder(), "keyword tables must list every enumerator, in order");

}  // namespace hillray::ast
