#pragma once
// `hillray check SCENE --diagnostics json`: every error and warning as one JSON object on
// stdout, for editors and other tools. The schema is docs/diagnostics-json.md.

#include "grammar/diagnostic.hpp"

#include <string>
#include <vector>

namespace hillray::cli {

// "hillray-diagnostics/1". The files the diagnostics point into must be alive.
std::string diagnosticsToJson(const std::vector<Diagnostic>& diagnostics);

}  // namespace hillray::cli
