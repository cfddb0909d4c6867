#pragma once
// Evaluates a parsed scene script into the scene graph, with Hill's semantics (sdl.md part 1):
// transforms post-multiply the current affine, push/pop save only the matrix, lights are not
// transformed, `use` runs a definition in the caller's state, Hill's defaults throughout.

#include "grammar/ast.hpp"
#include "grammar/diagnostic.hpp"
#include "render/scene.hpp"

#include <vector>

namespace hillray {

struct Evaluation {
  Scene scene;
  std::vector<Diagnostic> warnings;
};

// Throws SourceError for an error in the script (undefined or redefined def, pop on an empty
// stack, recursive use, a singular transform, a degenerate camera, ...).
Evaluation evaluate(const ast::Program& program);

}  // namespace hillray
