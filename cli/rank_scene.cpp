#include "cli/rank_scene.hpp"

#include "interpreter/file_search.hpp"

namespace hillray::cli {

namespace fs = std::filesystem;

std::string sceneBundleBytes(const SceneInput& input, const std::vector<fs::path>& filesRead,
                             const NamedValues& names) {
  return cluster::encodeSceneBundle(cluster::bundleScene(input.scene, filesRead, searchPath(input.includeDirectories),
                                                         input.teapotTessellation, names));
}

MirroredScene::MirroredScene(const std::string& bundleBytes, int rank, const ReadAccess& readAccess)
    : mirror_("hillray-rank-" + std::to_string(rank) + "-"),
      moved_(cluster::writeMirror(cluster::decodeSceneBundle(bundleBytes), mirror_.path())),
      search_(moved_.searchDirectories.begin(), moved_.searchDirectories.end()),
      access_(readAccess) {
  // Rank 0 has applied the read policy; here the copies are read under the same rule, the
  // --allow-read directories moved into the mirror as the files were.
  for (fs::path& directory : access_.allowedDirectories) {
    directory = cluster::mirroredPath(mirror_.path(), fs::absolute(directory).lexically_normal().string());
  }
}

LoadedScene MirroredScene::load(int teapotTessellation) const {
  return loadSceneFrom(moved_.scene, search_, teapotTessellation, access_, moved_.names);
}

}  // namespace hillray::cli
