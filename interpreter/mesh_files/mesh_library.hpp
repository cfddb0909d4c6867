#pragma once
// Finds, reads and caches the mesh files a scene names (`mesh FILE`).
//
// Search order for a relative name: the scene file's directory, then each search directory in
// order (the CLI's -I options, then HILLRAY_PATH: interpreter/file_search.hpp). An absolute
// name is used as it is. Not found: a SourceError at the mesh statement listing every place
// searched. Only files the read policy allows are read (interpreter/read_policy.hpp).
//
// Format by content: Hill's format starts with three whole numbers; OBJ with a line starting
// with '#', v, vn, vt, f, o, g, s, l, p, mtllib or usemtl. When the content decides nothing,
// the extension does (.obj: OBJ; anything else: Hill's format, whose reader then reports a
// located error).
//
// Before a file is read it must be a regular file of at most limits::maxMeshFileBytes
// (mesh_file_text.hpp), else a SourceError at the mesh statement; running out of memory while
// reading or building a mesh is one too, naming the file.
//
// A file is read once: meshes are cached by canonical path, so every `mesh` statement naming
// the same file (by whatever relative path) gets the same shared TriangleMesh.

#include "grammar/diagnostic.hpp"
#include "interpreter/file_search.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace hillray {

class MeshLibrary {
 public:
  // `search`: where mesh files are looked for and which may be read (file_search.hpp).
  explicit MeshLibrary(FileSearch search);

  std::shared_ptr<const TriangleMesh> load(const std::string& name, const std::filesystem::path& sceneDirectory,
                                           const SourceLocation& where);

  // Warnings from the files read so far (text after the last face, a mesh without triangles,
  // dropped degenerate triangles). Mesh-file locations stay valid as long as the library.
  const std::vector<Diagnostic>& warnings() const { return warnings_; }
  // The files those warnings point into (an Evaluation keeps them alive after the library).
  const std::vector<std::shared_ptr<const SourceFile>>& warnedFiles() const { return warnedFiles_; }

  const std::vector<std::filesystem::path>& searchDirectories() const { return search_.directories; }

  // The file each load() call found, one entry per call (cached or not), in call order.
  const std::vector<std::filesystem::path>& filesFound() const { return filesFound_; }

 private:
  std::shared_ptr<const TriangleMesh> read(const std::filesystem::path& path, const std::string& shownName,
                                           const SourceLocation& where);

  FileSearch search_;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> cache_;  // by canonical path
  std::vector<std::shared_ptr<const SourceFile>> warnedFiles_;         // keep warning locations valid
  std::vector<Diagnostic> warnings_;
  std::vector<std::filesystem::path> filesFound_;
  std::mutex mutex_;
};

}  // namespace hillray
