#pragma once
// The abstract syntax tree of a scene script. It records what was written and where, nothing
// more: meaning is the interpreter's business.

#include "grammar/source.hpp"

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace hillray::ast {

// Statements that are a keyword followed by a fixed number of numbers.
enum class Keyword {
  light,             // x y z r g b
  translate,         // dx dy dz
  scale,             // sx sy sz
  rotate,            // angle ux uy uz
  push,
  pop,
  identityAffine,
  background,        // r g b
  globalAmbient,     // r g b
  ambient,           // r g b
  diffuse,           // r g b
  specular,          // r g b
  emissive,          // r g b
  specularExponent,  // f
  exponent,          // f (the book's spelling of specularExponent)
  cube,
  sphere,
};

struct KeywordInfo {
  Keyword keyword;
  std::string_view spelling;
  int arity;  // how many numbers follow
};

const KeywordInfo& keywordInfo(Keyword keyword);

// Every keyword, in enum order (keywordInfo(k) == allKeywords()[int(k)]).
std::span<const KeywordInfo> allKeywords();

struct Number {
  double value = 0.0;
  SourceLocation location;
};

struct Command {
  Keyword keyword;
  SourceLocation location;  // of the keyword
  std::vector<Number> arguments;
};

struct Statement;

// def NAME { ... }
struct Definition {
  std::string name;
  SourceLocation location;  // of `def`
  SourceLocation nameLocation;
  std::vector<Statement> body;
};

// use NAME
struct Use {
  std::string name;
  SourceLocation location;  // of `use`
};

// Inside camera { ... }: eye x y z, look x y z, up x y z, viewAngle deg.
enum class CameraField { eye, look, up, viewAngle };

struct CameraFieldInfo {
  CameraField field;
  std::string_view spelling;
  int arity;  // how many numbers follow (3, or 1 for viewAngle)
};

const CameraFieldInfo& cameraFieldInfo(CameraField field);

struct CameraSetting {
  CameraField field;
  SourceLocation location;
  std::vector<Number> arguments;
};

struct Camera {
  SourceLocation location;  // of `camera`
  std::vector<CameraSetting> settings;
};

struct Statement {
  std::variant<Command, Definition, Use, Camera> node;
};

struct Program {
  std::vector<std::unique_ptr<SourceFile>> files;  // owns the text every location points into
  std::vector<Statement> statements;
};

}  // namespace hillray::ast
