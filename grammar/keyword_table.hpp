#pragma once
// The one place that spells the language's words: the fixed-arity statements (keywordTable),
// the other statement and clause words (wordTable) and the camera settings, each with its
// arity and the names of its parameters for usage notes. The grammar (rules*.hpp) builds its
// keyword rules from these tables at compile time, and keywordInfo() and the error messages
// answer from them at run time, so a spelling, arity or usage is never written twice.

#include "grammar/ast.hpp"

#include <array>
#include <cstddef>
#include <string_view>

namespace hillray::ast {

inline constexpr std::array<KeywordInfo, 46> keywordTable{{
    {Keyword::light, "light", 6, "x y z r g b"},
    {Keyword::translate, "translate", 3, "dx dy dz"},
    {Keyword::scale, "scale", 3, "sx sy sz"},
    {Keyword::rotate, "rotate", 4, "angle ux uy uz"},
    {Keyword::push, "push", 0, ""},
    {Keyword::pop, "pop", 0, ""},
    {Keyword::identityAffine, "identityAffine", 0, ""},
    {Keyword::background, "background", 3, "r g b"},
    {Keyword::globalAmbient, "globalAmbient", 3, "r g b"},
    {Keyword::minReflectivity, "minReflectivity", 1, "f"},
    {Keyword::minTransparency, "minTransparency", 1, "f"},
    {Keyword::maxRecursionDepth, "maxRecursionDepth", 1, "n"},
    {Keyword::ambient, "ambient", 3, "r g b"},
    {Keyword::diffuse, "diffuse", 3, "r g b"},
    {Keyword::specular, "specular", 3, "r g b"},
    {Keyword::emissive, "emissive", 3, "r g b"},
    {Keyword::specularExponent, "specularExponent", 1, "f"},
    {Keyword::exponent, "exponent", 1, "f"},
    {Keyword::reflectivity, "reflectivity", 1, "f"},
    {Keyword::transparency, "transparency", 1, "f"},
    {Keyword::speedOfLight, "speedOfLight", 1, "f"},
    {Keyword::specularFraction, "specularFraction", 1, "f"},
    {Keyword::surfaceRoughness, "surfaceRoughness", 1, "f"},
    {Keyword::texture, "texture", 1, "n"},
    {Keyword::parameters, "parameters", -1, "n p1 .. pn"},
    {Keyword::defaultMaterials, "defaultMaterials", 0, ""},
    {Keyword::cube, "cube", 0, ""},
    {Keyword::sphere, "sphere", 0, ""},
    {Keyword::taperedCylinder, "taperedCylinder", 1, "s"},
    {Keyword::taperedTube, "taperedTube", 2, "smallRadius thickness"},
    {Keyword::cylinder, "cylinder", 0, ""},
    {Keyword::cone, "cone", 0, ""},
    {Keyword::square, "square", 0, ""},
    {Keyword::plane, "plane", 0, ""},
    {Keyword::torus, "torus", 0, ""},
    {Keyword::teapot, "teapot", 0, ""},
    {Keyword::tetrahedron, "tetrahedron", 0, ""},
    {Keyword::octahedron, "octahedron", 0, ""},
    {Keyword::dodecahedron, "dodecahedron", 0, ""},
    {Keyword::icosahedron, "icosahedron", 0, ""},
    {Keyword::buckyball, "buckyball", 0, ""},
    {Keyword::diamond, "diamond", 0, ""},
    {Keyword::box, "box", 6, "x0 y0 z0 x1 y1 z1"},
    {Keyword::unionOf, "union", 0, ""},
    {Keyword::intersectionOf, "intersection", 0, ""},
    {Keyword::differenceOf, "difference", 0, ""},
}};

// The words of the statements that are not a keyword and its numbers, and of their clauses.
enum class Word {
  def, use, camera, let, repeat, if_, else_, include, mesh, extrude, makePixmap,
  backgroundImage, polyhedron, from, to, step, face,
};

struct WordInfo {
  Word word;
  std::string_view spelling;
  // A reserved word starts a statement (or is `else`): it is never a name, so a list of
  // arguments (`parameters`) ends before it and `let cube = 1` is an error. Clause words
  // (from, to, step, face) are recognised only where they belong and may be names.
  bool reserved;
};

inline constexpr std::array<WordInfo, 17> wordTable{{
    {Word::def, "def", true},
    {Word::use, "use", true},
    {Word::camera, "camera", true},
    {Word::let, "let", true},
    {Word::repeat, "repeat", true},
    {Word::if_, "if", true},
    {Word::else_, "else", true},
    {Word::include, "include", true},
    {Word::mesh, "mesh", true},
    {Word::extrude, "extrude", true},
    {Word::makePixmap, "makePixmap", true},
    {Word::backgroundImage, "backgroundImage", true},
    {Word::polyhedron, "polyhedron", true},
    {Word::from, "from", false},
    {Word::to, "to", false},
    {Word::step, "step", false},
    {Word::face, "face", false},
}};

inline constexpr std::array<CameraFieldInfo, 4> cameraFieldTable{{
    {CameraField::eye, "eye", 3, "x y z"},
    {CameraField::look, "look", 3, "x y z"},
    {CameraField::up, "up", 3, "x y z"},
    {CameraField::viewAngle, "viewAngle", 1, "degrees"},
}};

constexpr const KeywordInfo& keywordTableEntry(Keyword keyword) {
  return keywordTable[static_cast<std::size_t>(keyword)];
}

constexpr const WordInfo& wordTableEntry(Word word) {
  return wordTable[static_cast<std::size_t>(word)];
}

constexpr const CameraFieldInfo& cameraFieldTableEntry(CameraField field) {
  return cameraFieldTable[static_cast<std::size_t>(field)];
}

// The keyword of a braced Boolean's prefix form: `union` for BooleanOperation::unionOf.
constexpr Keyword booleanKeyword(BooleanOperation operation) {
  switch (operation) {
    case BooleanOperation::unionOf: return Keyword::unionOf;
    case BooleanOperation::intersectionOf: return Keyword::intersectionOf;
    case BooleanOperation::differenceOf: break;
  }
  return Keyword::differenceOf;
}

// True if `text` is a keyword or a reserved word (see WordInfo::reserved).
constexpr bool isReservedWord(std::string_view text) {
  for (const auto& info : keywordTable) {
    if (info.spelling == text) return true;
  }
  for (const auto& info : wordTable) {
    if (info.reserved && info.spelling == text) return true;
  }
  return false;
}

// The tables are indexed by the enumerators' values.
constexpr bool tablesAreInEnumOrder() {
  for (std::size_t i = 0; i < keywordTable.size(); ++i) {
    if (static_cast<std::size_t>(keywordTable[i].keyword) != i) return false;
  }
  for (std::size_t i = 0; i < wordTable.size(); ++i) {
    if (static_cast<std::size_t>(wordTable[i].word) != i) return false;
  }
  for (std::size_t i = 0; i < cameraFieldTable.size(); ++i) {
    if (static_cast<std::size_t>(cameraFieldTable[i].field) != i) return false;
  }
  return static_cast<std::size_t>(Keyword::differenceOf) + 1 == keywordTable.size() &&
         static_cast<std::size_t>(Word::face) + 1 == wordTable.size() &&
         static_cast<std::size_t>(CameraField::viewAngle) + 1 == cameraFieldTable.size();
}
static_assert(tablesAreInEnumOrder(), "keyword tables must list every enumerator, in order");

// The number of words in a usage's parameter list ("dx dy dz" has 3).
constexpr int wordCount(std::string_view words) {
  int count = 0;
  bool inWord = false;
  for (const char c : words) {
    if (c == ' ') {
      inWord = false;
    } else if (!inWord) {
      inWord = true;
      ++count;
    }
  }
  return count;
}

// Each usage names as many parameters as its statement takes numbers (a list, arity -1, may
// name any).
constexpr bool parametersMatchArities() {
  for (const auto& info : keywordTable) {
    if (info.arity >= 0 && wordCount(info.parameters) != info.arity) return false;
  }
  for (const auto& info : cameraFieldTable) {
    if (wordCount(info.parameters) != info.arity) return false;
  }
  return true;
}
static_assert(parametersMatchArities(), "a keyword's parameters must name each of its arguments");

}  // namespace hillray::ast
