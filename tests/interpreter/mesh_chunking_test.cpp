// Reading mesh files in chunks on several threads: how the text is cut, and the readers
// giving the same mesh, the same errors at the same places and the same warnings wherever
// the cuts fall (compared with a single chunk, read on one thread).

#include "interpreter/mesh_files/mesh_numbers.hpp"
#include "interpreter/mesh_files/text_chunks.hpp"
#include "tests/interpreter/mesh_test_support.hpp"
#include "tests/support/files.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <random>
#include <stdexcept>

namespace hillray {
namespace {

namespace fs = std::filesystem;
using namespace testing_support;
using Format = MeshFormatUnderTest;

std::vector<std::pair<std::size_t, std::size_t>> spans(const std::vector<TextChunk>& chunks) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (const TextChunk& c : chunks) out.emplace_back(c.begin, c.end);
  return out;
}

using Spans = std::vector<std::pair<std::size_t, std::size_t>>;

TEST(TextChunks, ObjCutsMoveToTheNextLineStart) {
  const std::string text = "ab\ncd\nef";
  EXPECT_EQ(spans(splitText(text, cutsAt({4, 1, 3, 100}), ChunkBoundary::afterLineEnd)),
            (Spans{{0, 3}, {3, 6}, {6, 8}}));
  EXPECT_EQ(spans(splitText(text, cutsAt({0, 7}), ChunkBoundary::afterLineEnd)), (Spans{{0, 8}}));
}

TEST(TextChunks, HillCutsMoveToTheNextSpace) {
  const std::string text = "12 345\t6";
  EXPECT_EQ(spans(splitText(text, cutsAt({1, 4, 7}), ChunkBoundary::atWhitespace)), (Spans{{0, 2}, {2, 6}, {6, 8}}));
}

TEST(TextChunks, AnEmptyTextIsOneEmptyChunk) {
  EXPECT_EQ(spans(splitText("", cutsAt({0, 5}), ChunkBoundary::afterLineEnd)), (Spans{{0, 0}}));
  EXPECT_EQ(spans(splitText("", MeshChunking{}, ChunkBoundary::atWhitespace)), (Spans{{0, 0}}));
}

TEST(TextChunks, WithoutCutsOneChunkPerThreadOfAtLeastAMegabyte) {
  std::string text;
  while (text.size() < 3 * MeshChunking::minimumChunkBytes + 10) text += std::string(99, 'x') + "\n";
  MeshChunking chunking;
  chunking.threads = 2;
  const auto two = splitText(text, chunking, ChunkBoundary::afterLineEnd);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(text[two[1].begin - 1], '\n');
  EXPECT_NEAR(double(two[1].begin), text.size() / 2.0, 100.0);
  chunking.threads = 8;
  EXPECT_EQ(splitText(text, chunking, ChunkBoundary::afterLineEnd).size(), 3u);
  EXPECT_EQ(splitText(text.substr(0, MeshChunking::minimumChunkBytes + 5), chunking, ChunkBoundary::afterLineEnd).size(),
            1u);
  EXPECT_EQ(chunkThreads(chunking, 3), 3u);
  EXPECT_EQ(chunkThreads(chunking, 20), 8u);
}

TEST(TextChunks, ForEachChunkRunsEachOnceAndRethrowsAFailure) {
  std::vector<std::atomic<int>> runs(100);
  forEachChunk(runs.size(), 4, [&](std::size_t i) { ++runs[i]; });
  for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
  EXPECT_THROW(forEachChunk(50, 3,
                            [](std::size_t i) {
                              if (i == 17) throw std::runtime_error("chunk 17");
                            }),
               std::runtime_error);
  EXPECT_THROW(forEachChunk(5, 1, [](std::size_t) { throw std::runtime_error("inline"); }), std::runtime_error);
}

TEST(TextChunks, AnOffsetIsLocatedByCountingLineEnds) {
  const SourceFile file{"f", "ab\r\ncd\n\nxyz"};
  const SourceLocation start = locateOffset(file, 0), c = locateOffset(file, 4), y = locateOffset(file, 9),
                       past = locateOffset(file, 100);
  EXPECT_EQ(start.line, 1u);
  EXPECT_EQ(start.column, 1u);
  EXPECT_EQ(c.line, 2u);
  EXPECT_EQ(c.column, 1u);
  EXPECT_EQ(y.line, 4u);
  EXPECT_EQ(y.column, 2u);
  EXPECT_EQ(past.line, 4u);
  EXPECT_EQ(past.column, 4u);  // the end of the text
  EXPECT_EQ(y.file, &file);
}

// The fast path for short decimals gives exactly the double std::from_chars gives.
TEST(MeshNumbers, ShortDecimalsReadExactlyAsFromChars) {
  std::mt19937_64 random(12345);
  int fast = 0;
  for (int i = 0; i < 200000; ++i) {
    std::string s;
    if (random() % 3 == 0) s += '-';
    const int digits = 1 + int(random() % 20);
    const int point = int(random() % (digits + 2)) - 1;  // -1: no point
    for (int d = 0; d < digits; ++d) {
      if (d == point) s += '.';
      s += char('0' + random() % 10);
    }
    if (random() % 3 == 0) s += "e" + std::to_string(int(random() % 61) - 30);
    double expected = 0.0, got = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), expected);
    ASSERT_TRUE(ec == std::errc() && end == s.data() + s.size()) << s;
    const char* stop = mesh_numbers::readShortDecimal(s.data(), s.data() + s.size(), got);
    if (!stop) continue;
    ++fast;
    ASSERT_EQ(stop, s.data() + s.size()) << s;
    ASSERT_EQ(std::memcmp(&got, &expected, sizeof got), 0) << s << ": " << got << " vs " << expected;
  }
  EXPECT_GT(fast, 100000);  // most of them took the fast path
  double v = 0.0;
  for (const char* s : {"0.1", "-0", "-0.0", "5.", ".5", "-.25", "1e22", "123456789e-22", "9007199254740992"}) {
    double expected = 0.0;
    std::from_chars(s, s + std::strlen(s), expected);
    ASSERT_EQ(mesh_numbers::readShortDecimal(s, s + std::strlen(s), v), s + std::strlen(s)) << s;
    EXPECT_EQ(std::memcmp(&v, &expected, sizeof v), 0) << s;
  }
  // Left to std::from_chars: too many digits, beyond 2^53, exponents beyond 22, no digits.
  for (const char* s : {"12345678901234567890", "9007199254740993", "1e23", "1e-23", ".", "-", "1e", "e5", "inf"})
    EXPECT_EQ(mesh_numbers::readShortDecimal(s, s + std::strlen(s), v), nullptr) << s;
}

