#include "interpreter/mesh_files/hill_mesh_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace hillray {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

std::string plural(std::uint64_t n, std::string_view one, std::string_view many) {
  return std::to_string(n) + " " + std::string(n == 1 ? one : many);
}

class Reader {
 public:
  explicit Reader(std::shared_ptr<const SourceFile> file) : file_(std::move(file)), text_(file_->text) {}

  MeshData read(std::vector<Diagnostic>* warnings) {
    MeshData mesh;
    const std::uint64_t vertexCount = readCount("the number of vertices");
    const std::size_t vertexCountAt = lastStart_;
    const std::uint64_t normalCount = readCount("the number of normals");
    const std::size_t normalCountAt = lastStart_;
    const std::uint64_t faceCount = readCount("the number of faces");
    checkLimits(vertexCount, normalCount, vertexCountAt, normalCountAt);
    // Reserve no more than the file can hold (see the header), so a lying header costs nothing;
    // it then fails where the file ends, with a note on what the header claimed.
    const std::uint64_t possible = (std::uint64_t(text_.size()) + 1) / 2;
    impossibleHeader_ = headerNeeds(vertexCount, normalCount, faceCount) > possible;
    if (impossibleHeader_)
      headerNote_ = "the header claims " + plural(vertexCount, "vertex", "vertices") + ", " +
                    plural(normalCount, "normal", "normals") + " and " + plural(faceCount, "face", "faces") +
                    ", which take at least " + std::to_string(headerNeeds(vertexCount, normalCount, faceCount)) +
                    " numbers; a file of " + plural(text_.size(), "byte", "bytes") + " holds at most " +
                    std::to_string(possible);
    mesh.positions.reserve(std::min(vertexCount, possible / 3));
    for (std::uint64_t i = 0; i < vertexCount; ++i) {
      const auto what = [&] { return "expected " + plural(vertexCount, "vertex", "vertices") +
                                     ", the file ends after " + std::to_string(i); };
      const float x = readCoordinate(what), y = readCoordinate(what), z = readCoordinate(what);
      mesh.positions.emplace_back(x, y, z);
    }
    mesh.normals.reserve(std::min(normalCount, possible / 3));
    for (std::uint64_t i = 0; i < normalCount; ++i) {
      const auto what = [&] { return "expected " + plural(normalCount, "normal", "normals") +
                                     ", the file ends after " + std::to_string(i); };
      const float x = readCoordinate(what), y = readCoordinate(what), z = readCoordinate(what);
      mesh.normals.emplace_back(x, y, z);
    }

    // Most of Hill's faces are quads: two triangles each.
    mesh.triangles.reserve(std::min(faceCount, possible / 7) * 2);
    std::vector<std::uint32_t> vertices;
    std::vector<std::int32_t> normals;
    for (std::uint64_t face = 0; face < faceCount; ++face) {
      const auto endedAt = [&] { return "expected " + plural(faceCount, "face", "faces") +
                                        ", the file ends after " + std::to_string(face); };
      if (!nextToken()) fail(lastEnd_, endedAt());
      const std::uint64_t n = parseWhole(token_, "the number of corners of face " + std::to_string(face));
      if (n < 3)
        fail(tokenStart_, "face " + std::to_string(face) + " has " + plural(n, "corner", "corners") +
                              "; a face needs at least 3");
      const std::size_t remaining = text_.size() - pos_;
      if (n > (remaining + 1) / 4)  // 2n more numbers, each a byte and a separator
        fail(tokenStart_, "face " + std::to_string(face) + " claims " + std::to_string(n) +
                              " corners, more than the rest of the file can hold");
      vertices.clear();
      normals.clear();
      for (std::uint64_t c = 0; c < n; ++c) {
        if (!nextToken())
          fail(lastEnd_, "the file ends inside face " + std::to_string(face) + " (expected " +
                             plural(n, "vertex index", "vertex indices") + ", then as many normal indices)");
        vertices.push_back(static_cast<std::uint32_t>(
            parseIndex(token_, vertexCount, "vertex index", "vertex", "vertices")));
      }
      for (std::uint64_t c = 0; c < n; ++c) {
        if (!nextToken())
          fail(lastEnd_, "the file ends inside face " + std::to_string(face) + " (expected " +
                             plural(n, "normal index", "normal indices") + " after its vertex indices)");
        normals.push_back(static_cast<std::int32_t>(
            parseIndex(token_, normalCount, "normal index", "normal", "normals")));
      }
      for (std::uint64_t c = 1; c + 1 < n; ++c) {
        MeshData::Triangle t;
        t.vertex[0] = vertices[0];
        t.vertex[1] = vertices[c];
        t.vertex[2] = vertices[c + 1];
        t.normal[0] = normals[0];
        t.normal[1] = normals[c];
        t.normal[2] = normals[c + 1];
        mesh.triangles.push_back(t);
      }
    }
    mesh.triangles.shrink_to_fit();

    if (nextToken() && warnings) {
      Diagnostic d;
      d.severity = Severity::warning;
      d.location = locate(tokenStart_);
      d.message = "text after the last face is ignored (the header says " +
                  plural(faceCount, "face", "faces") + "; Hill's reader stops there too)";
      warnings->push_back(std::move(d));
    }
    return mesh;
  }

