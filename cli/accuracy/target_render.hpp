#pragma once
// `hillray render --target-rmse E | --time-budget S [--verify]`: the pilot (pilot.hpp) chooses
// the dials' settings; they are printed with the predicted error and time, the scene is
// rendered with them and written; with --verify the converged reference of every live dial is
// rendered too and the achieved error printed. The chosen settings replace --aa and its
// options, --max-depth and --teapot-tessellation.

#include "cli/commands.hpp"

namespace hillray::cli {

// Throws what renderCommand reports (SourceError, std::exception).
int renderToGoal(const RenderOptions& options);

}  // namespace hillray::cli
