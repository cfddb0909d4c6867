#include "fuzz/scratch_files.hpp"

#include "platform/temporary_directory.hpp"

#include <array>
#include <fstream>
#include <stdexcept>
#include <string>

namespace hillray::fuzz {
namespace {

namespace fs = std::filesystem;

// Small, and each reaching a different path of the interpreter: a plain include, an include
// of an include, an include cycle, an error inside an included file, both mesh formats (good,
// bad, and with a warning located in the mesh file) and a pixmap.
constexpr std::array<ScratchFile, 10> kScratchFiles{{
    {"inc.sdl", "def fromInclude { push translate 0 1 0 sphere pop }\nuse fromInclude\ncube\n"},
    {"nested.sdl", "include \"inc.sdl\"\nscale 2 2 2\n"},
    {"cycle.sdl", "sphere\ninclude \"cycle.sdl\"\n"},
    {"error.sdl", "sphere\ntranslate 1 2\n"},
    {"tetra.3vn",
     "4 4 4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
     "0 0 -1\n0 -1 0\n-1 0 0\n.577 .577 .577\n"
     "3 0 2 1 0 0 0\n3 0 1 3 1 1 1\n3 0 3 2 2 2 2\n3 1 2 3 3 3 3\n"},
    {"bad.3vn", "3 0 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"},
    {"trailing.3vn", "3 1 1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2 0 0 0\ntext after the last face\n"},
    {"tetra.obj",
     "# a tetrahedron\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\n"
     "f 1 3 2\nf 1 2 4\nf 1//1 4//1 3//1\nf 2 3 4\n"},
    {"bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"},
    {"pixmap.ppm", std::string_view("P6\n2 1\n255\n\xff\x00\x00\x00\xff\x00", 17)},
}};

class Scratch {
 public:
  Scratch() : directory_("hillray-fuzz-") {
    for (const ScratchFile& file : kScratchFiles) {
      std::ofstream out(directory_.path() / std::string(file.name), std::ios::binary);
      out.write(file.content.data(), static_cast<std::streamsize>(file.content.size()));
      if (!out) throw std::runtime_error("cannot write the fuzz scratch file " + std::string(file.name));
    }
  }
  const fs::path& path() const { return directory_.path(); }

 private:
  platform::TemporaryDirectory directory_;
};

bool namesOnlyScratchFiles(const ast::Block& block);

struct NamedFiles {
  bool operator()(const ast::Include& node) const { return staysInScratchDirectory(node.path); }
  bool operator()(const ast::Mesh& node) const { return staysInScratchDirectory(node.path); }
  bool operator()(const ast::MakePixmap& node) const { return staysInScratchDirectory(node.path); }
  bool operator()(const ast::Definition& node) const { return namesOnlyScratchFiles(node.body); }
  bool operator()(const ast::Repeat& node) const { return namesOnlyScratchFiles(node.body); }
  bool operator()(const ast::If& node) const {
    return namesOnlyScratchFiles(node.thenBody) && namesOnlyScratchFiles(node.elseBody);
  }
  bool operator()(const ast::BooleanBlock& node) const { return namesOnlyScratchFiles(node.body); }
  // Commands, use, let, polyhedron, camera: no file, no block.
  template <typename Other>
  bool operator()(const Other&) const { return true; }
};

bool namesOnlyScratchFiles(const ast::Block& block) {
  for (const ast::Statement& statement : block) {
    if (!ast::visit(NamedFiles{}, statement)) return false;
  }
  return true;
}

}  // namespace

std::span<const ScratchFile> scratchFiles() { return kScratchFiles; }

const fs::path& scratchDirectory() {
  static const Scratch scratch;
  return scratch.path();
}

bool staysInScratchDirectory(std::string_view name) {
  return name.find('/') == std::string_view::npos && name != "." && name != "..";
}

bool namesOnlyScratchFiles(const ast::Program& program) { return namesOnlyScratchFiles(program.statements); }

}  // namespace hillray::fuzz
