#include "interpreter/mesh_files/hill_mesh_reader.hpp"

#include "interpreter/mesh_files/huge_page_reserve.hpp"
#include "interpreter/mesh_files/mesh_numbers.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace hillray {

namespace {

// Space, tab, LF, CR, FF and VT separate tokens; a table, as every byte is looked up.
constexpr auto spaceTable = [] {
  std::array<bool, 256> table{};
  for (const unsigned char c : {' ', '\t', '\n', '\r', '\f', '\v'}) table[c] = true;
  return table;
}();
bool isSpace(char c) { return spaceTable[static_cast<unsigned char>(c)]; }

// The spaces among 8 bytes (little-endian in a word) as the high bit of each: a space is 0x20
// or 0x09 to 0x0D, and only a byte below 0x80 can be one (so no sum below carries across
// bytes).
std::uint64_t spaceBits(std::uint64_t bytes) {
  constexpr std::uint64_t ones = 0x0101010101010101, high = 0x8080808080808080, low = 0x7f7f7f7f7f7f7f7f;
  const std::uint64_t ascii = ~bytes & high, y = bytes & low;
  const std::uint64_t z = y ^ (0x20 * ones);
  const std::uint64_t is20 = ~((z + low) | z) & high;
  const std::uint64_t atLeast9 = (y + (0x80 - 0x09) * ones) & high, atLeast14 = (y + (0x80 - 0x0e) * ones) & high;
  return (is20 | (atLeast9 & ~atLeast14)) & ascii;
}

// Set bits of each byte value (std::popcount is a library call on baseline x86-64).
constexpr auto bitCounts = [] {
  std::array<std::uint8_t, 256> counts{};
  for (unsigned i = 0; i < 256; ++i) counts[i] = static_cast<std::uint8_t>(std::popcount(i));
  return counts;
}();

// How many tokens [p, end) holds, given that the byte before p (if any) is a space: a token
// starts at a byte that is not a space after one that is. Eight bytes at a time.
std::uint64_t tokensIn(const char* p, const char* end) {
  std::uint64_t count = 0;
  unsigned previousSpace = 1;  // of the byte before the next one
  for (; end - p >= 8; p += 8) {
    std::uint64_t bytes;
    std::memcpy(&bytes, p, 8);
    // One bit per byte, byte i at bit i.
    const unsigned spaces = static_cast<unsigned>(((spaceBits(bytes) >> 7) * 0x0102040810204080) >> 56);
    const unsigned starts = ~spaces & ((spaces << 1) | previousSpace) & 0xff;
    count += bitCounts[starts];
    previousSpace = spaces >> 7;
  }
  for (; p < end; ++p) {
    const unsigned space = isSpace(*p);
    count += previousSpace & ~space & 1;
    previousSpace = space;
  }
  return count;
}

std::string plural(std::uint64_t n, std::string_view one, std::string_view many) {
  return std::to_string(n) + " " + std::string(n == 1 ? one : many);
}

using mesh_numbers::quoted;
using mesh_numbers::withoutPlus;

// A face token (a corner count or an index) as the chunks store it: its value, or `notPlain`
// when it is not a whole number below that (malformed, or too large for any index); the
// face pass then parses the token's text again for the error message.
constexpr std::uint32_t notPlain = std::numeric_limits<std::uint32_t>::max();

// The fewest numbers a file with these counts holds: 3 per vertex and normal, 7 per face
// (n, 3 vertex and 3 normal indices), 3 in the header. Saturates instead of overflowing
// (the counts are within the limits here, so nothing overflows in practice).
std::uint64_t headerNeeds(std::uint64_t vertices, std::uint64_t normals, std::uint64_t faces) {
  const std::uint64_t fixed = 3 + 3 * vertices + 3 * normals;
  const std::uint64_t maxU64 = std::numeric_limits<std::uint64_t>::max();
  return faces > (maxU64 - fixed) / 7 ? maxU64 : fixed + 7 * faces;
}

// The file as a sequence of whitespace-separated tokens, numbered from 0, split into chunks
// that are read in parallel: the header (tokens 0-2) says which token is which (coordinates,
// then face data), so once every chunk knows how many tokens the chunks before it hold, each
// can parse its own.
class Reader {
 public:
  Reader(const MeshText& text, const MeshChunking& chunking, const MeshLimits& limits)
      : limits_(limits),
        file_(text),
        text_(text.text()),
        chunks_(splitText(text_, chunking, ChunkBoundary::atWhitespace)),
        threads_(chunkThreads(chunking, chunks_.size())) {}

