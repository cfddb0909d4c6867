#include "cluster/scene_bundle.hpp"

#include "cluster/byte_stream.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hillray::cluster {

namespace fs = std::filesystem;

namespace {

std::string normalAbsolute(const fs::path& path) { return fs::absolute(path).lexically_normal().string(); }

std::string readWhole(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  if (in) bytes << in.rdbuf();
  if (!in || in.bad()) {
    throw std::runtime_error("cannot read '" + path.string() + "' to send to the other ranks: " +
                             std::strerror(errno));
  }
  return bytes.str();
}

}  // namespace

SceneBundle bundleScene(const fs::path& scene, const std::vector<fs::path>& filesRead,
                        const std::vector<fs::path>& searchDirectories, int teapotTessellation,
                        const std::vector<std::pair<std::string, double>>& names) {
  SceneBundle bundle;
  bundle.scene = normalAbsolute(scene);
  bundle.teapotTessellation = teapotTessellation;
  bundle.names = names;
  for (const fs::path& directory : searchDirectories) bundle.searchDirectories.push_back(normalAbsolute(directory));
  bool sceneSeen = false;
  for (const fs::path& file : filesRead) sceneSeen = sceneSeen || normalAbsolute(file) == bundle.scene;
  if (!sceneSeen) bundle.files.push_back({bundle.scene, readWhole(scene)});
  for (const fs::path& file : filesRead) bundle.files.push_back({normalAbsolute(file), readWhole(file)});
  return bundle;
}

std::string encodeSceneBundle(const SceneBundle& bundle) {
  ByteWriter out;
  out.putText(bundle.scene);
  out.put<std::int32_t>(bundle.teapotTessellation);
  out.put<std::uint64_t>(bundle.searchDirectories.size());
  for (const std::string& directory : bundle.searchDirectories) out.putText(directory);
  out.put<std::uint64_t>(bundle.names.size());
  for (const auto& [name, value] : bundle.names) {
    out.putText(name);
    out.put<double>(value);
  }
  out.put<std::uint64_t>(bundle.files.size());
  for (const BundledFile& file : bundle.files) {
    out.putText(file.path);
    out.putText(file.bytes);
  }
  return out.take();
}

SceneBundle decodeSceneBundle(const std::string& bytes) {
  ByteReader in(bytes, "scene");
  SceneBundle bundle;
  bundle.scene = in.getText();
  bundle.teapotTessellation = in.get<std::int32_t>();
  const auto directories = in.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < directories && in.left() > 0; ++i) bundle.searchDirectories.push_back(in.getText());
  const auto names = in.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < names && in.left() > 0; ++i) {
    std::string name = in.getText();
    bundle.names.emplace_back(std::move(name), in.get<double>());
  }
  const auto files = in.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < files && in.left() > 0; ++i) {
    BundledFile file;
    file.path = in.getText();
    file.bytes = in.getText();
    bundle.files.push_back(std::move(file));
  }
  if (bundle.searchDirectories.size() != directories || bundle.names.size() != names ||
      bundle.files.size() != files) {
    throw std::runtime_error("a malformed scene message");
  }
  in.finish();
  return bundle;
}

fs::path mirroredPath(const fs::path& root, const std::string& path) {
  return root / fs::path(path).relative_path();
}

SceneBundle writeMirror(const SceneBundle& bundle, const fs::path& root) {
  SceneBundle moved = bundle;
  moved.scene = mirroredPath(root, bundle.scene).string();
  for (std::string& directory : moved.searchDirectories) {
    const fs::path path = mirroredPath(root, directory);
    std::error_code error;
    fs::create_directories(path, error);  // an empty place to look, as it was on rank 0 (or not there)
    directory = path.string();
  }
  for (BundledFile& file : moved.files) {
    const fs::path path = mirroredPath(root, file.path);
    std::error_code error;
    fs::create_directories(path.parent_path(), error);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(file.bytes.data(), static_cast<std::streamsize>(file.bytes.size()));
    out.close();
    if (!out) throw std::runtime_error("cannot write the scene's file '" + path.string() + "': " + std::strerror(errno));
    file.path = path.string();
    file.bytes.clear();
  }
  return moved;
}

}  // namespace hillray::cluster