TEST(MeshNumbers, CoordinatesOutOfRangeAreErrorsNotInfinity) {
  using mesh_numbers::Parsed;
  float f = 0.0f;
  EXPECT_EQ(mesh_numbers::parseCoordinate("1e2147483648", f), Parsed::outOfRange);
  EXPECT_EQ(mesh_numbers::parseCoordinate("-1e400", f), Parsed::outOfRange);
  EXPECT_EQ(mesh_numbers::parseCoordinate("1e-400", f), Parsed::outOfRange);  // below double's range too
  EXPECT_EQ(mesh_numbers::parseCoordinate("1e39", f), Parsed::outOfFloatRange);
  EXPECT_EQ(mesh_numbers::parseCoordinate("inf", f), Parsed::notANumber);
  EXPECT_EQ(mesh_numbers::parseCoordinate("nan", f), Parsed::notANumber);
  EXPECT_EQ(mesh_numbers::parseCoordinate("1.5x", f), Parsed::notANumber);
  EXPECT_EQ(mesh_numbers::parseCoordinate("", f), Parsed::notANumber);
  ASSERT_EQ(mesh_numbers::parseCoordinate("+2.5e-1", f), Parsed::number);
  EXPECT_EQ(f, 0.25f);
  EXPECT_EQ(mesh_numbers::coordinateError("1e2147483648", Parsed::outOfRange), "the number '1e2147483648' is out of range");
}