  MeshData read(std::vector<Diagnostic>* warnings) {
    countTokens();
    const std::uint64_t vertexCount = readCount(0, "the number of vertices");
    const std::uint64_t normalCount = readCount(1, "the number of normals");
    const std::uint64_t faceCount = readCount(2, "the number of faces");
    checkLimits(vertexCount, normalCount, faceCount);
    // Allocate no more than the file holds, so a lying header costs nothing; it then fails
    // where the file ends, with a note on what the header claimed.
    const std::uint64_t possible = (std::uint64_t(text_.size()) + 1) / 2;
    if (headerNeeds(vertexCount, normalCount, faceCount) > possible)
      headerNote_ = "the header claims " + plural(vertexCount, "vertex", "vertices") + ", " +
                    plural(normalCount, "normal", "normals") + " and " + plural(faceCount, "face", "faces") +
                    ", which take at least " + std::to_string(headerNeeds(vertexCount, normalCount, faceCount)) +
                    " numbers; a file of " + plural(text_.size(), "byte", "bytes") + " holds at most " +
                    std::to_string(possible);

    MeshData mesh;
    readCoordinatesAndFaceTokens(mesh, vertexCount, normalCount, faceCount);
    if (tokenCount_ < 3 + 3 * vertexCount)
      failAtEnd("expected " + plural(vertexCount, "vertex", "vertices") + ", the file ends after " +
                std::to_string((tokenCount_ - 3) / 3));
    if (tokenCount_ < 3 + 3 * vertexCount + 3 * normalCount)
      failAtEnd("expected " + plural(normalCount, "normal", "normals") + ", the file ends after " +
                std::to_string((tokenCount_ - 3 - 3 * vertexCount) / 3));

    const std::uint64_t next = readFaces(mesh, vertexCount, normalCount, faceCount);
    if (next < tokenCount_ && warnings) {
      Diagnostic d;
      d.severity = Severity::warning;
      d.location = file_.locate(tokenAt(next).first);
      d.message = "text after the last face is ignored (the header says " +
                  plural(faceCount, "face", "faces") + "; Hill's reader stops there too)";
      warnings->push_back(std::move(d));
    }
    return mesh;
  }

 private:
  // Calls visit(start, end) for each token of `chunk` in order until it returns false.
  template <class Visit>
  void forEachToken(const TextChunk& chunk, Visit&& visit) const {
    const char* const text = text_.data();
    std::size_t pos = chunk.begin;
    while (true) {
      while (pos < chunk.end && isSpace(text[pos])) ++pos;
      if (pos >= chunk.end) return;
      const std::size_t start = pos;
      while (pos < chunk.end && !isSpace(text[pos])) ++pos;
      if (!visit(start, pos)) return;
    }
  }

  // Pass 1, in parallel: how many tokens each chunk holds, and where the file's last one ends.
  void countTokens() {
    std::vector<std::uint64_t> counts(chunks_.size(), 0);
    std::vector<std::size_t> lastEnds(chunks_.size(), 0);
    forEachChunk(chunks_.size(), threads_, [&](std::size_t c) {
      const char* const text = text_.data();
      const TextChunk& chunk = chunks_[c];
      counts[c] = tokensIn(text + chunk.begin, text + chunk.end);
      std::size_t end = chunk.end;
      while (end > chunk.begin && isSpace(text[end - 1])) --end;
      lastEnds[c] = counts[c] > 0 ? end : 0;
    });
    firstToken_.resize(chunks_.size());
    for (std::size_t c = 0; c < chunks_.size(); ++c) {
      firstToken_[c] = tokenCount_;
      tokenCount_ += counts[c];
      if (counts[c] > 0) lastEnd_ = lastEnds[c];
    }
  }

