// Mesh files: Hill's format, OBJ, and the library that finds and caches them.

#include "interpreter/mesh_files/hill_mesh_reader.hpp"
#include "interpreter/file_search.hpp"
#include "interpreter/mesh_files/mesh_library.hpp"
#include "interpreter/mesh_files/mesh_limits.hpp"
#include "interpreter/mesh_files/obj_mesh_reader.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sys/stat.h>

namespace hillray {
namespace {

namespace fs = std::filesystem;
using testing_support::ScratchDirectory;

const fs::path meshCorpus = fs::path(HILLRAY_SHARED_DIR) / "corpus" / "hill" / "meshes";

std::shared_ptr<const SourceFile> textFile(std::string text, std::string name = "test.3vn") {
  auto f = std::make_shared<SourceFile>();
  f->name = std::move(name);
  f->text = std::move(text);
  return f;
}

// These tests are about the search and the readers: any file may be read (the rule of which
// may is tested in read_policy_test.cpp).
FileSearch anywhere(std::vector<fs::path> directories = {}) {
  return FileSearch{std::move(directories), ReadPolicy::unrestricted()};
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// The diagnostic of the SourceError that reading `text` throws.
// The error's diagnostic; the file it points into (held by the error) is kept for the test's
// lifetime, so that location.file can still be read.
Diagnostic hillError(const std::string& text) {
  static std::vector<std::shared_ptr<const SourceFile>> keptFiles;
  try {
    readHillMesh(textFile(text));
  } catch (const SourceError& e) {
    keptFiles.push_back(e.file());
    return e.diagnostic();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

const char* const square =  // a unit square as one quad, with per-face normals
    "4 1 1\n"
    "0 0 0  1 0 0  1 1 0  0 1 0\n"
    "0 0 1\n"
    "4 0 1 2 3 0 0 0 0\n";

TEST(HillMesh, ReadsAQuadAsTwoTriangles) {
  const MeshData m = readHillMesh(textFile(square));
  ASSERT_EQ(m.positions.size(), 4u);
  ASSERT_EQ(m.normals.size(), 1u);
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.triangles[0].vertex[0], 0u);
  EXPECT_EQ(m.triangles[0].vertex[1], 1u);
  EXPECT_EQ(m.triangles[0].vertex[2], 2u);
  EXPECT_EQ(m.triangles[1].vertex[1], 2u);
  EXPECT_EQ(m.triangles[1].vertex[2], 3u);
  EXPECT_EQ(m.triangles[1].normal[2], 0);
  const TriangleMesh mesh(m);
  MeshHit hit;
  ASSERT_TRUE(mesh.intersect(Ray{{0.9, 0.1, 1}, {0, 0, -1}}, 0, infinity, hit));
  EXPECT_EQ(hit.hit.normal, Vec3(0, 0, 1));
}

TEST(HillMesh, ColumnHas4800VerticesAnd4770Faces) {
  const fs::path path = meshCorpus / "column.3vn";
  if (!fs::exists(path)) GTEST_SKIP() << "the corpus is not at " << path;
  const std::string text = testing_support::readFile(path);
  const MeshData m = readHillMesh(textFile(text, path.string()));
  EXPECT_EQ(m.positions.size(), 4800u);
  EXPECT_EQ(m.normals.size(), 4800u);
  EXPECT_EQ(m.triangles.size(), 2u * 4770u);  // every face of column.3vn is a quad
  const TriangleMesh mesh(m);
  // The file repeats vertices (profile corners listed twice), so some quads are degenerate.
  EXPECT_EQ(mesh.triangleCount() + mesh.droppedTriangleCount(), 9540u);
  EXPECT_EQ(mesh.triangleCount(), 7530u);
}

TEST(HillMesh, EveryCorpusMeshLoadsOrFailsWithALocatedError) {
  if (!fs::exists(meshCorpus)) GTEST_SKIP() << "the corpus is not at " << meshCorpus;
  int files = 0;
  for (const auto& entry : fs::directory_iterator(meshCorpus)) {
    if (entry.path().extension() != ".3vn") continue;
    ++files;
    MeshLibrary library(anywhere());
    SourceFile scene{"scene.sdl", "mesh " + entry.path().filename().string() + "\n"};
    const SourceLocation where{&scene, 1, 6};
    if (entry.path().filename() == "house.3vn") {
      // Its header claims 7 faces; the file (as found) has 6.
      try {
        library.load(entry.path().filename().string(), meshCorpus, where);
        ADD_FAILURE() << "house.3vn is truncated and must fail";
      } catch (const SourceError& e) {
        EXPECT_EQ(e.diagnostic().message, "expected 7 faces, the file ends after 6");
        ASSERT_NE(e.diagnostic().location.file, nullptr);
        EXPECT_EQ(e.diagnostic().location.line, 11u);
        std::printf("[ house    ] %s\n", e.what());
      }
      continue;
    }
    std::shared_ptr<const TriangleMesh> mesh;
    ASSERT_NO_THROW(mesh = library.load(entry.path().filename().string(), meshCorpus, where)) << entry.path();
    EXPECT_GT(mesh->triangleCount(), 0u) << entry.path();
    EXPECT_FALSE(mesh->objectBounds().empty());
    EXPECT_TRUE(library.warnings().empty()) << entry.path();
  }
  EXPECT_EQ(files, 10);
}

TEST(HillMesh, ErrorsAreLocatedInTheMeshFile) {
  Diagnostic d = hillError("3 0 1\n0 0 0\n1 0 1.2.3\n0 1 0\n3 0 1 2 0 0 0\n");
  EXPECT_EQ(d.message, "expected a number, found '1.2.3'");
  EXPECT_EQ(d.location.line, 3u);
  EXPECT_EQ(d.location.column, 5u);
  ASSERT_NE(d.location.file, nullptr);
  EXPECT_EQ(d.location.file->name, "test.3vn");

  d = hillError("3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n3 0 1 3 0 0 0\n");
  EXPECT_EQ(d.message, "vertex index '3' is out of range: expected 0 to 2 (the file has 3 vertices)");
  EXPECT_EQ(d.location.line, 4u);
  EXPECT_EQ(d.location.column, 7u);

  d = hillError("3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n3 0 1 2 0 1 0\n");
  EXPECT_EQ(d.message, "normal index '1' is out of range: expected 0 to 0 (the file has 1 normal)");

  d = hillError("3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n2 0 1 0 0\n");
  EXPECT_EQ(d.message, "face 0 has 2 corners; a face needs at least 3");
  EXPECT_EQ(d.location.line, 4u);
  EXPECT_EQ(d.location.column, 1u);

  d = hillError("3 1 2\n0 0 0 1 0 0 0 1 0\n0 0 1\n3 0 1 2 0 0 0\n");
  EXPECT_EQ(d.message, "expected 2 faces, the file ends after 1");
  EXPECT_EQ(d.location.line, 4u);
  EXPECT_EQ(d.location.column, 14u);  // just after the last token

  d = hillError("3 1 1\n0 0 0 1 0 0\n");
  EXPECT_EQ(d.message, "expected 3 vertices, the file ends after 2");

  d = hillError("3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n3 0 1 2 0 0\n");
  EXPECT_EQ(d.message, "the file ends inside face 0 (expected 3 normal indices after its vertex indices)");

  d = hillError("3 x 1\n");
  EXPECT_EQ(d.message, "expected the number of normals (a whole number), found 'x'");
  EXPECT_EQ(d.location.column, 3u);

  d = hillError("3 1 1\n0 0 0 1 0 0 0 1 nan\n0 0 1\n3 0 1 2 0 0 0\n");
  EXPECT_EQ(d.message, "expected a number, found 'nan'");
  d = hillError("3 1 1\n0 0 0 1 0 0 0 1 1e39\n0 0 1\n3 0 1 2 0 0 0\n");
  EXPECT_EQ(d.message, "the number '1e39' is out of single-precision range");

  d = hillError("");
  EXPECT_EQ(d.message, "the file ends in its header: expected the number of vertices (the header is: numVerts numNorms numFaces)");
}

TEST(HillMesh, AnAbsurdHeaderIsRejectedBeforeAnythingIsAllocated) {
  const auto start = std::chrono::steady_clock::now();
  Diagnostic d = hillError("1000000000000 0 1\n0 0 0\n");
  EXPECT_EQ(d.message, "a mesh may have at most 20000000 vertices; the header claims 1000000000000");
  EXPECT_EQ(d.location.line, 1u);
  EXPECT_EQ(d.location.column, 1u);
  // Within the limits but beyond the file: nothing big is reserved; it fails where it ends.
  d = hillError("19000000 0 1\n0 0 0\n");
  EXPECT_EQ(d.message, "expected 19000000 vertices, the file ends after 1");
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0],
            "the header claims 19000000 vertices, 0 normals and 1 face, which take at least 57000010 "
            "numbers; a file of 19 bytes holds at most 10");
  d = hillError("3 1 19999999\n0 0 0 1 0 0 0 1 0\n0 0 1\n3 0 1 2 0 0 0\n");
  EXPECT_EQ(d.message, "expected 19999999 faces, the file ends after 1");
  d = hillError("3 1 99999999999999999\n0 0 0 1 0 0 0 1 0\n0 0 1\n3 0 1 2 0 0 0\n");
  EXPECT_EQ(d.message,
            "a mesh may have at most 20000000 triangles; the header claims 99999999999999999 faces, each of at least one");
  EXPECT_EQ(d.location.column, 5u);
  d = hillError("3 1 184467440737095516150\n");
  EXPECT_EQ(d.message, "the number of faces '184467440737095516150' is too large");
  d = hillError("3 3000000000 1\n");
  EXPECT_EQ(d.message, "a mesh may have at most 20000000 normals; the header claims 3000000000");
  EXPECT_EQ(d.location.column, 3u);
  d = hillError("3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n100000000000 0 1 2\n");
  EXPECT_EQ(d.message, "face 0 claims 100000000000 corners, more than the rest of the file can hold");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

TEST(HillMesh, TheTriangleLimitStopsAtTheFaceThatCrossesIt) {
  MeshLimits limits;
  limits.triangles = 3;
  const std::string text = "4 1 2\n0 0 0 1 0 0 1 1 0 0 1 0\n0 0 1\n4 0 1 2 3 0 0 0 0\n4 0 1 2 3 0 0 0 0\n";
  try {
    readHillMesh(textFile(text), nullptr, {}, limits);
    ADD_FAILURE() << "no error";
  } catch (const SourceError& e) {
    EXPECT_EQ(e.diagnostic().message, "a mesh may have at most 3 triangles; face 1 takes it past that");
    EXPECT_EQ(e.diagnostic().location.line, 5u);
    EXPECT_EQ(e.diagnostic().location.column, 1u);
  }
  limits.triangles = 4;
  EXPECT_EQ(readHillMesh(textFile(text), nullptr, {}, limits).triangles.size(), 4u);
}

TEST(HillMesh, FacesOfManyCornersAreFans) {
  const MeshData m = readHillMesh(textFile(
      "5 1 1\n1 0 0  0.309 0.951 0  -0.809 0.588 0  -0.809 -0.588 0  0.309 -0.951 0\n0 0 1\n"
      "5 0 1 2 3 4 0 0 0 0 0\n"));
  ASSERT_EQ(m.triangles.size(), 3u);
  for (const auto& t : m.triangles) EXPECT_EQ(t.vertex[0], 0u);
  EXPECT_EQ(m.triangles[2].vertex[1], 3u);
  EXPECT_EQ(m.triangles[2].vertex[2], 4u);
}

TEST(HillMesh, TrailingTextIsAWarning) {
  std::vector<Diagnostic> warnings;
  const MeshData m = readHillMesh(textFile(std::string(square) + "\r\n  junk\r\n"), &warnings);
  EXPECT_EQ(m.triangles.size(), 2u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].severity, Severity::warning);
  EXPECT_EQ(warnings[0].location.line, 6u);
  EXPECT_EQ(warnings[0].location.column, 3u);
  EXPECT_NO_THROW(readHillMesh(textFile(std::string(square) + "\n\t \r\n")));
}

TEST(HillMesh, TheErrorKeepsTheMeshFileAlive) {
  std::optional<SourceError> caught;
  {
    auto file = textFile("3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n3 0 1 7 0 0 0\n", "gone.3vn");
    try {
      readHillMesh(file);
    } catch (const SourceError& e) {
      caught.emplace(e);
    }
  }
  ASSERT_TRUE(caught);
  ASSERT_NE(caught->diagnostic().location.file, nullptr);
  EXPECT_EQ(caught->diagnostic().location.file->name, "gone.3vn");
  EXPECT_EQ(caught->diagnostic().location.file->lineText(4), "3 0 1 7 0 0 0");
  EXPECT_NE(std::string(caught->what()).find("gone.3vn:4:7: error:"), std::string::npos) << caught->what();
}

TEST(ObjMesh, ReadsAllGroupsWithNormalsAndTriangulates) {
  ScratchDirectory dir;
  const fs::path path = dir.path() / "two.obj";
  write(path,
        "# two groups\nmtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\n"
        "vn 0 0 1\nvn 0 0 2\nvn 1 0 1\n"
        "o first\nf 1//1 2//2 3//3 4//1\n"
        "g second\nusemtl red\nf 1 2 5\n");
  const MeshData m = readObjMesh(path);
  EXPECT_EQ(m.positions.size(), 5u);
  EXPECT_EQ(m.normals.size(), 3u);
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.triangles[0].normal[0], 0);
  EXPECT_EQ(m.triangles[0].normal[1], 1);
  EXPECT_EQ(m.triangles[2].normal[0], -1);  // no normals: flat
  EXPECT_EQ(m.triangles[2].vertex[2], 4u);
  const TriangleMesh mesh(m);
  EXPECT_EQ(mesh.triangleCount(), 3u);
}

TEST(ObjMesh, ErrorsNameTheFile) {
  ScratchDirectory dir;
  try {
    readObjMesh(dir.path() / "absent.obj");
    ADD_FAILURE();
  } catch (const SourceError& e) {
    EXPECT_NE(std::string(e.what()).find("absent.obj"), std::string::npos) << e.what();
  }
  const fs::path bad = dir.path() / "bad.obj";
  write(bad, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  try {
    readObjMesh(bad);
    ADD_FAILURE();
  } catch (const SourceError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.obj"), std::string::npos) << e.what();
    std::printf("[ obj      ] %s\n", e.what());
  }
  const fs::path zero = dir.path() / "zero.obj";
  write(zero, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  try {
    readObjMesh(zero);
    ADD_FAILURE();
  } catch (const SourceError& e) {
    EXPECT_NE(std::string(e.what()).find("zero.obj"), std::string::npos) << e.what();
    std::printf("[ obj      ] %s\n", e.what());
  }
}

TEST(MeshText, ALargeFileIsReadInPartsByteForByte) {
  ScratchDirectory dir;
  const fs::path path = dir.path() / "large.obj";
  std::string text(20 << 20, '\0');  // read in parts of at least 8 MiB, on several threads
  std::uint32_t x = 12345;
  for (char& c : text) c = static_cast<char>((x = x * 1664525u + 1013904223u) >> 24);
  write(path, text);
  const MeshText read = MeshText::read(path, "large.obj");
  ASSERT_EQ(read.text().size(), text.size());
  EXPECT_TRUE(read.text() == text);
  EXPECT_EQ(read.sourceFile()->text, text);
  EXPECT_EQ(read.sourceFile()->name, "large.obj");
  EXPECT_EQ(MeshText::read(dir.path() / "large.obj", "x").text().substr(0, 100), text.substr(0, 100));
  write(path, "");
  EXPECT_TRUE(MeshText::read(path, "empty").text().empty());
}

class MeshLibraryTest : public ::testing::Test {
 protected:
  ScratchDirectory dir;
  SourceFile scene{"scene.sdl", "mesh thing.3vn\n"};
  SourceLocation where{&scene, 1, 6};
};

TEST_F(MeshLibraryTest, SearchesTheSceneDirectoryThenTheSearchPathInOrder) {
  fs::create_directories(dir.path() / "scene");
  fs::create_directories(dir.path() / "a");
  fs::create_directories(dir.path() / "b");
  write(dir.path() / "b" / "thing.3vn", square);
  write(dir.path() / "a" / "other.3vn", square);
  write(dir.path() / "b" / "other.3vn", "3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n3 0 1 2 0 0 0\n");
  MeshLibrary library(anywhere({dir.path() / "a", dir.path() / "b"}));
  EXPECT_EQ(library.load("thing.3vn", dir.path() / "scene", where)->triangleCount(), 2u);
  EXPECT_EQ(library.load("other.3vn", dir.path() / "scene", where)->triangleCount(), 2u);  // a/ first
  write(dir.path() / "scene" / "other2.3vn", "3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n3 0 1 2 0 0 0\n");
  write(dir.path() / "a" / "other2.3vn", square);
  EXPECT_EQ(library.load("other2.3vn", dir.path() / "scene", where)->triangleCount(), 1u);  // scene first
}

TEST_F(MeshLibraryTest, NotFoundNamesEveryPlaceSearched) {
  MeshLibrary library(anywhere({dir.path() / "a", dir.path() / "b"}));
  try {
    library.load("thing.3vn", dir.path() / "scene", where);
    ADD_FAILURE();
  } catch (const SourceError& e) {
    const Diagnostic& d = e.diagnostic();
    EXPECT_EQ(d.message, "mesh file `thing.3vn` not found");
    EXPECT_EQ(d.location.file, &scene);
    EXPECT_EQ(d.location.column, 6u);
    ASSERT_GE(d.notes.size(), 3u);
    EXPECT_EQ(d.notes[0], "note: looked for " + (dir.path() / "scene" / "thing.3vn").string());
    EXPECT_EQ(d.notes[1], "note: looked for " + (dir.path() / "a" / "thing.3vn").string());
    EXPECT_EQ(d.notes[2], "note: looked for " + (dir.path() / "b" / "thing.3vn").string());
    std::printf("[ missing  ] %s\n", e.what());
  }
}

TEST_F(MeshLibraryTest, AFileIsReadOnceWhateverPathNamesIt) {
  fs::create_directories(dir.path() / "sub");
  write(dir.path() / "thing.3vn", square);
  MeshLibrary library(anywhere());
  const auto first = library.load("thing.3vn", dir.path(), where);
  const auto second = library.load("sub/../thing.3vn", dir.path(), where);
  const auto third = library.load((dir.path() / "thing.3vn").string(), "/nonexistent", where);
  EXPECT_EQ(first, second);
  EXPECT_EQ(first, third);
}

TEST_F(MeshLibraryTest, FormatComesFromTheContent) {
  write(dir.path() / "hill.obj", square);
  write(dir.path() / "obj.3vn", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  write(dir.path() / "comment.dat", "# made by hand\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  MeshLibrary library(anywhere());
  EXPECT_EQ(library.load("hill.obj", dir.path(), where)->triangleCount(), 2u);
  EXPECT_EQ(library.load("obj.3vn", dir.path(), where)->triangleCount(), 1u);
  EXPECT_EQ(library.load("comment.dat", dir.path(), where)->triangleCount(), 1u);
  // Neither: Hill's reader reports where it stopped, in the mesh file.
  write(dir.path() / "junk.txt", "hello world\n");
  try {
    library.load("junk.txt", dir.path(), where);
    ADD_FAILURE();
  } catch (const SourceError& e) {
    ASSERT_NE(e.diagnostic().location.file, nullptr);
    EXPECT_EQ(e.diagnostic().location.file->name, (dir.path() / "junk.txt").string());
    EXPECT_EQ(e.diagnostic().message, "expected the number of vertices (a whole number), found 'hello'");
  }
}

TEST_F(MeshLibraryTest, AbsurdNamesAreRejected) {
  MeshLibrary library(anywhere());
  const std::string huge(1 << 20, 'x');
  try {
    library.load(huge, dir.path(), where);
    ADD_FAILURE();
  } catch (const SourceError& e) {
    EXPECT_EQ(e.diagnostic().message, "mesh file name is longer than 4096 bytes");
    EXPECT_EQ(e.diagnostic().location.file, &scene);
  }
  EXPECT_THROW(library.load("", dir.path(), where), SourceError);
  EXPECT_THROW(library.load(std::string("a\0b", 3), dir.path(), where), SourceError);
  EXPECT_THROW(library.load(std::string(300, 'y'), dir.path(), where), SourceError);  // > NAME_MAX
}

TEST_F(MeshLibraryTest, AFileOverTheSizeLimitIsRefusedBeforeItIsRead) {
  const fs::path path = dir.path() / "huge.obj";
  write(path, "v 0 0 0\n");
  fs::resize_file(path, limits::maxMeshFileBytes + 1);  // sparse: no disk, no time
  MeshLibrary library(anywhere());
  const auto start = std::chrono::steady_clock::now();
  try {
    library.load("huge.obj", dir.path(), where);
    ADD_FAILURE() << "no error";
  } catch (const SourceError& e) {
    EXPECT_EQ(e.diagnostic().message, "mesh file '" + path.string() + "' is 1073741825 bytes; hillray reads mesh files "
                                      "of at most 1073741824 bytes");
    EXPECT_EQ(e.diagnostic().location.file, &scene);
    EXPECT_EQ(e.diagnostic().location.column, 6u);
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

TEST_F(MeshLibraryTest, OnlyRegularFilesAreRead) {
  // The search passes over anything else and refuses it by kind when nothing else is found;
  // reading refuses it too (a FIFO without a writer must not block, a device must not be read
  // for ever), for a path swapped after the search.
  fs::create_directories(dir.path() / "folder.3vn");
  const fs::path fifo = dir.path() / "pipe.obj";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  MeshLibrary library(anywhere());
  try {
    library.load("pipe.obj", dir.path(), where);
    ADD_FAILURE() << "a FIFO was read";
  } catch (const SourceError& e) {
    EXPECT_EQ(e.diagnostic().message, "`mesh` may not read `pipe.obj`: it is a FIFO, not a regular file") << e.what();
    ASSERT_FALSE(e.diagnostic().notes.empty());
    EXPECT_EQ(e.diagnostic().notes[0].rfind("note: `pipe.obj` is " + fifo.string(), 0), 0u) << e.what();
  }
  const std::vector<std::pair<fs::path, std::string>> kinds = {
      {dir.path() / "folder.3vn", "a directory"}, {fifo, "a FIFO"}, {"/dev/zero", "a character device"}};
  for (const auto& [path, kind] : kinds) {
    try {
      MeshText::read(path, path.string(), &where);
      ADD_FAILURE() << path;
    } catch (const SourceError& e) {
      EXPECT_EQ(e.diagnostic().message,
                "cannot read the mesh file '" + path.string() + "': it is " + kind + ", not a regular file")
          << e.what();
      EXPECT_EQ(e.diagnostic().location.file, &scene);
    }
  }
}

TEST_F(MeshLibraryTest, ObjErrorsAreLocatedInTheMeshFile) {
  write(dir.path() / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nv 1e2147483648 0 0\n");
  MeshLibrary library(anywhere());
  try {
    library.load("bad.obj", dir.path(), where);
    ADD_FAILURE();
  } catch (const SourceError& e) {
    ASSERT_NE(e.diagnostic().location.file, nullptr);
    EXPECT_EQ(e.diagnostic().location.file->name, (dir.path() / "bad.obj").string());
    EXPECT_EQ(e.diagnostic().location.line, 5u);
    EXPECT_EQ(e.diagnostic().location.column, 3u);
    EXPECT_EQ(e.diagnostic().message, "the number '1e2147483648' is out of range");
    EXPECT_EQ(e.diagnostic().location.file->lineText(5), "v 1e2147483648 0 0");
  }
}

TEST_F(MeshLibraryTest, WarningsAreCollected) {
  write(dir.path() / "tail.3vn", std::string(square) + "extra\n");
  write(dir.path() / "flat.3vn", "3 1 1\n0 0 0 1 1 1 2 2 2\n0 0 1\n3 0 1 2 0 0 0\n");
  MeshLibrary library(anywhere());
  library.load("tail.3vn", dir.path(), where);
  library.load("flat.3vn", dir.path(), where);
  ASSERT_EQ(library.warnings().size(), 2u);
  EXPECT_EQ(library.warnings()[0].location.file->name, (dir.path() / "tail.3vn").string());
  EXPECT_EQ(library.warnings()[1].location.file, &scene);
  std::printf("[ warning  ] %s\n", formatDiagnostic(library.warnings()[0]).c_str());
  std::printf("[ warning  ] %s\n", formatDiagnostic(library.warnings()[1]).c_str());
}

TEST(MeshSearchPath, AppendsHillrayPath) {
  const char* saved = std::getenv("HILLRAY_PATH");
  const std::string keep = saved ? saved : "";
  ::setenv("HILLRAY_PATH", "/one::/two:", 1);
  const auto path = searchPath({"inc"});
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path[0], fs::path("inc"));
  EXPECT_EQ(path[1], fs::path("/one"));
  EXPECT_EQ(path[2], fs::path("/two"));
  ::unsetenv("HILLRAY_PATH");
  EXPECT_EQ(searchPath({"inc"}).size(), 1u);
  if (saved) ::setenv("HILLRAY_PATH", keep.c_str(), 1);
}

}  // namespace
}  // namespace hillray