TEST(MeshNumbers, DigitsSaturateAboveTheirCap) {
  const auto read = [](const char* s, std::uint64_t cap) {
    const char* p = s;
    std::uint64_t value = 0;
    EXPECT_TRUE(mesh_numbers::readDigits(p, s + std::strlen(s), cap, value)) << s;
    return value;
  };
  EXPECT_EQ(read("20000000", 20000000), 20000000u);
  EXPECT_EQ(read("20000001", 20000000), 20000001u);
  EXPECT_EQ(read("99999999999999999999", 20000000), 20000001u);
  EXPECT_EQ(read("0000000000000000000000007", 20000000), 7u);
  const char* none = "x";
  std::uint64_t value = 0;
  EXPECT_FALSE(mesh_numbers::readDigits(none, none + 1, 10, value));
}

// Cuts at every `step`-th byte (one cut, then two), and a few random sets of cuts on up to 4
// threads: the same outcome as one chunk.
void expectTheSameWhereverTheCutsFall(Format format, const std::string& text, std::size_t step = 1,
                                      const MeshLimits& limits = {}) {
  MeshChunking one;
  one.threads = 1;
  const MeshOutcome reference = readMeshText(format, text, one, limits);
  for (std::size_t cut = 0; cut <= text.size(); cut += step) {
    ASSERT_TRUE(sameOutcome(reference, readMeshText(format, text, cutsAt({cut}), limits))) << "cut at " << cut;
    ASSERT_TRUE(sameOutcome(reference, readMeshText(format, text, cutsAt({cut, cut + 1, text.size() - cut}), limits)))
        << "cuts at " << cut << ", " << cut + 1 << " and " << text.size() - cut;
  }
  std::mt19937 random(7);
  for (int i = 0; i < 20; ++i) {
    std::vector<std::size_t> cuts(1 + random() % 8);
    for (std::size_t& cut : cuts) cut = random() % (text.size() + 1);
    ASSERT_TRUE(sameOutcome(reference, readMeshText(format, text, cutsAt(cuts, 1 + random() % 4), limits)));
  }
}

const char* const objEverything =
    "# everything the OBJ reader reads\r\n"
    "mtllib scene.mtl\n"
    "o first\n"
    "v 0 0 0\n"
    "v 1.5 0 0 1.0\n"
    "v 1 1 0 0.2 0.3 0.4\n"
    "v\t0 1e0 -0.0\n"
    "  v 0.5 0.5 1  # a comment after the numbers\n"
    "vt 0.5 0.5\n"
    "vn 0 0 1\n"
    "vn 0 0.6 0.8\n"
    "g walls\n"
    "usemtl red\n"
    "s 1\n"
    "f 1 2 3\n"
    "f 1/1 3/1 4/1\r\n"
    "f 1//1 2//2 3//1 4//2\n"
    "f -5/1/-1 -4/1/-2 -3/1/-1\n"
    "f 1 2 3 4 5\n"
    "s off\r"
    "f 5 4 3\r"
    "l 1 2\n"
    "p 3\n"
    "f 2 3 6\n"  // vertex 6 comes later
    "v 2 2 2\n";

TEST(ChunkedObj, TheSameMeshWhereverTheCutsFall) {
  const MeshOutcome whole = readMeshText(Format::obj, objEverything);
  ASSERT_TRUE(whole.ok) << whole.error;
  EXPECT_EQ(whole.mesh.positions.size(), 6u);
  EXPECT_EQ(whole.mesh.triangles.size(), 1u + 1 + 2 + 1 + 3 + 1 + 1);
  expectTheSameWhereverTheCutsFall(Format::obj, objEverything);
}

