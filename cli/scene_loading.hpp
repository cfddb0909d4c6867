#pragma once
// Parsing and evaluating the scene a command names, as every command does it: the names the
// command line binds (-D NAME=VALUE), the warnings about the scene as a whole (no light, no
// object), and --warnings-as-errors.

#include "cli/commands.hpp"
#include "grammar/ast.hpp"
#include "interpreter/interpreter.hpp"

#include <string>
#include <utility>
#include <vector>

namespace hillray::cli {

using NamedValues = std::vector<std::pair<std::string, double>>;

// A loaded scene: the program must outlive the scene, whose provenance points into it.
struct LoadedScene {
  ast::Program program;
  Evaluation evaluation;
};

// The -D definitions, each NAME=VALUE: NAME a name the language allows (a letter, then letters,
// digits, `.` or `_`; not a keyword), VALUE one expression, evaluated with pi, clock and the
// names defined before it. Throws UsageError (the value's own errors are located in it).
NamedValues commandLineNames(const std::vector<std::string>& definitions);

// `base` with each of `extra` added, or replacing the value of the same name.
NamedValues mergedNames(NamedValues base, const NamedValues& extra);

// Evaluates `program` with `names` bound before it runs (EvaluationOptions::predefinedNames);
// adds the warnings about the whole scene (no light, no object), located at the scene file.
// Prints nothing; throws SourceError.
Evaluation evaluateScene(const ast::Program& program, const SceneInput& input,
                         const NamedValues& names);

// Prints the warnings on stderr; under --warnings-as-errors prints them as errors and throws
// AlreadyReported.
void reportWarnings(const std::vector<Diagnostic>& warnings, const MessageOptions& messages);

// The warnings as errors, with a note saying why (--warnings-as-errors).
std::vector<Diagnostic> warningsAsErrors(std::vector<Diagnostic> warnings);

// parseFile, with running out of memory named as reading and parsing this scene.
ast::Program parseSceneFile(const std::filesystem::path& scene);

// Parses the scene and evaluates it with the -D names and `extraNames` (clock, for --frames),
// then reports its warnings. Throws SourceError, UsageError, AlreadyReported.
LoadedScene loadScene(const SceneInput& input, const NamedValues& extraNames = {});

}  // namespace hillray::cli
