#pragma once
// Evaluates a parsed scene script into the scene graph, with Hill's semantics (sdl.md part 1):
// transforms post-multiply the current affine, push/pop save only the matrix, lights are not
// transformed, `use` runs a definition in the caller's state, Hill's defaults throughout;
// and hillray's additions (part 2): expressions, let, repeat, if, parameters, include, box,
// polyhedron, braced Booleans, camera.

#include "grammar/ast.hpp"
#include "grammar/diagnostic.hpp"
#include "interpreter/read_policy.hpp"
#include "render/scene.hpp"

#include <filesystem>
#include <memory>
#include <vector>

namespace hillray {

struct EvaluationOptions {
  // Where `mesh`, `makePixmap` and `include` look after the including file's own directory:
  // the command line's -I directories, then the HILLRAY_PATH entries.
  std::vector<std::filesystem::path> searchDirectories;
  // Which files the scene may read (interpreter/read_policy.hpp): by default only under the
  // main file's directory, the search directories and the current directory.
  ReadAccess readAccess;
  int teapotTessellation = 8;  // quads per Bezier patch side
};

struct Evaluation {
  Scene scene;
  std::vector<Diagnostic> warnings;
  // Keeps included files (and their definitions) alive as long as the scene and warnings.
  std::vector<std::shared_ptr<const ast::Program>> includedPrograms;
  // Every file the scene read, each once, in the order first met: the program's own files,
  // then each included, mesh and pixmap file as found (interpreter/file_search.hpp). What
  // `hillray watch` watches and `render --continue` checks for changes.
  std::vector<std::filesystem::path> filesRead;
};

// Throws SourceError for an error in the script (undefined or redefined def, pop on an empty
// stack, recursive use, a singular transform, a degenerate camera, a missing mesh, ...).
Evaluation evaluate(const ast::Program& program, const EvaluationOptions& options = {});

}  // namespace hillray
