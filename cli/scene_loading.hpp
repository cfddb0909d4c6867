#pragma once
// Parsing and evaluating the scene a command names, as every command does it.

#include "cli/commands.hpp"
#include "grammar/ast.hpp"
#include "interpreter/interpreter.hpp"

#include <filesystem>
#include <vector>

namespace hillray::cli {

// A loaded scene: the program must outlive the scene, whose provenance points into it.
struct LoadedScene {
  ast::Program program;
  Evaluation evaluation;
};

// Parses and evaluates `input` (throws SourceError); prints the warnings on stderr.
LoadedScene loadScene(const SceneInput& input);

// Parses and evaluates `scene` with exactly these search directories (HILLRAY_PATH is not
// added) and read access (interpreter/read_policy.hpp); prints the warnings on stderr only if `printWarnings`. A distributed render's other
// ranks load the scene rank 0 sent them this way (cli/distributed_render.hpp).
LoadedScene loadSceneFrom(const std::filesystem::path& scene, const std::vector<std::filesystem::path>& searchDirectories,
                          int teapotTessellation, const ReadAccess& readAccess, bool printWarnings);

}  // namespace hillray::cli
