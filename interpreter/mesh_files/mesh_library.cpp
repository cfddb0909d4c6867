#include "interpreter/mesh_files/mesh_library.hpp"

#include "interpreter/file_search.hpp"

#include "interpreter/mesh_files/hill_mesh_reader.hpp"
#include "interpreter/mesh_files/mesh_text.hpp"
#include "interpreter/mesh_files/obj_mesh_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <iterator>
#include <new>
#include <optional>
#include <string_view>
#include <system_error>

namespace hillray {

namespace fs = std::filesystem;

namespace {

enum class MeshFormat { hill, obj, unknown };

[[noreturn]] void failAt(const SourceLocation& where, std::string message, std::vector<std::string> notes = {}) {
  Diagnostic d;
  d.severity = Severity::error;
  d.location = where;
  d.message = std::move(message);
  d.notes = std::move(notes);
  throw SourceError(std::move(d));
}

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

bool isWholeNumber(std::string_view token) {
  if (token.empty()) return false;
  unsigned long long v;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  return ec == std::errc() && end == token.data() + token.size();
}

// What the first bytes of a file say about its format.
MeshFormat formatByContent(std::string_view head) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (tokens.size() < 3) {
    while (i < head.size() && isBlank(head[i])) ++i;
    if (i >= head.size()) break;
    const std::size_t start = i;
    while (i < head.size() && !isBlank(head[i])) ++i;
    tokens.push_back(head.substr(start, i - start));
  }
  if (tokens.size() == 3 && std::all_of(tokens.begin(), tokens.end(), isWholeNumber)) return MeshFormat::hill;
  if (!tokens.empty()) {
    const std::string_view first = tokens.front();
    static const std::string_view objWords[] = {"v", "vn", "vt", "vp", "f", "o", "g", "s", "l", "p", "mtllib", "usemtl"};
    if (first.front() == '#' || std::find(std::begin(objWords), std::end(objWords), first) != std::end(objWords))
      return MeshFormat::obj;
  }
  return MeshFormat::unknown;
}

std::string lowercaseExtension(const fs::path& path) {
  std::string e = path.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}


}  // namespace

MeshLibrary::MeshLibrary(FileSearch search) : search_(std::move(search)) {}

std::shared_ptr<const TriangleMesh> MeshLibrary::load(const std::string& name, const fs::path& sceneDirectory,
                                                      const SourceLocation& where) {
  const fs::path found = findFile(name, sceneDirectory, search_, where, meshFile);
  std::lock_guard lock(mutex_);
  filesFound_.push_back(found);
  std::error_code ec;
  const fs::path canonical = fs::canonical(found, ec);
  const std::string key = ec ? fs::absolute(found, ec).lexically_normal().string() : canonical.string();
  if (auto cached = cache_.find(key); cached != cache_.end()) return cached->second;
  auto mesh = read(found, found.string(), where);
  cache_.emplace(key, mesh);
  return mesh;
}

std::shared_ptr<const TriangleMesh> MeshLibrary::read(const fs::path& path, const std::string& shownName,
                                                      const SourceLocation& where) {
  std::optional<MeshText> text(MeshText::read(path, shownName, &where));
  MeshFormat format = formatByContent(text->text().substr(0, 4096));
  if (format == MeshFormat::unknown) format = lowercaseExtension(path) == ".obj" ? MeshFormat::obj : MeshFormat::hill;

  MeshData data;
  std::vector<Diagnostic> fileWarnings;
  try {
    data = format == MeshFormat::obj ? readObjMesh(*text) : readHillMesh(*text, &fileWarnings);
  } catch (const std::bad_alloc&) {
    failAt(where, "out of memory reading the mesh file '" + shownName + "' (" + std::to_string(text->text().size()) +
                      " bytes)");
  }
  if (!fileWarnings.empty()) {
    warnedFiles_.push_back(text->sourceFile());
    for (Diagnostic& d : fileWarnings) warnings_.push_back(std::move(d));
  }
  text.reset();  // the text is not needed to build the mesh (warnings keep their SourceFile alive)
  const std::size_t triangles = data.triangles.size();
  std::shared_ptr<const TriangleMesh> mesh;
  try {
    mesh = std::make_shared<const TriangleMesh>(std::move(data), ShapeKind::mesh);
  } catch (const std::bad_alloc&) {
    failAt(where, "out of memory building the mesh of '" + shownName + "' (" + std::to_string(triangles) +
                      " triangles)");
  }
  if (mesh->triangleCount() == 0) {
    Diagnostic d;
    d.severity = Severity::warning;
    d.location = where;
    d.message = "the mesh file '" + shownName + "' has no triangles (or only degenerate ones): it draws nothing";
    warnings_.push_back(std::move(d));
  }
  return mesh;
}

}  // namespace hillray
