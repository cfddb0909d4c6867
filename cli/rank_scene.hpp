#pragma once
// The scene of an MPI job as it travels from rank 0 to the others (docs/cluster.md): rank 0
// bundles the scene file and every file it read (cluster/scene_bundle.hpp); each other rank
// writes them into a scratch directory of its own and loads the scene from there, with the
// search directories, --allow-read directories and names rank 0 used. Shared by the
// distributed render (distributed_render.hpp) and accuracy (accuracy/distributed_accuracy.hpp).

#include "cli/commands.hpp"
#include "cli/scene_loading.hpp"
#include "cluster/scene_bundle.hpp"
#include "platform/temporary_directory.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hillray::cli {

// Rank 0: the message for the others, the scene `input` names having read `filesRead`, with
// `names` bound before it ran. Throws std::runtime_error if a file cannot be read.
std::string sceneBundleBytes(const SceneInput& input, const std::vector<std::filesystem::path>& filesRead,
                             const NamedValues& names);

// Another rank: rank 0's message written out below a scratch directory (removed with this).
class MirroredScene {
 public:
  // Throws std::runtime_error for a malformed message or a file it cannot write.
  MirroredScene(const std::string& bundleBytes, int rank, const ReadAccess& readAccess);

  // The scene loaded from the copies, with the names rank 0 bound (throws SourceError).
  LoadedScene load(int teapotTessellation) const;
  LoadedScene load() const { return load(moved_.teapotTessellation); }

  const NamedValues& names() const { return moved_.names; }
  int teapotTessellation() const { return moved_.teapotTessellation; }

 private:
  platform::TemporaryDirectory mirror_;
  cluster::SceneBundle moved_;
  std::vector<std::filesystem::path> search_;
  ReadAccess access_;
};

}  // namespace hillray::cli
