#pragma once
// The parts of the man page hillray.1 that come from the command line itself: `hillray
// --man-sections` prints them as a help2man include file (help2man(1), "INCLUDE FILES"), and
// the build (cli/CMakeLists.txt) passes it to help2man after cli/hillray.h2m, which holds the
// prose (DESCRIPTION, ENVIRONMENT, FILES, EXAMPLES, SEE ALSO). Generated here, from the CLI11
// tree main.cpp builds and the exit status table (exit_status.hpp):
//   SYNOPSIS     one line per command, with its positional arguments;
//   COMMANDS     (the end of DESCRIPTION) per command its summary, its arguments, its own
//                options, and the groups of shared options it takes;
//   OPTIONS      the options without a command (--help, --version, --help-all), then each
//                named group of shared options (Scene input, Image size, Antialiasing) once;
//   EXIT STATUS  the table of exit_status.hpp.
// So an option added to the command line is in the man page without anyone writing it there.
// Like main.cpp, this file is part of the `hillray` binary, the only code that knows CLI11.

#include <CLI/CLI.hpp>

#include <string>

namespace hillray::cli {

// The flag main.cpp answers, before parsing, with manPageSections (not in --help: it is for
// the build).
inline constexpr const char* manSectionsFlag = "--man-sections";

// The help2man include text for `app` (the whole command line, subcommands added).
std::string manPageSections(const CLI::App& app);

// `text` as roff running text: backslashes and hyphens escaped, a leading `.` or `'` made
// literal, so an option's help prints as it reads in --help.
std::string roffText(const std::string& text);

}  // namespace hillray::cli
