#include "fuzz/seed_sources.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace hillray::fuzz {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// Regular files under `directory` (recursively) whose extension is one of `extensions` (all
// files for an empty list), sorted; nothing if the directory does not exist.
std::vector<fs::path> filesUnder(const fs::path& directory, const std::vector<std::string>& extensions) {
  std::vector<fs::path> files;
  std::error_code error;
  if (!fs::is_directory(directory, error)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(directory, error)) {
    if (!entry.is_regular_file(error)) continue;
    const std::string extension = entry.path().extension().string();
    if (extensions.empty() || std::find(extensions.begin(), extensions.end(), extension) != extensions.end()) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// A name for a seed from its path relative to `base`: "tests/golden/shapes/cube.sdl" gives
// "tests_golden_shapes_cube.sdl".
std::string seedName(const fs::path& file, const fs::path& base) {
  std::string name = file.lexically_relative(base).generic_string();
  std::replace(name.begin(), name.end(), '/', '_');
  return name;
}

void addFiles(std::vector<SeedInput>& seeds, const fs::path& base, const fs::path& directory,
              const std::vector<std::string>& extensions) {
  for (const fs::path& file : filesUnder(directory, extensions)) seeds.push_back({seedName(file, base), readFile(file)});
}

// The inputs of the tests in `files` (folders, or single files) that call `helpers`; every
// literal of a few words in them for no helpers.
void addTestInputs(std::vector<SeedInput>& seeds, const fs::path& sourceDirectory, const std::vector<std::string>& files,
                   const std::vector<std::string>& helpers) {
  for (const std::string& name : files) {
    std::vector<fs::path> sources = filesUnder(sourceDirectory / name, {".cpp", ".hpp"});
    std::error_code error;
    if (fs::is_regular_file(sourceDirectory / name, error)) sources.push_back(sourceDirectory / name);
    for (const fs::path& file : sources) {
      int count = 0;
      for (std::string& text : testSourceInputs(readFile(file), helpers)) {
        seeds.push_back({seedName(file, sourceDirectory) + "-" + std::to_string(++count), std::move(text)});
      }
    }
  }
}

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The literal starting at source[i] == '"'; i ends just past its closing quote.
std::string decodeLiteral(const std::string& source, std::size_t& i) {
  std::string text;
  for (++i; i < source.size() && source[i] != '"'; ++i) {
    if (source[i] != '\\' || i + 1 >= source.size()) {
      text += source[i];
      continue;
    }
    const char escaped = source[++i];
    switch (escaped) {
      case 'n': text += '\n'; break;
      case 't': text += '\t'; break;
      case 'r': text += '\r'; break;
      case 'f': text += '\f'; break;
      case 'v': text += '\v'; break;
      case '0': text += '\0'; break;
      case 'x': {
        int value = 0;
        while (i + 1 < source.size() && hexValue(source[i + 1]) >= 0) value = value * 16 + hexValue(source[++i]);
        text += static_cast<char>(value);
        break;
      }
      default: text += escaped; break;  // \\, \", \'
    }
  }
  ++i;
  return text;
}

}  // namespace

std::vector<std::string> testSourceInputs(const std::string& source, const std::vector<std::string>& helpers) {
  std::vector<std::string> inputs;
  // The literals (adjacent ones joined) that start at `i`, if there are any.
  const auto literalsAt = [&](std::size_t i) {
    std::string text;
    while (true) {
      while (i < source.size() && std::isspace(static_cast<unsigned char>(source[i]))) ++i;
      if (i >= source.size() || source[i] != '"') break;
      text += decodeLiteral(source, i);
    }
    return text;
  };
  if (helpers.empty()) {
    // Every literal of a few words: the mesh tests write their texts in variables too.
    for (std::size_t i = 0; i < source.size(); ++i) {
      if (source[i] == '/' && i + 1 < source.size() && source[i + 1] == '/') {
        i = source.find('\n', i);  // a comment
        if (i == std::string::npos) break;
      } else if (source[i] == '\'') {
        i += source[i + 1] == '\\' ? 3 : 2;  // a character literal such as '"'
      } else if (source[i] == '"') {
        std::size_t end = i;
        std::string text;
        while (end < source.size() && source[end] == '"') {
          text += decodeLiteral(source, end);
          while (end < source.size() && std::isspace(static_cast<unsigned char>(source[end]))) ++end;
        }
        if (text.size() >= 6 && text.find_first_of(" \t\n") != std::string::npos) inputs.push_back(std::move(text));
        i = end - 1;
      }
    }
    return inputs;
  }
  for (const std::string& helper : helpers) {
    const std::string call = helper + "(";
    for (std::size_t at = source.find(call); at != std::string::npos; at = source.find(call, at + 1)) {
      // A whole word: `run(` but not `rerun(`.
      if (at > 0 && (std::isalnum(static_cast<unsigned char>(source[at - 1])) || source[at - 1] == '_')) continue;
      std::string text = literalsAt(at + call.size());
      if (!text.empty()) inputs.push_back(std::move(text));
    }
  }
  return inputs;
}

std::vector<SeedInput> seedInputs(Target target, const fs::path& source, const fs::path& shared) {
  std::vector<SeedInput> seeds;
  const fs::path hill = shared / "corpus" / "hill";
  const std::vector<std::string> meshTests = {"tests/interpreter/mesh_files_test.cpp", "tests/interpreter/obj_mesh_test.cpp",
                                              "tests/interpreter/mesh_chunking_test.cpp"};
  switch (target) {
    case Target::sceneCheck:
    case Target::sceneRender:
      addFiles(seeds, source, source / "examples", {".sdl"});
      addFiles(seeds, source, source / "tests" / "golden", {".sdl"});
      addTestInputs(seeds, source, {"tests/grammar", "tests/interpreter"},
                    {"run", "errorOf", "expectError", "parseText", "formattedErrorOf"});
      addFiles(seeds, source, source / "fuzz" / "seeds" / "scene", {});
      addFiles(seeds, shared, hill / "scenes", {});
      break;
    case Target::hillMesh:
      addTestInputs(seeds, source, meshTests, {});
      addFiles(seeds, source, source / "fuzz" / "seeds" / "hill_mesh", {});
      addFiles(seeds, shared, hill / "meshes", {});
      addFiles(seeds, shared, hill / "data", {});
      break;
    case Target::objMesh:
      addFiles(seeds, source, source / "tests" / "golden", {".obj"});
      addTestInputs(seeds, source, meshTests, {});
      addFiles(seeds, source, source / "fuzz" / "seeds" / "obj_mesh", {});
      break;
    case Target::imageRead:
      addFiles(seeds, source, source / "tests" / "golden", {".png"});
      addFiles(seeds, source, source / "docs", {".png"});
      addFiles(seeds, source, source / "fuzz" / "seeds" / "image_read", {});
      break;
  }
  for (const TargetInfo& info : targets()) {
    if (info.target == target) addFiles(seeds, source, source / "fuzz" / "regressions" / std::string(info.name), {});
  }
  return seeds;
}

}  // namespace hillray::fuzz
