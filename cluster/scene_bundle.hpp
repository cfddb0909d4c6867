#pragma once
// The scene as rank 0 read it, sent to every other rank, so the ranks need not share a file
// system and cannot read different versions of a file: the scene file, every file it read
// (Evaluation::filesRead: includes, meshes, pixmaps) with its bytes, the search directories
// in force (-I, then HILLRAY_PATH), the names bound before the scene runs (-D, and `clock`
// for a frame of --frames) and the options that shape the scene.
//
// A receiving rank writes the files into a scratch directory of its own at the same absolute
// paths below it (`/home/a/scene.sdl` -> `ROOT/home/a/scene.sdl`) and evaluates the scene
// from there with the search directories moved the same way: every name the scene uses then
// resolves, in the same order of places, to a copy of the very file rank 0 read, and a name
// rank 0 did not find in a place is not found there either (only the files read are copied).
// A name written as an absolute path in the scene is not moved: it is read from the
// receiving rank's own file system (docs/cluster.md).

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace hillray::cluster {

struct BundledFile {
  std::string path;   // absolute, lexically normal
  std::string bytes;
};

struct SceneBundle {
  std::string scene;                            // absolute, lexically normal
  std::vector<std::string> searchDirectories;   // absolute, lexically normal, in order
  int teapotTessellation = 8;
  std::vector<std::pair<std::string, double>> names;  // bound before the scene runs, in order
  std::vector<BundledFile> files;               // the scene file first
};

// Reads `filesRead` (the scene's own file among them) as they are now. Throws
// std::runtime_error "cannot read 'PATH' to send to the other ranks: why".
SceneBundle bundleScene(const std::filesystem::path& scene, const std::vector<std::filesystem::path>& filesRead,
                        const std::vector<std::filesystem::path>& searchDirectories, int teapotTessellation,
                        const std::vector<std::pair<std::string, double>>& names);

std::string encodeSceneBundle(const SceneBundle& bundle);
SceneBundle decodeSceneBundle(const std::string& bytes);  // throws std::runtime_error

// `path` (absolute) moved below `root`.
std::filesystem::path mirroredPath(const std::filesystem::path& root, const std::string& path);

// Writes every file of `bundle` at its mirrored path below `root` and creates the mirrored
// search directories; returns the bundle with every path moved below `root`. Throws
// std::runtime_error naming the file it could not write.
SceneBundle writeMirror(const SceneBundle& bundle, const std::filesystem::path& root);

}  // namespace hillray::cluster
