#pragma once
// A fuzzed scene: the bytes parsed as `scene.sdl` in the scratch directory (scratch_files.hpp)
// and evaluated with small work limits, every error and warning checked (diagnostic_checks.hpp).

#include "fuzz/fuzz_target.hpp"
#include "grammar/ast.hpp"
#include "interpreter/interpreter.hpp"

#include <optional>

namespace hillray::fuzz {

// Each input must finish in milliseconds, also under the sanitizers: these stop a runaway loop
// (or recursion) long before the real limits (interpreter/evaluation_limits.hpp) would.
inline constexpr EvaluationLimits kFuzzEvaluationLimits{100'000, 20'000};

struct FuzzScene {
  ast::Program program;
  Evaluation evaluation;
};

// The evaluated scene; nullopt when the input is an error (checked: a located SourceError) or
// names a file that could be outside the scratch directory (not evaluated). Any other
// exception is a Finding.
std::optional<FuzzScene> loadFuzzScene(Bytes input);

}  // namespace hillray::fuzz