  // Token `index` (< tokenCount_) as [start, end) offsets: found by counting in its chunk, so
  // only for the header, errors and the warning.
  std::pair<std::size_t, std::size_t> tokenAt(std::uint64_t index) const {
    const std::size_t c =
        static_cast<std::size_t>(std::upper_bound(firstToken_.begin(), firstToken_.end(), index) - firstToken_.begin()) - 1;
    std::uint64_t skip = index - firstToken_[c];
    std::pair<std::size_t, std::size_t> found{0, 0};
    forEachToken(chunks_[c], [&](std::size_t start, std::size_t end) {
      if (skip-- > 0) return true;
      found = {start, end};
      return false;
    });
    return found;
  }
  std::string_view tokenText(std::uint64_t index) const {
    const auto [start, end] = tokenAt(index);
    return std::string_view(text_).substr(start, end - start);
  }

  [[noreturn]] void fail(std::size_t offset, std::string message) const {
    Diagnostic d;
    d.severity = Severity::error;
    d.location = file_.locate(offset);
    d.message = std::move(message);
    throw SourceError(std::move(d), file_.sourceFile());
  }
  // The file ends where more was expected: located just after its last token, with the note
  // on an impossible header.
  [[noreturn]] void failAtEnd(std::string message) const {
    Diagnostic d;
    d.severity = Severity::error;
    d.location = file_.locate(lastEnd_);
    d.message = std::move(message);
    if (!headerNote_.empty()) d.notes.push_back(headerNote_);
    throw SourceError(std::move(d), file_.sourceFile());
  }

