#pragma once
// Parsing and evaluating the scene a command names, as every command does it.

#include "cli/commands.hpp"
#include "grammar/ast.hpp"
#include "interpreter/interpreter.hpp"

namespace hillray::cli {

// A loaded scene: the program must outlive the scene, whose provenance points into it.
struct LoadedScene {
  ast::Program program;
  Evaluation evaluation;
};

// Parses and evaluates `input` (throws SourceError); prints the warnings on stderr.
LoadedScene loadScene(const SceneInput& input);

}  // namespace hillray::cli