// A chunk keeps what it reads in blocks (obj_mesh_reader.cpp, BlockList: the first of 65536
// elements, then 2^19 each); a file of several blocks of vertices and triangles, read as one
// chunk and as several, gives the mesh it was written from, with a quad whose two triangles
// fall on either side of the first block's end (triangles 65535 and 65536), smooth and flat
// faces, negative indices, and fans past the second block's end.
TEST(ChunkedObj, ChunksOfSeveralBlocksAreMergedInOrder) {
  constexpr std::uint32_t columns = 400, rows = 400;  // 160 000 vertices, 318 401 triangles from the grid
  constexpr std::uint32_t vertexCount = columns * rows;
  std::string text;
  MeshData expected;
  const auto vertex = [](std::uint32_t i, std::uint32_t j) { return j * columns + i; };
  for (std::uint32_t j = 0; j < rows; ++j)
    for (std::uint32_t i = 0; i < columns; ++i) {
      // Sheared by half a step a row, and z up and down: of each quad's diagonals (whose ends
      // have the same z), 1-3 is the shorter.
      const glm::vec3 p(float(i) + 0.5f * float(j), float(j), 0.5f * float((i + j) % 2));
      expected.positions.push_back(p);
      char line[64];  // (every coordinate a multiple of 0.5 below 600: exact in one decimal)
      std::snprintf(line, sizeof line, "v %.1f %.1f %.1f\n", double(p.x), double(p.y), double(p.z));
      text += line;
    }
  text += "vn 0 0 1\nvn 0 0.6 0.8\n";
  expected.normals = {glm::vec3(0, 0, 1), glm::vec3(0, 0.6f, 0.8f)};
  const auto triangle = [](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::int32_t normal) {
    MeshData::Triangle t;
    t.vertex[0] = a;
    t.vertex[1] = b;
    t.vertex[2] = c;
    t.normal[0] = t.normal[1] = t.normal[2] = normal;
    return t;
  };
  // One triangle first, so that quads start at odd triangles and one spans 65535 and 65536.
  text += "f 1 2 " + std::to_string(columns + 1) + "\n";
  expected.triangles.push_back(triangle(0, 1, columns, -1));
  for (std::uint32_t j = 0; j + 1 < rows; ++j)
    for (std::uint32_t i = 0; i + 1 < columns; ++i) {
      const std::uint32_t v0 = vertex(i, j), v1 = vertex(i + 1, j), v2 = vertex(i + 1, j + 1), v3 = vertex(i, j + 1);
      const std::string n0 = std::to_string(v0 + 1), n1 = std::to_string(v1 + 1), n2 = std::to_string(v2 + 1),
                        n3 = std::to_string(v3 + 1);
      if ((i + j) % 2 == 1) {  // a quad, split along 1-3
        text += "f " + n0 + " " + n1 + " " + n2 + " " + n3 + "\n";
        expected.triangles.push_back(triangle(v0, v1, v3, -1));
        expected.triangles.push_back(triangle(v1, v2, v3, -1));
      } else {  // two smooth triangles, the second by negative indices
        text += "f " + n0 + "//1 " + n1 + "//1 " + n2 + "//1\n";
        text += "f -" + std::to_string(vertexCount - v0) + "//-1 -" + std::to_string(vertexCount - v2) + "//-1 -" +
                std::to_string(vertexCount - v3) + "//-1\n";
        expected.triangles.push_back(triangle(v0, v1, v2, 0));
        expected.triangles.push_back(triangle(v0, v2, v3, 1));
      }
    }
  // The quad that straddles the first block's end.
  ASSERT_EQ(expected.triangles[65535].vertex[2], expected.triangles[65536].vertex[2]);
  // Then fans of 200 corners (198 triangles a line, little text) past the end of the second
  // block (65536 + 2^19 triangles), and some way into the third.
  for (std::uint32_t fan = 0; expected.triangles.size() < 65536u + 524288u + 10000u; ++fan) {
    std::vector<std::uint32_t> corners(200);
    for (std::uint32_t k = 0; k < corners.size(); ++k) corners[k] = (fan * 37 + k * 101) % vertexCount;
    text += "f";
    for (const std::uint32_t c : corners) text += " " + std::to_string(c + 1);
    text += "\n";
    for (std::size_t k = 2; k < corners.size(); ++k)
      expected.triangles.push_back(triangle(corners[0], corners[k - 1], corners[k], -1));
  }

  MeshChunking one;
  one.threads = 1;
  const MeshOutcome whole = readMeshText(Format::obj, text, one);
  ASSERT_TRUE(whole.ok) << whole.error;
  EXPECT_TRUE(sameMesh(expected, whole.mesh));
  for (const std::vector<std::size_t>& cuts :
       {std::vector<std::size_t>{text.size() / 2}, std::vector<std::size_t>{text.size() / 5, text.size() / 3, 2 * text.size() / 3}}) {
    const MeshOutcome got = readMeshText(Format::obj, text, cutsAt(cuts, 2));
    ASSERT_TRUE(got.ok) << got.error;
    EXPECT_TRUE(sameMesh(expected, got.mesh)) << cuts.size() << " cuts";
  }
}

