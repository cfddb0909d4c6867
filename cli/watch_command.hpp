#pragma once
// `hillray watch SCENE -o OUT [render options]`: renders the scene, then again each time the
// scene or a file its evaluation read (includes, meshes, pixmaps) is saved. A save is waited
// out until the files have been quiet for a moment (editors write in several steps); then, when
// a picture is shown, a quick preview (a quarter of the size, no antialiasing) is drawn first,
// then the full image is rendered, written to OUT and drawn. A change during a render abandons
// it and starts again. An error is printed and OUT is left as it was (the last good image);
// the files of the failed evaluation, and the places a missing file was looked for, are
// watched, so the fix is seen. Ctrl-C quits (status 0), the terminal restored.

#include "cli/commands.hpp"

#include <chrono>

namespace hillray::cli {

// How long the watched files must be quiet before a change is rendered.
inline constexpr std::chrono::milliseconds watchSettleTime{150};

int watchCommand(const RenderOptions& options);

}  // namespace hillray::cli