 private:
  // The next whitespace-separated token; false at the end of the text.
  bool nextToken() {
    while (pos_ < text_.size() && isSpace(text_[pos_])) ++pos_;
    if (pos_ >= text_.size()) return false;
    tokenStart_ = pos_;
    while (pos_ < text_.size() && !isSpace(text_[pos_])) ++pos_;
    token_ = std::string_view(text_).substr(tokenStart_, pos_ - tokenStart_);
    lastStart_ = tokenStart_;
    lastEnd_ = pos_;
    return true;
  }

  SourceLocation locate(std::size_t offset) const {
    SourceLocation where;
    where.file = file_.get();
    std::uint32_t line = 1;
    std::size_t lineStart = 0;
    for (std::size_t i = 0; i < offset && i < text_.size(); ++i)
      if (text_[i] == '\n') {
        ++line;
        lineStart = i + 1;
      }
    where.line = line;
    where.column = static_cast<std::uint32_t>(offset - lineStart + 1);
    return where;
  }

  [[noreturn]] void fail(std::size_t offset, std::string message, std::vector<std::string> notes = {}) const {
    Diagnostic d;
    d.severity = Severity::error;
    d.location = locate(offset);
    d.message = std::move(message);
    d.notes = std::move(notes);
    if (impossibleHeader_ && offset >= lastEnd_ && pos_ >= text_.size()) d.notes.push_back(headerNote_);
    throw SourceError(std::move(d), file_);
  }

  static std::string quoted(std::string_view token) {
    constexpr std::size_t shown = 40;
    std::string s(token.substr(0, shown));
    if (token.size() > shown) s += "...";
    return "'" + s + "'";
  }

  std::uint64_t parseWhole(std::string_view token, const std::string& what) const {
    std::string_view digits = token;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range)
      fail(tokenStart_, what + " " + quoted(token) + " is too large");
    if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty())
      fail(tokenStart_, "expected " + what + " (a whole number), found " + quoted(token));
    return value;
  }

  std::uint64_t readCount(const std::string& what) {
    if (!nextToken())
      fail(lastEnd_, "the file ends in its header: expected " + what +
                         " (the header is: numVerts numNorms numFaces)");
    return parseWhole(token_, what);
  }

  std::uint64_t parseIndex(std::string_view token, std::uint64_t count, const char* what,
                           const char* one, const char* many) const {
    std::string_view digits = token;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    const bool tooLarge = ec == std::errc::result_out_of_range;
    const bool whole = ec == std::errc() && end == digits.data() + digits.size() && !digits.empty();
    if (whole && value < count) return value;
    const std::string range =
        count == 0 ? std::string("the file has no ") + many
                   : "expected 0 to " + std::to_string(count - 1) + " (the file has " + plural(count, one, many) + ")";
    if (whole || tooLarge) fail(tokenStart_, std::string(what) + " " + quoted(token) + " is out of range: " + range);
    fail(tokenStart_, std::string("expected a ") + what + " (a whole number), found " + quoted(token));
  }

  template <class What>
  float readCoordinate(const What& endMessage) {
    if (!nextToken()) fail(lastEnd_, endMessage());
    std::string_view digits = token_;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range)
      fail(tokenStart_, "the number " + quoted(token_) + " is out of range");
    if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty() || !std::isfinite(value))
      fail(tokenStart_, "expected a number, found " + quoted(token_));
    // Parsed in double and stored as float, as POV-Ray stores mesh vertices.
    const float f = static_cast<float>(value);
    if (!std::isfinite(f))
      fail(tokenStart_, "the number " + quoted(token_) + " is out of single-precision range");
    return f;
  }

  void checkLimits(std::uint64_t vertices, std::uint64_t normals, std::size_t vertexAt, std::size_t normalAt) const {
    if (vertices > std::numeric_limits<std::uint32_t>::max())
      fail(vertexAt, "a mesh may have at most " + std::to_string(std::numeric_limits<std::uint32_t>::max()) +
                         " vertices; the header claims " + std::to_string(vertices));
    if (normals > std::uint64_t(std::numeric_limits<std::int32_t>::max()))
      fail(normalAt, "a mesh may have at most " + std::to_string(std::numeric_limits<std::int32_t>::max()) +
                         " normals; the header claims " + std::to_string(normals));
  }

  // The fewest numbers a file with these counts holds: 3 per vertex and normal, 7 per face
  // (n, 3 vertex and 3 normal indices), 3 in the header. Saturates instead of overflowing
  // (vertices < 2^32 and normals < 2^31 here, so only the faces' term can overflow).
  static std::uint64_t headerNeeds(std::uint64_t vertices, std::uint64_t normals, std::uint64_t faces) {
    const std::uint64_t fixed = 3 + 3 * vertices + 3 * normals;
    const std::uint64_t maxU64 = std::numeric_limits<std::uint64_t>::max();
    return faces > (maxU64 - fixed) / 7 ? maxU64 : fixed + 7 * faces;
  }

  std::shared_ptr<const SourceFile> file_;
  const std::string& text_;
  std::size_t pos_ = 0;
  std::size_t tokenStart_ = 0, lastStart_ = 0, lastEnd_ = 0;
  std::string_view token_;
  bool impossibleHeader_ = false;
  std::string headerNote_;
};

}  // namespace

MeshData readHillMesh(std::shared_ptr<const SourceFile> file, std::vector<Diagnostic>* warnings) {
  if (!file) throw std::invalid_argument("readHillMesh: no file");
  return Reader(std::move(file)).read(warnings);
}

}  // namespace hillray