TEST(ChunkedObj, AFaceMayUseAVertexOfALaterChunk) {
  const std::string text = "f 1 2 3\nf 3 2 4\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
  const MeshOutcome got = readMeshText(Format::obj, text, cutsAt({8, 16, 30}));
  ASSERT_TRUE(got.ok) << got.error;
  ASSERT_EQ(got.mesh.triangles.size(), 2u);
  EXPECT_EQ(got.mesh.triangles[1].vertex[0], 2u);
  EXPECT_EQ(got.mesh.triangles[1].vertex[2], 3u);
  EXPECT_EQ(got.mesh.positions[3], glm::vec3(1, 1, 0));
  expectTheSameWhereverTheCutsFall(Format::obj, text);
}

TEST(ChunkedObj, NegativeIndicesCountBackFromTheirLineAcrossChunks) {
  const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf -3//-1 -2//-1 -1//-1\nv 1 1 0\nf -3 -1 -2\n";
  for (const std::size_t cut : {0u, 8u, 16u, 24u, 33u, 56u, 64u}) {
    const MeshOutcome got = readMeshText(Format::obj, text, cutsAt({cut}));
    ASSERT_TRUE(got.ok) << got.error;
    ASSERT_EQ(got.mesh.triangles.size(), 2u);
    const MeshData::Triangle& first = got.mesh.triangles[0];
    EXPECT_EQ(first.vertex[0], 0u);
    EXPECT_EQ(first.vertex[1], 1u);
    EXPECT_EQ(first.vertex[2], 2u);
    EXPECT_EQ(first.normal[2], 0);
    const MeshData::Triangle& second = got.mesh.triangles[1];  // -3 -1 -2 after the 4th vertex
    EXPECT_EQ(second.vertex[0], 1u);
    EXPECT_EQ(second.vertex[1], 3u);
    EXPECT_EQ(second.vertex[2], 2u);
    EXPECT_EQ(second.normal[0], -1);
  }
  expectTheSameWhereverTheCutsFall(Format::obj, text);
}

TEST(ChunkedObj, AnErrorInALaterChunkIsReportedAtItsLine) {
  const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n\n# fine so far\nv 1 1 0.5.5\nf 1 2 4\n";
  const MeshOutcome got = readMeshText(Format::obj, text, cutsAt({9, 30}));
  EXPECT_EQ(got.error, "7:7: expected a number, found '0.5.5'");
  expectTheSameWhereverTheCutsFall(Format::obj, text);
}

