#pragma once
// The command line of the terminal workflow (docs/terminal.md): render's --preview,
// --continue, --region and --crop; `hillray watch`'s options besides those every render
// takes; `hillray view`. Like main.cpp, this file is part of the `hillray` binary, the only
// code that knows CLI11.

#include "cli/commands.hpp"
#include "cli/view_command.hpp"

#include <CLI/CLI.hpp>

namespace hillray::cli {

// --preview, --continue, --region, --crop on `render`.
void addRenderTerminalOptions(CLI::App& render, RenderOptions& options);

// On `watch`, the options of `render` that main.cpp does not add through its shared helpers
// (scene input, size, antialiasing): -o, --threads, --stats, --no-shadows, --max-depth,
// --bit-depth, --alpha, --preview, --region, --crop.
void addWatchOptions(CLI::App& watch, RenderOptions& options);

inline constexpr const char* watchSummary =
    "render a scene again each time it or a file it reads is saved, showing it in the terminal";

// The `view` subcommand.
CLI::App* addViewCommand(CLI::App& app, ViewOptions& options);

}  // namespace hillray::cli
