#pragma once
// Evaluates an argument expression to a number. Arithmetic is IEEE double; anything that
// would give an infinity or NaN (division by zero, sqrt of a negative, overflow) is an error
// located at the operator or call, never a silent NaN in the scene.

#include "grammar/ast.hpp"
#include "interpreter/environment.hpp"

#include <string>
#include <vector>

namespace hillray {

// Throws SourceError: unknown name or function, wrong argument count, a non-finite result.
double evaluateExpression(const ast::Expression& expression, const Environment& environment);

// Names every built-in function, for documentation and "did you mean" notes.
std::vector<std::string> builtinFunctionNames();
// Names every predefined name (pi, clock).
std::vector<std::string> builtinConstantNames();

}  // namespace hillray