TEST(ChunkedObj, ARelativeIndexBeforeTheFirstVertexIsFoundInItsChunk) {
  const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -3\nf -1 -2 -4\n";
  EXPECT_EQ(readMeshText(Format::obj, text, cutsAt({30})).error,
            "5:9: vertex index '-4' is out of range: there are 3 vertices before this line");
  expectTheSameWhereverTheCutsFall(Format::obj, text);
  const std::string beyond = "v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\nf 1 2 4\n";
  EXPECT_EQ(readMeshText(Format::obj, beyond, cutsAt({20})).error,
            "5:7: vertex index '4' is out of range: the file has 3 vertices");
  expectTheSameWhereverTheCutsFall(Format::obj, beyond);
}

TEST(ChunkedObj, AMalformedLineIsReportedBeforeAnIndexOutOfRange) {
  // Indices are judged once the whole file is read (a face may use a later vertex).
  const std::string text = "v 0 0 0\nf 1 2 4\nv 1 0 0\nv 0 1 0\nvn 0 0\n";
  EXPECT_EQ(readMeshText(Format::obj, text).error, "5:7: a normal needs 3 components (vn x y z), found 2");
  expectTheSameWhereverTheCutsFall(Format::obj, text);
}

TEST(ChunkedObj, LimitsCountTheWholeFile) {
  MeshLimits limits;
  limits.vertices = 4;
  limits.normals = 2;
  limits.triangles = 3;
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n# one more:\nv 2 2 2\nf 1 2 3\n";
  EXPECT_EQ(readMeshText(Format::obj, vertices, cutsAt({16}), limits).error,
            "6:1: a mesh may have at most 4 vertices; this one is beyond that");
  expectTheSameWhereverTheCutsFall(Format::obj, vertices, 1, limits);
  const std::string normals = "vn 0 0 1\nvn 0 1 0\nvn 1 0 0\n";
  EXPECT_EQ(readMeshText(Format::obj, normals, cutsAt({9}), limits).error,
            "3:1: a mesh may have at most 2 normals; this one is beyond that");
  expectTheSameWhereverTheCutsFall(Format::obj, normals, 1, limits);
  const std::string triangles = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3 4\nf 1 2 3\nf 2 3 4\n";
  EXPECT_EQ(readMeshText(Format::obj, triangles, cutsAt({50}), limits).error,
            "7:1: a mesh may have at most 3 triangles; this face takes it past that");
  expectTheSameWhereverTheCutsFall(Format::obj, triangles, 1, limits);
  // Exactly at the limit: whichever chunk takes the shared limit first, the other is read again.
  limits.triangles = 4;
  EXPECT_TRUE(readMeshText(Format::obj, triangles, cutsAt({50}), limits).ok);
  expectTheSameWhereverTheCutsFall(Format::obj, triangles, 1, limits);
  limits.vertices = 5;
  EXPECT_TRUE(readMeshText(Format::obj, vertices, cutsAt({16}), limits).ok);
  expectTheSameWhereverTheCutsFall(Format::obj, vertices, 1, limits);
}

TEST(ChunkedObj, TheGoldenMeshes) {
  for (const char* name : {"mesh_ball.obj", "mesh_prism.obj"}) {
    const std::string text = readFile(fs::path(HILLRAY_SOURCE_DIR) / "tests" / "golden" / "shapes" / name);
    ASSERT_FALSE(text.empty()) << name;
    ASSERT_TRUE(readMeshText(Format::obj, text).ok) << name;
    expectTheSameWhereverTheCutsFall(Format::obj, text, 13);
  }
}

TEST(ChunkedHill, TheSameMeshAndWarningWhereverTheCutsFall) {
  const std::string text =
      "6 2 3\n0 0 0  1 0 0  1 1 0  0 1 0\n0.5 1.5 0\t-0.5 0.5 +1\r\n0 0 1\n0 0 -1\n"
      "4 0 1 2 3 0 0 0 0\n5 0 1 4 2 3 1 1 1 1 0\n3 5 4 3 1 1 1\n  extra text\n";
  const MeshOutcome whole = readMeshText(Format::hill, text);
  ASSERT_TRUE(whole.ok) << whole.error;
  EXPECT_EQ(whole.mesh.triangles.size(), 2u + 3 + 1);
  ASSERT_EQ(whole.warnings.size(), 1u);
  EXPECT_EQ(whole.warnings[0].substr(0, 5), "9:3: ");
  expectTheSameWhereverTheCutsFall(Format::hill, text);
}

