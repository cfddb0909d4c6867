#include "interpreter/mesh_files/mesh_library.hpp"

#include "interpreter/mesh_files/hill_mesh_reader.hpp"
#include "interpreter/mesh_files/obj_mesh_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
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

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

}  // namespace

std::vector<fs::path> meshSearchPath(const std::vector<fs::path>& includeDirectories) {
  std::vector<fs::path> result = includeDirectories;
  if (const char* env = std::getenv("HILLRAY_PATH")) {
    std::string_view rest(env);
    while (true) {
      const std::size_t colon = rest.find(':');
      const std::string_view entry = rest.substr(0, colon);
      if (!entry.empty()) result.emplace_back(std::string(entry));
      if (colon == std::string_view::npos) break;
      rest.remove_prefix(colon + 1);
    }
  }
  return result;
}

MeshLibrary::MeshLibrary(std::vector<fs::path> searchDirectories) : searchDirectories_(std::move(searchDirectories)) {}

std::shared_ptr<const TriangleMesh> MeshLibrary::load(const std::string& name, const fs::path& sceneDirectory,
                                                      const SourceLocation& where) {
  if (name.empty()) failAt(where, "the mesh file name is empty");
  if (name.size() > maxNameBytes)
    failAt(where, "the mesh file name is " + std::to_string(name.size()) + " bytes long; the limit is " +
                      std::to_string(maxNameBytes));
  if (name.find('\0') != std::string::npos) failAt(where, "the mesh file name contains a NUL byte");

  const fs::path given(name);
  std::vector<fs::path> candidates;
  if (given.is_absolute()) {
    candidates.push_back(given);
  } else {
    candidates.push_back(sceneDirectory.empty() ? given : sceneDirectory / given);
    for (const fs::path& dir : searchDirectories_) candidates.push_back(dir / given);
  }

  std::lock_guard lock(mutex_);
  for (const fs::path& candidate : candidates) {
    if (!isFile(candidate)) continue;
    std::error_code ec;
    fs::path canonical = fs::canonical(candidate, ec);
    const std::string key = ec ? fs::absolute(candidate, ec).lexically_normal().string() : canonical.string();
    if (auto found = cache_.find(key); found != cache_.end()) return found->second;
    auto mesh = read(candidate, candidate.string(), where);
    cache_.emplace(key, mesh);
    return mesh;
  }
  std::vector<std::string> notes;
  for (const fs::path& candidate : candidates) notes.push_back("searched: " + candidate.string());
  if (!given.is_absolute())
    notes.push_back("the search path is the scene's directory, then -I directories, then HILLRAY_PATH");
  failAt(where, "cannot find the mesh file '" + name + "'", std::move(notes));
}

std::shared_ptr<const TriangleMesh> MeshLibrary::read(const fs::path& path, const std::string& shownName,
                                                      const SourceLocation& where) {
  std::ifstream in(path, std::ios::binary);
  if (!in) failAt(where, "cannot open the mesh file '" + shownName + "'");
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));

  MeshFormat format = formatByContent(head);
  if (format == MeshFormat::unknown) format = lowercaseExtension(path) == ".obj" ? MeshFormat::obj : MeshFormat::hill;

  MeshData data;
  if (format == MeshFormat::obj) {
    in.close();
    data = readObjMesh(path);
  } else {
    auto file = std::make_shared<SourceFile>();
    file->name = shownName;
    in.clear();
    in.seekg(0);
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) failAt(where, "cannot read the mesh file '" + shownName + "'");
    file->text = std::move(text).str();
    std::vector<Diagnostic> fileWarnings;
    data = readHillMesh(file, &fileWarnings);
    if (!fileWarnings.empty()) {
      warnedFiles_.push_back(file);
      for (Diagnostic& d : fileWarnings) warnings_.push_back(std::move(d));
    }
  }
  auto mesh = std::make_shared<const TriangleMesh>(std::move(data), "mesh");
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
