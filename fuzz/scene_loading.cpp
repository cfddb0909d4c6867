#include "fuzz/scene_loading.hpp"

#include "fuzz/diagnostic_checks.hpp"
#include "fuzz/scratch_files.hpp"
#include "grammar/parser.hpp"

#include <exception>
#include <string>
#include <typeinfo>

namespace hillray::fuzz {
namespace {

[[noreturn]] void failUnexpected(const char* stage, const std::exception& error) {
  fail(std::string(stage) + " threw " + typeid(error).name() + " instead of a SourceError: " + error.what());
}

// A SourceError's location must point into a file that is still alive when it is caught: the
// scene's own (owned by the program), or one the error keeps alive.
void checkError(const SourceError& error, const ast::Program& program, const char* stage) {
  const SourceFile* file = error.diagnostic().location.file;
  bool alive = file != nullptr && error.file().get() == file;
  for (const auto& owned : program.files) alive = alive || owned.get() == file;
  if (!alive) {
    fail(std::string(stage) + ": the error's location points into a file that neither the program nor "
         "the error keeps alive (" + (file ? "a dangling file" : "no file") + "): " + error.what());
  }
  checkDiagnostic(error.diagnostic(), stage);
}

}  // namespace

std::optional<FuzzScene> loadFuzzScene(Bytes input) {
  FuzzScene scene;
  std::string text(reinterpret_cast<const char*>(input.data()), input.size());
  try {
    scene.program = parseText(std::move(text), (scratchDirectory() / "scene.sdl").string());
  } catch (const SourceError& error) {
    checkError(error, scene.program, "parse");
    return std::nullopt;
  } catch (const std::exception& error) {
    failUnexpected("parse", error);
  }
  if (!namesOnlyScratchFiles(scene.program)) return std::nullopt;

  EvaluationOptions options;
  options.limits = kFuzzEvaluationLimits;
  try {
    scene.evaluation = evaluate(scene.program, options);
  } catch (const SourceError& error) {
    checkError(error, scene.program, "evaluate");
    return std::nullopt;
  } catch (const std::exception& error) {
    failUnexpected("evaluate", error);
  }
  for (const Diagnostic& warning : scene.evaluation.warnings) checkDiagnostic(warning, "warning");
  return scene;
}

}  // namespace hillray::fuzz
