#include "cli/scene_loading.hpp"

#include "cli/error_reporting.hpp"
#include "cli/exit_status.hpp"
#include "grammar/keyword_table.hpp"
#include "grammar/parser.hpp"
#include "interpreter/environment.hpp"
#include "interpreter/expression_evaluator.hpp"
#include "interpreter/file_search.hpp"

#include <algorithm>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string_view>

namespace hillray::cli {
namespace {

bool isNameText(std::string_view text) {
  const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  if (text.empty() || !letter(text.front())) return false;
  return std::all_of(text.begin(), text.end(),
                     [&](char c) { return letter(c) || digit(c) || c == '.' || c == '_'; });
}

// "the scene has no light" and "... makes no object", at the scene file.
void addSceneWarnings(const ast::Program& program, Evaluation& evaluation) {
  const SourceLocation file{program.files.empty() ? nullptr : program.files.front().get(), 0, 0};
  if (evaluation.scene.lights.empty()) {
    evaluation.warnings.push_back(Diagnostic{
        Severity::warning, file,
        "the scene has no light: only ambient and emissive colour will show",
        {"note: add one with `light x y z r g b`"}});
  }
  if (evaluation.scene.objects.empty()) {
    evaluation.warnings.push_back(Diagnostic{Severity::warning, file,
                                             "the scene makes no object: the image is the background",
                                             {}});
  }
}

}  // namespace

NamedValues commandLineNames(const std::vector<std::string>& definitions) {
  NamedValues names;
  Environment environment;
  for (const std::string& definition : definitions) {
    const std::size_t equals = definition.find('=');
    if (equals == std::string::npos) {
      throw UsageError("-D " + definition + ": expected NAME=VALUE");
    }
    const std::string name = definition.substr(0, equals);
    if (!isNameText(name)) {
      throw UsageError("-D " + definition + ": `" + name +
                       "` is not a name (a letter, then letters, digits, `.` or `_`)");
    }
    if (ast::isReservedWord(name)) {
      throw UsageError("-D " + definition + ": `" + name + "` is a keyword, not a name");
    }
    double value = 0.0;
    try {
      const ParsedExpression parsed = parseExpressionText(definition.substr(equals + 1), "-D " + name);
      value = evaluateExpression(parsed.expression, environment);
    } catch (const SourceError& error) {
      // The value is short: its message, without the line and caret of a scene's.
      std::string what = "-D " + definition + ": " + error.diagnostic().message;
      for (const std::string& note : error.diagnostic().notes) what += "\n" + note;
      throw UsageError(what);
    }
    environment.bind(name, value);
    const auto earlier = std::find_if(names.begin(), names.end(),
                                      [&](const auto& named) { return named.first == name; });
    if (earlier != names.end()) {
      earlier->second = value;  // the last -D of a name counts
    } else {
      names.emplace_back(name, value);
    }
  }
  return names;
}

Evaluation evaluateScene(const ast::Program& program, const SceneInput& input,
                         const NamedValues& names) {
  EvaluationOptions options;
  options.searchDirectories = searchPath(input.includeDirectories);
  options.teapotTessellation = input.teapotTessellation;
  options.readAccess = input.readAccess;
  options.predefinedNames = names;
  Evaluation evaluation = evaluate(program, options);
  addSceneWarnings(program, evaluation);
  return evaluation;
}

std::vector<Diagnostic> warningsAsErrors(std::vector<Diagnostic> warnings) {
  for (Diagnostic& diagnostic : warnings) {
    diagnostic.severity = Severity::error;
    diagnostic.notes.push_back("note: an error because of --warnings-as-errors");
  }
  return warnings;
}

void reportWarnings(const std::vector<Diagnostic>& warnings, const MessageOptions& messages) {
  if (warnings.empty()) return;
  if (messages.warningsAsErrors) {
    printDiagnostics(warningsAsErrors(warnings), messages);
    throw AlreadyReported();
  }
  printDiagnostics(warnings, messages);
}

NamedValues mergedNames(NamedValues base, const NamedValues& extra) {
  for (const auto& named : extra) {
    // (Not a structured binding: clang before 16 cannot capture one in a lambda.)
    std::erase_if(base, [&](const auto& earlier) { return earlier.first == named.first; });
    base.push_back(named);
  }
  return base;
}

ast::Program parseSceneFile(const std::filesystem::path& scene) {
  try {
    return parseFile(scene);
  } catch (const std::bad_alloc&) {
    throw std::runtime_error("out of memory reading and parsing scene file '" + scene.string() + "'");
  }
}

LoadedScene loadScene(const SceneInput& input, const NamedValues& extraNames) {
  const NamedValues names = mergedNames(commandLineNames(input.definitions), extraNames);
  LoadedScene loaded;
  loaded.program = parseSceneFile(input.scene);
  loaded.evaluation = evaluateScene(loaded.program, input, names);
  reportWarnings(loaded.evaluation.warnings, input.messages);
  return loaded;
}

}  // namespace hillray::cli
