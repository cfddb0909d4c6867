#include "cli/error_reporting.hpp"

#include "cli/exit_status.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <new>
#include <string>

namespace hillray::cli {

bool colourOnStderr(ColourChoice choice) {
  switch (choice) {
    case ColourChoice::always: return true;
    case ColourChoice::never: return false;
    case ColourChoice::automatic: break;
  }
  if (isatty(STDERR_FILENO) == 0) return false;
  const char* noColour = std::getenv("NO_COLOR");  // https://no-color.org
  if (noColour != nullptr && *noColour != '\0') return false;
  const char* term = std::getenv("TERM");
  return term == nullptr || std::strcmp(term, "dumb") != 0;
}

void printDiagnostics(const std::vector<Diagnostic>& diagnostics, const MessageOptions& messages) {
  const DiagnosticStyle style{colourOnStderr(messages.colour)};
  for (const Diagnostic& diagnostic : diagnostics) std::cerr << formatDiagnostic(diagnostic, style);
  std::cerr.flush();
}

void printError(std::string_view message, const MessageOptions& messages) {
  const bool colour = colourOnStderr(messages.colour);
  std::cerr << "hillray: " << (colour ? "\x1b[1;31merror:\x1b[0m " : "error: ") << message << "\n";
}

int reportingErrors(const MessageOptions& messages, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& error) {
    printError(error.what(), messages);
    return exitUsageError;
  } catch (const SourceError& error) {
    // The error keeps the file its diagnostics point into alive (or they outlive it).
    printDiagnostics(error.diagnostics(), messages);
  } catch (const AlreadyReported&) {
  } catch (const std::bad_alloc&) {
    // Where memory can run out, the code says what it was building (the scene's statement, a
    // mesh, the image); this is only what is left.
    printError("out of memory", messages);
  } catch (const std::exception& error) {
    printError(error.what(), messages);
  }
  return exitSceneError;
}

}  // namespace hillray::cli
