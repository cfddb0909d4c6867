#pragma once
// How commands report errors and warnings on stderr: diagnostics in the file:line:col form,
// coloured when --color says so, and the exit status each kind of failure gives
// (cli/exit_status.hpp).

#include "cli/commands.hpp"
#include "grammar/diagnostic.hpp"

#include <functional>
#include <string_view>
#include <vector>

namespace hillray::cli {

// Whether text on stderr is coloured under `choice`: always, never, or (automatic) when stderr
// is a terminal, the NO_COLOR variable is unset or empty, and TERM is not "dumb".
bool colourOnStderr(ColourChoice choice);

void printDiagnostics(const std::vector<Diagnostic>& diagnostics, const MessageOptions& messages);

// "hillray: error: MESSAGE" on stderr.
void printError(std::string_view message, const MessageOptions& messages);

// Runs `body` and returns its exit status, or: 2 for a UsageError, 1 for a SourceError (every
// diagnostic printed), AlreadyReported or any other exception (its message printed).
int reportingErrors(const MessageOptions& messages, const std::function<int()>& body);

}  // namespace hillray::cli
