// The OBJ reader: what it reads, how faces become triangles, and its located errors.

#include "interpreter/mesh_files/obj_mesh_reader.hpp"
#include "tests/interpreter/mesh_test_support.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <optional>

namespace hillray {
namespace {

using namespace testing_support;
using Format = MeshFormatUnderTest;

MeshData obj(const std::string& text) {
  const MeshOutcome out = readMeshText(Format::obj, text);
  EXPECT_TRUE(out.ok) << out.error << "\n" << text;
  return out.mesh;
}

std::string objError(const std::string& text, const MeshLimits& limits = {}) {
  const MeshOutcome out = readMeshText(Format::obj, text, {}, limits);
  EXPECT_FALSE(out.ok) << "no error for:\n" << text;
  return out.error;
}

std::vector<std::uint32_t> vertices(const MeshData::Triangle& t) { return {t.vertex[0], t.vertex[1], t.vertex[2]}; }

TEST(ObjMesh, QuadsSplitAlongTheShorterDiagonal) {
  // Corners 0 and 2 closer than 1 and 3: the diagonal 0-2.
  MeshData m = obj("v 0 0 0\nv 2 0 0\nv 1.2 1 0\nv -1 1 0\nf 1 2 3 4\n");
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(vertices(m.triangles[0]), (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(vertices(m.triangles[1]), (std::vector<std::uint32_t>{0, 2, 3}));
  // Corners 1 and 3 closer: the diagonal 1-3.
  m = obj("v 0 0 0\nv 1 0 0\nv 3 1 0\nv 0 1 0\nf 1 2 3 4\n");
  EXPECT_EQ(vertices(m.triangles[0]), (std::vector<std::uint32_t>{0, 1, 3}));
  EXPECT_EQ(vertices(m.triangles[1]), (std::vector<std::uint32_t>{1, 2, 3}));
  // Equal (a square): the diagonal 1-3, as tinyobjloader chose.
  m = obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 2\nf 1//1 2//2 3//1 4//2\n");
  EXPECT_EQ(vertices(m.triangles[0]), (std::vector<std::uint32_t>{0, 1, 3}));
  EXPECT_EQ(vertices(m.triangles[1]), (std::vector<std::uint32_t>{1, 2, 3}));
  EXPECT_EQ(m.triangles[1].normal[0], 1);  // the normals go with their corners
  EXPECT_EQ(m.triangles[1].normal[1], 0);
  EXPECT_EQ(m.triangles[1].normal[2], 1);
}

TEST(ObjMesh, LargerPolygonsAreFansWhereverTheyLie) {
  // A regular pentagon, once round the origin and once far from it: the same fan both times
  // (tinyobjloader's ear clipping gave a different triangulation for the second).
  for (const char* pentagon :
       {"v 1 0 0\nv 0.309 0.951 0\nv -0.809 0.588 0\nv -0.809 -0.588 0\nv 0.309 -0.951 0\nf 1 2 3 4 5\n",
        "v -9 10 0\nv -9.691 10.951 0\nv -10.809 10.588 0\nv -10.809 9.412 0\nv -9.691 9.049 0\nf 1 2 3 4 5\n"}) {
    const MeshData m = obj(pentagon);
    ASSERT_EQ(m.triangles.size(), 3u);
    EXPECT_EQ(vertices(m.triangles[0]), (std::vector<std::uint32_t>{0, 1, 2}));
    EXPECT_EQ(vertices(m.triangles[1]), (std::vector<std::uint32_t>{0, 2, 3}));
    EXPECT_EQ(vertices(m.triangles[2]), (std::vector<std::uint32_t>{0, 3, 4}));
  }
}

TEST(ObjMesh, CornerFormsAndFlatTriangles) {
  const MeshData m = obj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nvn 0 1 0\n"
      "f 1 2 3\nf 1/1 2/1 3/1\nf 1//1 2//2 3//1\nf 1/1/2 2/1/1 3/1/2\nf 1//1 2 3//1\n");
  ASSERT_EQ(m.triangles.size(), 5u);
  EXPECT_EQ(m.triangles[0].normal[0], -1);
  EXPECT_EQ(m.triangles[1].normal[1], -1);
  EXPECT_EQ(m.triangles[2].normal[1], 1);
  EXPECT_EQ(m.triangles[3].normal[0], 1);
  EXPECT_EQ(m.triangles[3].normal[1], 0);
  // A corner without a normal makes the whole triangle flat.
  EXPECT_EQ(m.triangles[4].normal[0], -1);
  EXPECT_EQ(m.triangles[4].normal[2], -1);
}

TEST(ObjMesh, NegativeIndicesCountBackFromTheirLine) {
  const MeshData m = obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -1 -2 -3\nvn 0 0 1\nf 1//-1 2//1 3//-1\n");
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(vertices(m.triangles[0]), (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(vertices(m.triangles[1]), (std::vector<std::uint32_t>{3, 2, 1}));
  EXPECT_EQ(m.triangles[2].normal[0], 0);
}

TEST(ObjMesh, WhatDrawsNothingIsSkipped) {
  const MeshData m = obj(
      "# a comment\n\n   \t\n"
      "mtllib a.mtl b.mtl\no object name\ng group one\ns 1\ns off\nusemtl red\n"
      "vt 0.5 0.5\nvp 0.1 0.2\ncstype bezier\ndeg 3\nl 1 2\np 1\ncurv 0 1 1 2\nend\n"
      "v 0 0 0 # trailing comment\n"
      "  v\t1 0 0\r\n"
      "v 0 1 0 1.0\r"               // a lone CR ends a line too; w is ignored
      "v 1 1 0 0.5 0.25 0.125\n"     // vertex colours are ignored
      "f 1 2 3 # trailing comment\n");
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.positions[2], glm::vec3(0, 1, 0));
  EXPECT_EQ(m.positions[3], glm::vec3(1, 1, 0));
  EXPECT_EQ(m.triangles.size(), 1u);
  // A '#' glued to a word is part of it.
  EXPECT_EQ(objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3#comment\n"),
            "4:7: expected a face corner (v, v/vt, v//vn or v/vt/vn, in whole numbers), found '3#comment'");
}

TEST(ObjMesh, ErrorsAreLocated) {
  struct Case {
    const char* text;
    const char* error;
  };
  const Case cases[] = {
      {"v 1e2147483648 0 0\n", "1:3: the number '1e2147483648' is out of range"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n",
       "4:7: vertex index '99999999999999999999' is out of range: a mesh may have at most 20000000 vertices"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -99999999999999999999\n",
       "4:7: vertex index '-99999999999999999999' is out of range: a mesh may have at most 20000000 vertices"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/99999999999999999999 2 3\n",
       "4:5: texture coordinate index '99999999999999999999' is out of range: a mesh may have at most 20000000 "
       "texture coordinates"},
      {"v 1 0 1e39\n", "1:7: the number '1e39' is out of single-precision range"},
      {"v 1 nan 0\n", "1:5: expected a number, found 'nan'"},
      {"v 1 inf 0\n", "1:5: expected a number, found 'inf'"},
      {"v 1 0x10 0\n", "1:5: expected a number, found '0x10'"},
      {"v 1 2\n", "1:6: a vertex needs 3 coordinates (v x y z), found 2"},
      {"v\n", "1:2: a vertex needs 3 coordinates (v x y z), found 0"},
      {"v 1 2 3 4 5\n", "1:1: a vertex is v x y z, optionally followed by w or by r g b; this one has 5 numbers"},
      {"vn 1 2 3 4\n", "1:1: a normal is vn x y z; this one has 4 numbers"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
       "4:3: vertex index 0 is not allowed: OBJ counts from 1 (and back from -1 for the last vertex so far)"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "4:7: vertex index '9' is out of range: the file has 3 vertices"},
      {"f 1 2 3\n", "1:3: vertex index '1' is out of range: the file has no vertices"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n",
       "4:7: vertex index '-4' is out of range: there are 3 vertices before this line"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//2 3//1\n",
       "5:11: normal index '2' is out of range: the file has 1 normal"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//0 2 3\n",
       "4:6: normal index 0 is not allowed: OBJ counts from 1 (and back from -1 for the last normal so far)"},
      {"v 0 0 0\nv 1 0 0\nf 1 2\n", "3:1: a face needs at least 3 corners, this one has 2"},
      {"f\n", "1:1: a face needs at least 3 corners, this one has 0"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3/\n",
       "4:7: expected a face corner (v, v/vt, v//vn or v/vt/vn, in whole numbers), found '3/'"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n",
       "4:3: expected a face corner (v, v/vt, v//vn or v/vt/vn, in whole numbers), found '1/1/1/1'"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 x\n",
       "4:9: expected a face corner (v, v/vt, v//vn or v/vt/vn, in whole numbers), found 'x'"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1.5 2 3\n",
       "4:3: expected a face corner (v, v/vt, v//vn or v/vt/vn, in whole numbers), found '1.5'"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf +-1 2 3\n",
       "4:3: expected a face corner (v, v/vt, v//vn or v/vt/vn, in whole numbers), found '+-1'"},
  };
  for (const Case& c : cases) EXPECT_EQ(objError(c.text), c.error) << c.text;
}

TEST(ObjMesh, TheErrorNamesTheFileAndKeepsItAlive) {
  std::optional<SourceError> caught;
  {
    try {
      readObjMesh(meshText("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", "gone.obj"));
    } catch (const SourceError& e) {
      caught.emplace(e);
    }
  }
  ASSERT_TRUE(caught);
  ASSERT_NE(caught->diagnostic().location.file, nullptr);
  EXPECT_EQ(caught->diagnostic().location.file->lineText(4), "f 1 2 7");
  EXPECT_NE(std::string(caught->what()).find("gone.obj:4:7: error: vertex index '7' is out of range"),
            std::string::npos)
      << caught->what();
}

TEST(ObjMesh, AFileIsReadWhole) {
  testing_support::ScratchDirectory dir;
  const auto path = dir.path() / "tri.obj";
  std::ofstream(path, std::ios::binary) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3";  // no final line end
  const MeshData m = readObjMesh(path);
  EXPECT_EQ(m.triangles.size(), 1u);
  std::ofstream(path, std::ios::binary) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 4";
  try {
    readObjMesh(path);
    ADD_FAILURE();
  } catch (const SourceError& e) {
    EXPECT_EQ(e.diagnostic().location.line, 4u);
    EXPECT_EQ(e.diagnostic().location.file->name, path.string());
  }
}

}  // namespace
}  // namespace hillray
