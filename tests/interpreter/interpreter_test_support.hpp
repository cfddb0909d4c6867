#pragma once
// Parsing and evaluating a script held in a string, for the interpreter tests.

#include "grammar/parser.hpp"
#include "interpreter/interpreter.hpp"

#include <gtest/gtest.h>

#include <string>

namespace hillray::testing_support {

struct Evaluated {
  ast::Program program;
  Evaluation evaluation;
  const Scene& scene() const { return evaluation.scene; }
};

inline Evaluated run(const std::string& text, const EvaluationOptions& options = {},
                     const std::string& name = "test.sdl") {
  Evaluated result;
  result.program = parseText(text, name);
  result.evaluation = evaluate(result.program, options);
  return result;
}

// The error the script gives (its message, location and notes), or a test failure.
struct ErrorReport {
  std::string message;
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  std::vector<std::string> notes;
  std::string formatted;
};

inline ErrorReport errorOf(const std::string& text, const EvaluationOptions& options = {},
                           const std::string& name = "test.sdl") {
  try {
    run(text, options, name);
  } catch (const SourceError& error) {
    const Diagnostic& d = error.diagnostic();
    return ErrorReport{d.message, d.location.line, d.location.column, d.notes, error.what()};
  }
  ADD_FAILURE() << "no error for: " << text;
  return {};
}

}  // namespace hillray::testing_support
