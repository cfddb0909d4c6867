#pragma once
// Options files, as POV-Ray's INI files serve: an argument `@FILE` on the command line is
// replaced by the arguments FILE holds, one option per line:
//
//   # a preview of the animation
//   render
//   scene.sdl
//   --width 320
//   --aa pov1
//   -o previews/frame%03d.png
//   -D radius=1.5
//
// A line that starts with `-` is an option: the word up to the first white space, then the
// rest of the line (trimmed) as its one value, so a value may hold spaces and `#`; a value in
// double quotes has them removed. `--width=320` stays one argument. Any other line is one
// argument as it is (a command, a scene file). Empty lines and lines whose first character
// (after white space) is `#` are ignored. Names in the file are relative to the current
// directory, as on the command line. An options file may name others, 16 deep at most.

#include <string>
#include <vector>

namespace hillray::cli {

inline constexpr int maxOptionsFileDepth = 16;

// The arguments with every `@FILE` expanded. Throws UsageError for a file that cannot be read
// or options files nested more than maxOptionsFileDepth deep.
std::vector<std::string> expandOptionsFiles(const std::vector<std::string>& arguments);

}  // namespace hillray::cli
