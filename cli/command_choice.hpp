#pragma once
// Which of hillray's commands main.cpp builds for a command line. Building a command is
// adding its options to CLI11, their checks and help included; a render that built all seven
// spent 0.3-0.8 ms and about 30 page faults on the six it did not run (docs/performance.md,
// "What every render pays besides its trace, a second round").

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace hillray::cli {

// hillray's commands, in the order main.cpp adds them (and --help lists them).
inline constexpr std::array<std::string_view, 7> commandNames = {
    "render", "watch", "view", "check", "export-pov", "compare", "accuracy"};

// The commands to build for `arguments` (options files expanded, the program's name left out):
// the one the first argument names, which is then the command that runs (CLI11 takes a
// command only before any other argument at the top level); every command when the first
// argument names none (--help, --help-all and --version list or need them all, and an unknown
// or missing command is refused the same way either way).
std::vector<std::string_view> commandsToBuild(const std::vector<std::string>& arguments);

}  // namespace hillray::cli
