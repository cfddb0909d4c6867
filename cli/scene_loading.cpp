#include "cli/scene_loading.hpp"

#include "grammar/parser.hpp"
#include "interpreter/file_search.hpp"

#include <iostream>

namespace hillray::cli {

LoadedScene loadScene(const SceneInput& input) {
  LoadedScene loaded;
  loaded.program = parseFile(input.scene);
  EvaluationOptions options;
  options.searchDirectories = searchPath(input.includeDirectories);
  options.teapotTessellation = input.teapotTessellation;
  options.readAccess = input.readAccess;
  loaded.evaluation = evaluate(loaded.program, options);
  for (const Diagnostic& warning : loaded.evaluation.warnings) {
    std::cerr << formatDiagnostic(warning);
  }
  return loaded;
}

}  // namespace hillray::cli