TEST(ChunkedHill, ErrorsWhereverTheCutsFall) {
  for (const char* text : {
           "3 0 1\n0 0 0\n1 0 1.2.3\n0 1 0\n3 0 1 2 0 0 0\n",
           "3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n3 0 1 3 0 0 0\n",
           "3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n3 0 1 2 0 1 0\n",
           "3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n2 0 1 0 0\n",
           "3 1 2\n0 0 0 1 0 0 0 1 0\n0 0 1\n3 0 1 2 0 0 0\n",
           "3 1 1\n0 0 0 1 0 0\n",
           "3 1 1\n0 0 0 1 0 0 0 1 0\n0 0\n",
           "3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n3 0 1 2 0 0\n",
           "3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n3 0 1\n",
           "3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n3 0 1 x 0 0 0\n",
           "3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n3 0 1 99999999999999999999999 0 0 0\n",
           "3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n3 0 1 2 0 0 -1\n",
           "3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n4x 0 1 2 0 0 0\n",
           "3 1 1\n0 0 0 1 0 0 0 1 0\n0 0 1\n100000000000 0 1 2\n",
           "3 1 1\n0 0 0 1 0 0 0 1 nan\n0 0 1\n3 0 1 2 0 0 0\n",
           "3 1 1\n0 0 0 1 0 0 0 1 1e39\n0 0 1\n3 0 1 2 0 0 0\n",
           "3 x 1\n",
           "3 1",
           "",
           "19000000 0 1\n0 0 0\n",
           "1000000000000 0 1\n",
       }) {
    SCOPED_TRACE(text);
    EXPECT_FALSE(readMeshText(Format::hill, text).ok);
    expectTheSameWhereverTheCutsFall(Format::hill, text);
  }
}

TEST(ChunkedHill, EverySpaceSeparatesAndNoOtherByteDoes) {
  // Tokens split by each of the six spaces; bytes 0x01 and 0xa0 (no-break space in Latin-1)
  // are parts of tokens, so the count of tokens, and so which is which, depends on them.
  const std::string text = "3\t1\v1\f0 0 0\r\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2 0 0 0\n";
  const MeshOutcome ok = readMeshText(Format::hill, text);
  ASSERT_TRUE(ok.ok) << ok.error;
  EXPECT_EQ(ok.mesh.triangles.size(), 1u);
  const std::string glued = "3 1 1\n0 0 0\n1 0\xa0" "0\n0 1 0\n0 0 1\n3 0 1 2 0 0 0\n";
  // The message shows such bytes as \xNN (the fuzz targets found them echoed raw).
  EXPECT_EQ(readMeshText(Format::hill, glued).error, "3:3: expected a number, found '0\\xA00'");
  const std::string control = "3 1 1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1\x01" "2 0 0 0\n";
  EXPECT_EQ(readMeshText(Format::hill, control).error,
            "6:5: expected a vertex index (a whole number), found '1\\x012'");
  for (const std::string& t : {text, glued, control}) expectTheSameWhereverTheCutsFall(Format::hill, t);
}

TEST(ChunkedHill, TheCorpusMeshes) {
  const fs::path corpus = fs::path(HILLRAY_SHARED_DIR) / "corpus" / "hill" / "meshes";
  if (!fs::exists(corpus)) GTEST_SKIP() << "the corpus is not at " << corpus;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    SCOPED_TRACE(entry.path().filename().string());
    const std::string text = readFile(entry.path());
    expectTheSameWhereverTheCutsFall(Format::hill, text, std::max<std::size_t>(1, text.size() / 40));
  }
}

}  // namespace
}  // namespace hillray
