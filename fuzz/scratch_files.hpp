#pragma once
// Where the fuzz targets' files are: one directory per process, made under the system's
// temporary directory the first time it is asked for and removed (with what is in it) at exit.
//
// A fuzzed scene is parsed as the file `scene.sdl` of that directory (the file itself is not
// written), with no search directories (no -I, HILLRAY_PATH not read), so its `include`,
// `mesh` and `makePixmap` look in that directory and nowhere else, and find the few small
// files of scratchFiles() (an include, one that includes itself, one with an error, meshes of
// both formats, a pixmap). A scene that names a file by a path that could leave the directory
// (absolute, or with a '/', or `.` or `..`) is not evaluated: no target ever reads a file of
// the machine it runs on.

#include "grammar/ast.hpp"

#include <filesystem>
#include <span>
#include <string_view>

namespace hillray::fuzz {

struct ScratchFile {
  std::string_view name;
  std::string_view content;
};

// The files the directory holds; the scene dictionary (dictionaries.hpp) names them.
std::span<const ScratchFile> scratchFiles();

// The directory, with scratchFiles() written in it.
const std::filesystem::path& scratchDirectory();

// Whether `name`, looked for in the scratch directory, names an entry of it: not empty of
// meaning (".", ".."), with no '/' (so neither absolute nor reaching into another directory).
bool staysInScratchDirectory(std::string_view name);

// Whether every file the program names (include, mesh, makePixmap, in any block) does.
bool namesOnlyScratchFiles(const ast::Program& program);

}  // namespace hillray::fuzz