  std::uint64_t parseWhole(std::uint64_t index, const std::string& what) const {
    const std::string_view token = tokenText(index);
    const std::string_view digits = withoutPlus(token);
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range) fail(tokenAt(index).first, what + " " + quoted(token) + " is too large");
    if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty())
      fail(tokenAt(index).first, "expected " + what + " (a whole number), found " + quoted(token));
    return value;
  }

  std::uint64_t readCount(std::uint64_t index, const std::string& what) const {
    if (index >= tokenCount_)
      failAtEnd("the file ends in its header: expected " + what + " (the header is: numVerts numNorms numFaces)");
    return parseWhole(index, what);
  }

  // Token `index` is not a valid index below `count`: say why.
  [[noreturn]] void failIndex(std::uint64_t index, std::uint64_t count, const char* what, const char* one,
                              const char* many) const {
    const std::string_view token = tokenText(index);
    const std::string_view digits = withoutPlus(token);
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    const bool tooLarge = ec == std::errc::result_out_of_range;
    const bool whole = ec == std::errc() && end == digits.data() + digits.size() && !digits.empty();
    const std::string range =
        count == 0 ? std::string("the file has no ") + many
                   : "expected 0 to " + std::to_string(count - 1) + " (the file has " + plural(count, one, many) + ")";
    if (whole || tooLarge)
      fail(tokenAt(index).first, std::string(what) + " " + quoted(token) + " is out of range: " + range);
    fail(tokenAt(index).first, std::string("expected a ") + what + " (a whole number), found " + quoted(token));
  }

  void checkLimits(std::uint64_t vertices, std::uint64_t normals, std::uint64_t faces) const {
    if (vertices > limits_.vertices)
      fail(tokenAt(0).first, "a mesh may have at most " + std::to_string(limits_.vertices) +
                                 " vertices; the header claims " + std::to_string(vertices));
    if (normals > limits_.normals)
      fail(tokenAt(1).first, "a mesh may have at most " + std::to_string(limits_.normals) +
                                 " normals; the header claims " + std::to_string(normals));
    if (faces > limits_.triangles)
      fail(tokenAt(2).first, "a mesh may have at most " + std::to_string(limits_.triangles) +
                                 " triangles; the header claims " + std::to_string(faces) +
                                 " faces, each of at least one");
  }

  // Pass 2, in parallel: every coordinate token into mesh.positions and mesh.normals, every
  // face token (as far as the faces can reach) into faceTokens_. A bad coordinate stops its
  // chunk; the first in file order is the error.
  void readCoordinatesAndFaceTokens(MeshData& mesh, std::uint64_t vertexCount, std::uint64_t normalCount,
                                    std::uint64_t faceCount) {
    const std::uint64_t normalsStart = 3 + 3 * vertexCount, facesStart = normalsStart + 3 * normalCount;
    const auto present = [&](std::uint64_t start, std::uint64_t end) {
      return tokenCount_ <= start ? 0 : std::min(tokenCount_, end) - start;
    };
    reserveInHugePages(mesh.positions, (present(3, normalsStart) + 2) / 3);
    reserveInHugePages(mesh.normals, (present(normalsStart, facesStart) + 2) / 3);
    mesh.positions.resize((present(3, normalsStart) + 2) / 3);
    mesh.normals.resize((present(normalsStart, facesStart) + 2) / 3);
    // The faces consume at most 5 tokens per face and 2 per triangle beyond the first of each
    // face, and the triangles are limited: no more face tokens than that are stored.
    const std::uint64_t reachable = 5 * faceCount + 2 * limits_.triangles + 1;
    reserveInHugePages(faceTokens_, present(facesStart, facesStart + reachable));
    faceTokens_.resize(present(facesStart, facesStart + reachable));
    const std::uint64_t faceTokensEnd = facesStart + faceTokens_.size();

    struct Failure {
      std::size_t offset = 0;
      std::string message;
    };
    std::vector<Failure> failures(chunks_.size());
    forEachChunk(chunks_.size(), threads_, [&](std::size_t c) {
      const char* const text = text_.data();
      const char* const chunkEnd = text + chunks_[c].end;
      const auto separated = [&](const char* q) { return q == chunkEnd || isSpace(*q); };
      const char* p = text + chunks_[c].begin;
      for (std::uint64_t i = firstToken_[c];; ++i) {
        while (p < chunkEnd && isSpace(*p)) ++p;
        if (p >= chunkEnd || i >= faceTokensEnd) return;
        const char* const start = p;
        if (i >= 3 && i < facesStart) {
          // A coordinate: a short decimal directly, anything else as a token.
          float value = 0.0f;
          double shortValue = 0.0;
          const char* const stop = mesh_numbers::readShortDecimal(*p == '+' ? p + 1 : p, chunkEnd, shortValue);
          if (stop && separated(stop) && std::isfinite(float(shortValue))) {
            value = static_cast<float>(shortValue);
            p = stop;
          } else {
            while (p < chunkEnd && !isSpace(*p)) ++p;
            const std::string_view token(start, static_cast<std::size_t>(p - start));
            const mesh_numbers::Parsed parsed = mesh_numbers::parseCoordinate(token, value);
            if (parsed != mesh_numbers::Parsed::number) {
              failures[c] = {static_cast<std::size_t>(start - text), mesh_numbers::coordinateError(token, parsed)};
              return;
            }
          }
          const std::uint64_t k = i < normalsStart ? i - 3 : i - normalsStart;
          glm::vec3& target = i < normalsStart ? mesh.positions[k / 3] : mesh.normals[k / 3];
          target[static_cast<int>(k % 3)] = value;
          continue;
        }
        if (i >= facesStart) {
          std::uint64_t value = 0;
          const char* q = *p == '+' ? p + 1 : p;
          if (mesh_numbers::readDigits(q, chunkEnd, notPlain - 1, value) && separated(q)) {
            faceTokens_[i - facesStart] = static_cast<std::uint32_t>(value);  // notPlain when above notPlain - 1
            p = q;
            continue;
          }
          faceTokens_[i - facesStart] = notPlain;
        }
        while (p < chunkEnd && !isSpace(*p)) ++p;  // the header, or a face token that is not plain
      }
    });
    for (Failure& failure : failures)
      if (!failure.message.empty()) fail(failure.offset, std::move(failure.message));
  }

  // The faces, in order, from faceTokens_; returns the index of the first token after them.
  std::uint64_t readFaces(MeshData& mesh, std::uint64_t vertexCount, std::uint64_t normalCount,
                          std::uint64_t faceCount) const {
    const std::uint64_t facesStart = 3 + 3 * vertexCount + 3 * normalCount;
    std::uint64_t next = facesStart;
    const auto faceToken = [&](std::uint64_t index) {
      if (index - facesStart >= faceTokens_.size()) throw std::logic_error("readHillMesh: face token not stored");
      return faceTokens_[index - facesStart];
    };
    // Most of Hill's faces are quads: two triangles each.
    const std::uint64_t possible = (std::uint64_t(text_.size()) + 1) / 2;
    reserveInHugePages(mesh.triangles, std::min(faceCount, possible / 7) * 2);
    for (std::uint64_t face = 0; face < faceCount; ++face) {
      if (next >= tokenCount_)
        failAtEnd("expected " + plural(faceCount, "face", "faces") + ", the file ends after " + std::to_string(face));
      const std::uint64_t cornersAt = next++;
      std::uint64_t n = faceToken(cornersAt);
      if (n == notPlain) n = parseWhole(cornersAt, "the number of corners of face " + std::to_string(face));
      if (n < 3)
        fail(tokenAt(cornersAt).first, "face " + std::to_string(face) + " has " + plural(n, "corner", "corners") +
                                           "; a face needs at least 3");
      // 2n more numbers, each a byte and a separator. A face whose numbers are all there
      // passes this (tokens after it >= 2n), so the offsets are looked up only otherwise.
      if (n > (tokenCount_ - next) / 2) {
        const std::size_t remaining = text_.size() - tokenAt(cornersAt).second;
        if (n > (remaining + 1) / 4)
          fail(tokenAt(cornersAt).first, "face " + std::to_string(face) + " claims " + std::to_string(n) +
                                             " corners, more than the rest of the file can hold");
      }
      if (n - 2 > limits_.triangles - mesh.triangles.size())
        fail(tokenAt(cornersAt).first, "a mesh may have at most " + std::to_string(limits_.triangles) +
                                           " triangles; face " + std::to_string(face) + " takes it past that");
      // The common case: all 2n numbers there, stored and in range.
      const std::uint64_t first = next - facesStart;
      if (2 * n <= tokenCount_ - next && first + 2 * n <= faceTokens_.size()) {
        const std::uint32_t* const v = faceTokens_.data() + first;
        const std::uint32_t* const m = v + n;
        bool valid = true;
        for (std::uint64_t c = 0; c < n; ++c) valid &= (v[c] < vertexCount) & (m[c] < normalCount);
        if (valid) {
          for (std::uint64_t c = 1; c + 1 < n; ++c) {
            MeshData::Triangle& t = mesh.triangles.emplace_back();
            t.vertex[0] = v[0];
            t.vertex[1] = v[c];
            t.vertex[2] = v[c + 1];
            t.normal[0] = static_cast<std::int32_t>(m[0]);
            t.normal[1] = static_cast<std::int32_t>(m[c]);
            t.normal[2] = static_cast<std::int32_t>(m[c + 1]);
          }
          next += 2 * n;
          continue;
        }
      }
      // Otherwise token by token, to the first that is missing or wrong.
      for (std::uint64_t c = 0; c < n; ++c, ++next) {
        if (next >= tokenCount_)
          failAtEnd("the file ends inside face " + std::to_string(face) + " (expected " +
                    plural(n, "vertex index", "vertex indices") + ", then as many normal indices)");
        const std::uint32_t v = faceToken(next);
        if (v == notPlain || v >= vertexCount) failIndex(next, vertexCount, "vertex index", "vertex", "vertices");
      }
      for (std::uint64_t c = 0; c < n; ++c, ++next) {
        if (next >= tokenCount_)
          failAtEnd("the file ends inside face " + std::to_string(face) + " (expected " +
                    plural(n, "normal index", "normal indices") + " after its vertex indices)");
        const std::uint32_t m = faceToken(next);
        if (m == notPlain || m >= normalCount) failIndex(next, normalCount, "normal index", "normal", "normals");
      }
      throw std::logic_error("readHillMesh: a face that failed its check passed token by token");
    }
    mesh.triangles.shrink_to_fit();
    return next;
  }

  MeshLimits limits_;
  const MeshText& file_;
  std::string_view text_;
  std::vector<TextChunk> chunks_;
  unsigned threads_;
  std::vector<std::uint64_t> firstToken_;  // per chunk: the number of its first token
  std::uint64_t tokenCount_ = 0;
  std::size_t lastEnd_ = 0;                // just after the file's last token
  std::vector<std::uint32_t> faceTokens_;  // from the first face on
  std::string headerNote_;                 // set when the header claims more than the file holds
};

}  // namespace

MeshData readHillMesh(const MeshText& text, std::vector<Diagnostic>* warnings, const MeshChunking& chunking,
                      const MeshLimits& limits) {
  return Reader(text, chunking, limits).read(warnings);
}

MeshData readHillMesh(std::shared_ptr<const SourceFile> file, std::vector<Diagnostic>* warnings,
                      const MeshChunking& chunking, const MeshLimits& limits) {
  if (!file) throw std::invalid_argument("readHillMesh: no file");
  return readHillMesh(MeshText(std::move(file)), warnings, chunking, limits);
}

}  // namespace hillray
