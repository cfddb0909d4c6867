#include "cli/scene_loading.hpp"

#include "grammar/parser.hpp"
#include "interpreter/file_search.hpp"

#include <iostream>

namespace hillray::cli {

LoadedScene loadScene(const SceneInput& input) {
  return loadSceneFrom(input.scene, searchPath(input.includeDirectories), input.teapotTessellation, input.readAccess,
                       true);
}

LoadedScene loadSceneFrom(const std::filesystem::path& scene, const std::vector<std::filesystem::path>& searchDirectories,
                          int teapotTessellation, const ReadAccess& readAccess, bool printWarnings) {
  LoadedScene loaded;
  loaded.program = parseFile(scene);
  EvaluationOptions options;
  options.searchDirectories = searchDirectories;
  options.teapotTessellation = teapotTessellation;
  options.readAccess = readAccess;
  loaded.evaluation = evaluate(loaded.program, options);
  if (printWarnings) {
    for (const Diagnostic& warning : loaded.evaluation.warnings) std::cerr << formatDiagnostic(warning);
  }
  return loaded;
}

}  // namespace hillray::cli
