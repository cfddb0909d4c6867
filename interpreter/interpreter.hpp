#pragma once
// Evaluates a parsed scene script into the scene graph, with Hill's semantics (sdl.md part 1):
// transforms post-multiply the current affine, push/pop save only the matrix, lights are not
// transformed, `use` runs a definition in the caller's state, Hill's defaults throughout;
// and hillray's additions (part 2): expressions, let, repeat, if, parameters, include, box,
// polyhedron, braced Booleans, camera.

#include "grammar/ast.hpp"
#include "grammar/diagnostic.hpp"
#include "interpreter/evaluation_limits.hpp"
#include "interpreter/read_policy.hpp"
#include "render/scene.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hillray {

struct EvaluationOptions {
  // Where `mesh`, `extrude`, `makePixmap` and `include` look after the including file's own directory:
  // the command line's -I directories, then the HILLRAY_PATH entries.
  std::vector<std::filesystem::path> searchDirectories;
  // Which files the scene may read (interpreter/read_policy.hpp): by default only under the
  // main file's directory, the search directories and the current directory.
  ReadAccess readAccess;
  int teapotTessellation = 8;  // quads per Bezier patch side
  EvaluationLimits limits;     // statements executed and objects made (evaluation_limits.hpp)
  // Names bound before the scene runs: `-D NAME=VALUE` and, for --frames, `clock`. A `let` of
  // one of them at the top level of the scene (or of a file it includes there) keeps the value
  // given here; inside a block `let` shadows it as usual (interpreter/environment.hpp).
  std::vector<std::pair<std::string, double>> predefinedNames;
};

inline constexpr std::size_t maxContextNotes = 10;

struct Evaluation {
  Scene scene;
  std::vector<Diagnostic> warnings;
  // Keeps included files (and their definitions) alive as long as the scene and warnings.
  std::vector<std::shared_ptr<const ast::Program>> includedPrograms;
  // Keeps the data files (meshes, strip point files) that warnings point into alive as long.
  std::vector<std::shared_ptr<const SourceFile>> dataFiles;
  // Every file the scene read, each once, in the order first met: the program's own files,
  // then each included, mesh, extrude and pixmap file as found (interpreter/file_search.hpp). What
  // `hillray watch` watches and `render --continue` checks for changes.
  std::vector<std::filesystem::path> filesRead;
};

// Throws SourceError for an error in the script (undefined or redefined def, pop on an empty
// stack, recursive use, a singular transform, a degenerate camera, a missing mesh, ...): the
// first one met, evaluation stops there. Its diagnostic's context lists the `use` and
// `include` statements that led to it, innermost first (at most maxContextNotes of them; a
// note says how many more were left out).
Evaluation evaluate(const ast::Program& program, const EvaluationOptions& options = {});

}  // namespace hillray
