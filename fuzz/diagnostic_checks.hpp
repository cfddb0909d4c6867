#pragma once
// What the project promises about every error and warning it prints (docs/language.md,
// Errors and warnings), as checks the fuzz targets apply to each diagnostic they meet:
// - it is located in a file whose text it can quote: a line of that text and a column within
//   that line or just past its end (the end of the file, an unclosed block);
// - its message and notes are printable ASCII (a name or token from the input is quoted
//   with shownText, so no control byte of the input reaches the terminal), and its message
//   is short (a quoted token is cut to 40 bytes);
// - formatDiagnostic prints it, the source line cut to a short window around the caret.
// A broken promise is a Finding (fuzz_target.hpp) naming `context`.

#include "grammar/diagnostic.hpp"

#include <string_view>

namespace hillray::fuzz {

void checkDiagnostic(const Diagnostic& diagnostic, std::string_view context);

}  // namespace hillray::fuzz
