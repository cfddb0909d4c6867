#pragma once
// The abstract syntax tree of a scene script. It records what was written and where, nothing
// more: meaning is the interpreter's business.

#include "grammar/source.hpp"

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace hillray::ast {

// Statements that are a keyword followed by a fixed number of arguments (numbers, names or
// parenthesised expressions). `parameters` is the one exception: it takes a list of any
// length (its first number says how many follow; the interpreter checks).
enum class Keyword {
  // Hill's transforms and lights
  light,             // x y z r g b
  translate,         // dx dy dz
  scale,             // sx sy sz
  rotate,            // angle ux uy uz
  push,
  pop,
  identityAffine,
  // scene settings
  background,         // r g b
  globalAmbient,      // r g b
  minReflectivity,    // f
  minTransparency,    // f
  maxRecursionDepth,  // n
  // materials
  ambient,            // r g b
  diffuse,            // r g b
  specular,           // r g b
  emissive,           // r g b
  specularExponent,   // f
  exponent,           // f (the book's spelling of specularExponent)
  reflectivity,       // f
  transparency,       // f
  speedOfLight,       // f
  specularFraction,   // f
  surfaceRoughness,   // f
  texture,            // n
  parameters,         // n p1 .. pn (a list: see above)
  defaultMaterials,
  // shapes
  cube,
  sphere,
  taperedCylinder,  // s
  taperedTube,      // s w (the course's tube: sdl.md part 3)
  cylinder,
  cone,
  square,
  plane,
  torus,
  teapot,
  tetrahedron,
  octahedron,
  dodecahedron,
  icosahedron,
  buckyball,
  diamond,
  box,  // x0 y0 z0 x1 y1 z1 (hillray)
  // Hill's prefix Booleans: the next two objects are the operands
  unionOf,         // `union`
  intersectionOf,  // `intersection`
  differenceOf,    // `difference`
};

struct KeywordInfo {
  Keyword keyword;
  std::string_view spelling;
  int arity;  // how many arguments follow; -1 for a list (parameters)
  // What the arguments mean, one word each, for "usage:" notes ("dx dy dz"); empty for none.
  std::string_view parameters;
};

const KeywordInfo& keywordInfo(Keyword keyword);

// Every keyword, in enum order (keywordInfo(k) == allKeywords()[int(k)]).
std::span<const KeywordInfo> allKeywords();

// ---- Expressions ----------------------------------------------------------------------------
// An argument is a number (`-3`, `.7`, `1e-3`), a name (`i`, bound by let, repeat or a def
// parameter) or a parenthesised expression `(2*i + sqrt(2))`. Inside parentheses: + - * / ^
// (right-associative, binds tighter than unary minus on its left: -2^2 = -4), unary - and !,
// < <= > >= == !=, && ||, function calls `name(a, b)`, names, numbers and `pi` (a name).

enum class UnaryOperator { negate, logicalNot };
enum class BinaryOperator {
  add, subtract, multiply, divide, power,
  less, lessEqual, greater, greaterEqual, equal, notEqual,
  logicalAnd, logicalOr,
};

struct Expression;

struct NumberLiteral {
  double value = 0.0;
};
struct NameReference {
  std::string name;
};
struct UnaryExpression {
  UnaryOperator op;
  std::unique_ptr<Expression> operand;
};
struct BinaryExpression {
  BinaryOperator op;
  std::unique_ptr<Expression> left;
  std::unique_ptr<Expression> right;
};
struct CallExpression {
  std::string function;
  std::vector<Expression> arguments;
};

struct Expression {
  SourceLocation location;  // of its first character (an operator: of the operator)
  std::variant<NumberLiteral, NameReference, UnaryExpression, BinaryExpression, CallExpression>
      node;
};

// Helpers: operators as written (`-`, `!`, `+`, `<=`, `&&`), and an expression written back
// with every operation in parentheses (`(1 + (2 * x))`, `f(1, (-y))`), for messages and tests.
std::string_view operatorSpelling(UnaryOperator op);
std::string_view operatorSpelling(BinaryOperator op);
std::string formatExpression(const Expression& expression);

// ---- Statements -----------------------------------------------------------------------------

struct Statement;
using Block = std::vector<Statement>;

struct Command {
  Keyword keyword;
  SourceLocation location;  // of the keyword
  std::vector<Expression> arguments;
};

struct Parameter {
  std::string name;
  SourceLocation location;
};

// def NAME { ... }   or   def NAME(a, b) { ... }
struct Definition {
  std::string name;
  SourceLocation location;  // of `def`
  SourceLocation nameLocation;
  std::vector<Parameter> parameters;
  Block body;
};

// use NAME   or   use NAME(1, 2)
struct Use {
  std::string name;
  SourceLocation location;  // of `use`
  std::vector<Expression> arguments;
};

// let NAME = EXPR   (EXPR: an argument as above, or an unparenthesised expression)
struct Let {
  std::string name;
  SourceLocation location;  // of `let`
  SourceLocation nameLocation;
  Expression value;
};

// repeat NAME from A to B [step S] { ... }
struct Repeat {
  std::string variable;
  SourceLocation location;  // of `repeat`
  SourceLocation variableLocation;
  Expression from;
  Expression to;
  std::optional<Expression> step;
  Block body;
};

// if (EXPR) { ... } [else { ... } | else if ...]   (an `else if` is an If alone in elseBody)
struct If {
  SourceLocation location;  // of `if`
  Expression condition;
  Block thenBody;
  Block elseBody;
};

// include "file.sdl"
struct Include {
  std::string path;  // as written, without quotes
  SourceLocation location;  // of `include`
  SourceLocation pathLocation;
};

// mesh FILE   (FILE bare, e.g. column.3vn, or quoted "my mesh.obj")
struct Mesh {
  std::string path;
  SourceLocation location;
  SourceLocation pathLocation;
};

// extrude FILE   (the course's extruded quad-strip: FILE holds its points; bare or quoted)
struct Extrude {
  std::string path;
  SourceLocation location;
  SourceLocation pathLocation;
};

// makePixmap INDEX FILE
struct MakePixmap {
  Expression index;
  std::string path;
  SourceLocation location;
  SourceLocation pathLocation;
};

// backgroundImage FILE
struct BackgroundImage {
  std::string path;
  SourceLocation location;
  SourceLocation pathLocation;
};

// polyhedron { face nx ny nz bx by bz ... }: outward normal and a point on each face plane
struct PolyhedronFace {
  SourceLocation location;  // of `face`
  std::vector<Expression> arguments;  // 6
};
struct Polyhedron {
  SourceLocation location;
  std::vector<PolyhedronFace> faces;
};

// union { ... }, intersection { ... }, difference { ... }: every object made inside is an
// operand (difference: the first minus all the others).
enum class BooleanOperation { unionOf, intersectionOf, differenceOf };
struct BooleanBlock {
  BooleanOperation operation;
  SourceLocation location;  // of the keyword
  Block body;
};

// Inside camera { ... }: eye x y z, look x y z, up x y z, viewAngle deg.
enum class CameraField { eye, look, up, viewAngle };

struct CameraFieldInfo {
  CameraField field;
  std::string_view spelling;
  int arity;  // how many arguments follow (3, or 1 for viewAngle)
  std::string_view parameters;  // what they mean, one word each ("x y z")
};

const CameraFieldInfo& cameraFieldInfo(CameraField field);

struct CameraSetting {
  CameraField field;
  SourceLocation location;
  std::vector<Expression> arguments;
};

struct Camera {
  SourceLocation location;  // of `camera`
  std::vector<CameraSetting> settings;
};

// A statement. Commands, by far the most common, are held inline; every other kind is boxed,
// so that a statement stays small (a 10 MB scene has hundreds of thousands of them). Read
// them through ast::visit, ast::getIf, ast::get and ast::holds, which hide the boxes.
struct Statement {
  using Node = std::variant<Command, std::unique_ptr<Definition>, std::unique_ptr<Use>,
                            std::unique_ptr<Let>, std::unique_ptr<Repeat>, std::unique_ptr<If>,
                            std::unique_ptr<Include>, std::unique_ptr<Mesh>, std::unique_ptr<Extrude>,
                            std::unique_ptr<MakePixmap>, std::unique_ptr<BackgroundImage>,
                            std::unique_ptr<Polyhedron>,
                            std::unique_ptr<BooleanBlock>, std::unique_ptr<Camera>>;
  Node node;

  Statement() = default;
  Statement(Command command) : node(std::move(command)) {}
  template <typename Kind>
    requires(!std::is_same_v<std::decay_t<Kind>, Command> &&
             !std::is_same_v<std::decay_t<Kind>, Statement>)
  Statement(Kind kind) : node(std::make_unique<Kind>(std::move(kind))) {}
};

namespace detail {
template <typename Kind>
const Kind& unboxed(const Kind& node) { return node; }
template <typename Kind>
const Kind& unboxed(const std::unique_ptr<Kind>& node) { return *node; }
template <typename Kind>
using Stored = std::conditional_t<std::is_same_v<Kind, Command>, Command, std::unique_ptr<Kind>>;
}  // namespace detail

// Calls visitor(const Kind&) with the statement's node, whichever kind it is.
template <typename Visitor>
decltype(auto) visit(Visitor&& visitor, const Statement& statement) {
  return std::visit([&](const auto& node) -> decltype(auto) { return visitor(detail::unboxed(node)); },
                    statement.node);
}

// The node if the statement is of that kind, else null.
template <typename Kind>
const Kind* getIf(const Statement& statement) {
  const auto* stored = std::get_if<detail::Stored<Kind>>(&statement.node);
  return stored ? &detail::unboxed(*stored) : nullptr;
}

template <typename Kind>
bool holds(const Statement& statement) {
  return std::holds_alternative<detail::Stored<Kind>>(statement.node);
}

// The node; throws std::bad_variant_access if the statement is of another kind.
template <typename Kind>
const Kind& get(const Statement& statement) {
  return detail::unboxed(std::get<detail::Stored<Kind>>(statement.node));
}

struct Program {
  // Owns the text every location points into. Shared, so that an error can keep its file
  // alive after the program is gone.
  std::vector<std::shared_ptr<const SourceFile>> files;
  Block statements;
};

}  // namespace hillray::ast
