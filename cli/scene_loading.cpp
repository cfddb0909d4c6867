#include "cli/scene_loading.hpp"

#include "grammar/parser.hpp"
#include "interpreter/file_search.hpp"

#include <iostream>
#include <new>
#include <stdexcept>

namespace hillray::cli {

LoadedScene loadScene(const SceneInput& input) {
  LoadedScene loaded;
  try {
    loaded.program = parseFile(input.scene);
  } catch (const std::bad_alloc&) {
    throw std::runtime_error("out of memory reading and parsing scene file '" + input.scene.string() + "'");
  }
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
