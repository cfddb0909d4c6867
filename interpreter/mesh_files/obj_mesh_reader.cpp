#include "interpreter/mesh_files/obj_mesh_reader.hpp"

#include "interpreter/mesh_files/huge_page_reserve.hpp"
#include "interpreter/mesh_files/mesh_numbers.hpp"
#include "platform/large_buffer.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

namespace hillray {

namespace {

using mesh_numbers::quoted;

// A corner's vertex or normal as a chunk stores it. A positive OBJ index names an element of
// the whole file (stored as index - 1, >= 0); a negative one counts back from the last element
// before its line, which a chunk knows only relative to its own elements: stored as
// -1 - (localCount + index + bias), in [-2 * bias, -1], and made absolute in the merge.
constexpr std::int32_t absent = std::numeric_limits<std::int32_t>::min();

struct Corner {
  std::int32_t vertex;
  std::int32_t normal;  // `absent`: the corner has no normal
};

struct Failure {
  std::size_t offset = 0;
  std::string message;
};

// A chunk's elements in file order, appended in blocks that never move once written: the
// first block grows as a vector does up to firstSize (a small file's chunk is one vector,
// moved into the mesh as it is); every later one holds laterSize, reserved whole in a mapping
// of its own offered for huge pages (platform/large_buffer.hpp; laterSize elements of 12 or
// 24 bytes are 6 or 12 MiB, whole huge pages). A chunk held in one vector that doubled as it
// grew touched about twice its final size of fresh memory (each array before the last, and
// the copies into the next), and on this project's machine the first touch of a fresh 4 KiB
// page costs about 10 us: a million-triangle OBJ's chunks took some 6000 such pages more than
// they hold. Reserved but unwritten pages of the last block are never touched.
template <class T>
class BlockList {
 public:
  static constexpr std::size_t firstSize = std::size_t{1} << 16;
  static constexpr unsigned laterShift = 19;
  static constexpr std::size_t laterSize = std::size_t{1} << laterShift;

  template <class... Args>
  void emplace_back(Args&&... args) {
    if (first_.size() < firstSize) {
      first_.emplace_back(std::forward<Args>(args)...);
    } else {
      if (later_.empty() || later_.back().size() == laterSize) later_.emplace_back().reserve(laterSize);
      later_.back().emplace_back(std::forward<Args>(args)...);
    }
    ++size_;
  }
  void push_back(const T& value) { emplace_back(value); }
  std::size_t size() const { return size_; }
  const T& operator[](std::size_t i) const {
    if (i < firstSize) return first_[i];
    const std::size_t j = i - firstSize;
    return later_[j >> laterShift][j & (laterSize - 1)];
  }
  // No later block: the elements are one vector (take()).
  bool oneVector() const { return later_.empty(); }
  std::vector<T> take() { return std::move(first_); }
  template <class Out>
  void copyTo(Out out) const {
    out = std::copy(first_.begin(), first_.end(), out);
    for (const Later& block : later_) out = std::copy(block.begin(), block.end(), out);
  }

 private:
  using Later = std::vector<T, platform::LargeBufferAllocator<T>>;
  std::vector<T> first_;
  std::vector<Later> later_;
  std::size_t size_ = 0;
};

// What one chunk read, in file order. Its triangles hold references (as above, the vertex
// ones as the bits of an int32) until the merge makes them indices; a face is a fan from its
// first corner, and `quads` lists the first of the two triangles of each quad, which the merge
// splits again along the shorter diagonal.
struct ObjChunk {
  BlockList<glm::vec3> positions, normals;
  BlockList<MeshData::Triangle> triangles;
  std::vector<std::uint32_t> quads;
  Failure failure;  // the first error; the chunk stopped there (empty message: none)
  bool outOfSharedBudget = false;  // it stopped there, with no error
};

// A limit that the chunks read at the same time share: each takes elements from it in
// batches, so that together they never hold more than the limit (a 1 GiB file holds far more
// triangles than the limit, and every chunk may be on its own core).
class SharedLimit {
 public:
  explicit SharedLimit(std::uint64_t limit) : limit_(limit) {}
  // Up to `batch` more elements, or 0 once the limit is all taken.
  std::uint64_t take(std::uint64_t batch) {
    const std::uint64_t before = taken_.fetch_add(batch, std::memory_order_relaxed);
    return before >= limit_ ? 0 : std::min(batch, limit_ - before);
  }

 private:
  std::atomic<std::uint64_t> taken_{0};
  std::uint64_t limit_;
};

// How many more of one element a chunk may add: what it has left, and more from a shared
// limit while that lasts. Without one, a chunk that runs out has crossed the limit; with
// one, it stops and is read again once the chunks before it are counted.
struct Budget {
  std::uint64_t left = 0;
  SharedLimit* shared = nullptr;

  static constexpr std::uint64_t batch = 1 << 16;
  bool take() {
    if (left == 0 && shared) left = shared->take(batch);
    if (left == 0) return false;
    --left;
    return true;
  }
};

struct Budgets {
  Budget vertices, normals, triangles;
};

// What the chunks before this one hold and what the file holds: with it, a chunk checks
// every reference as it reads it (used to locate a reference the merge found bad).
struct Resolution {
  std::uint64_t verticesBefore, normalsBefore, vertexTotal, normalTotal;
};

bool isBlank(char c) { return c == ' ' || c == '\t'; }
bool isLineEnd(char c) { return c == '\n' || c == '\r'; }

std::string plural(std::uint64_t n, std::string_view one, std::string_view many) {
  return std::to_string(n) + " " + std::string(n == 1 ? one : many);
}

class ChunkParser {
 public:
  ChunkParser(std::string_view text, const TextChunk& chunk, const MeshLimits& limits, const Budgets& budget,
              std::int64_t bias, const Resolution* resolution, ObjChunk& out)
      : limits_(limits),
        base_(text.data()),
        p_(text.data() + chunk.begin),
        end_(text.data() + chunk.end),
        budget_(budget),
        bias_(bias),
        resolution_(resolution),
        out_(out) {}

  // False when it stopped at an error (out.failure).
  bool run() {
    while (p_ < end_) {
      skipBlanks();
      if (p_ >= end_) break;
      if (isLineEnd(*p_)) {
        ++p_;
        continue;
      }
      const char* const keyword = p_;
      while (p_ < end_ && !isBlank(*p_) && !isLineEnd(*p_)) ++p_;
      const std::size_t length = static_cast<std::size_t>(p_ - keyword);
      bool ok = true;
      if (length == 1 && keyword[0] == 'v')
        ok = readVertex(keyword);
      else if (length == 1 && keyword[0] == 'f')
        ok = readFace(keyword);
      else if (length == 2 && keyword[0] == 'v' && keyword[1] == 'n')
        ok = readNormal(keyword);
      // Anything else (comments, vt, o, g, s, usemtl, mtllib, l, p, curves...) draws nothing.
      if (!ok) return false;
      while (p_ < end_ && !isLineEnd(*p_)) ++p_;
    }
    return true;
  }

 private:
  bool fail(const char* at, std::string message) {
    out_.failure = {static_cast<std::size_t>(at - base_), std::move(message)};
    return false;
  }
  // Takes one element from `budget`; false (having failed, or stopped) if there is none.
  enum class Element { vertex, normal, triangle };
  bool take(Budget& budget, const char* at, Element element) {
    if (budget.take()) return true;
    if (budget.shared) {
      out_.outOfSharedBudget = true;
      return false;
    }
    switch (element) {
      case Element::vertex:
        return fail(at, "a mesh may have at most " + std::to_string(limits_.vertices) +
                            " vertices; this one is beyond that");
      case Element::normal:
        return fail(at, "a mesh may have at most " + std::to_string(limits_.normals) +
                            " normals; this one is beyond that");
      default:
        return fail(at, "a mesh may have at most " + std::to_string(limits_.triangles) +
                            " triangles; this face takes it past that");
    }
  }

  enum class Read { index, malformed, error };
  Read failed(const char* at, std::string message) {
    fail(at, std::move(message));
    return Read::error;
  }

  void skipBlanks() {
    while (p_ < end_ && isBlank(*p_)) ++p_;
  }
  // Skips blanks; true at the end of the statement (its line, or a comment).
  bool atStatementEnd() {
    skipBlanks();
    return p_ >= end_ || isLineEnd(*p_) || *p_ == '#';
  }
  const char* tokenEnd(const char* q) const {
    while (q < end_ && !isBlank(*q) && !isLineEnd(*q)) ++q;
    return q;
  }

  // The numbers of the rest of the statement: the first `keep` into `values`; how many there
  // were into `count`; the end of the last into `last`.
  bool readNumbers(float* values, int keep, int& count, const char*& last) {
    count = 0;
    last = p_;
    while (!atStatementEnd()) {
      const char* const start = p_;
      float value = 0.0f;
      // The short decimals of most files directly; anything else as a token.
      double shortValue = 0.0;
      const char* const stop = mesh_numbers::readShortDecimal(*p_ == '+' ? p_ + 1 : p_, end_, shortValue);
      if (stop && (stop == end_ || isBlank(*stop) || isLineEnd(*stop)) && std::isfinite(float(shortValue))) {
        value = static_cast<float>(shortValue);
        p_ = stop;
      } else {
        p_ = tokenEnd(p_);
        const std::string_view token(start, static_cast<std::size_t>(p_ - start));
        const mesh_numbers::Parsed parsed = mesh_numbers::parseCoordinate(token, value);
        if (parsed != mesh_numbers::Parsed::number) return fail(start, mesh_numbers::coordinateError(token, parsed));
      }
      if (count < keep) values[count] = value;
      ++count;
      last = p_;
    }
    return true;
  }

  bool readVertex(const char* keyword) {
    float xyz[3];
    int count = 0;
    const char* last = nullptr;
    if (!readNumbers(xyz, 3, count, last)) return false;
    if (count < 3)
      return fail(last, "a vertex needs 3 coordinates (v x y z), found " + std::to_string(count));
    // v x y z w (a weight for curves) and v x y z r g b (vertex colours) are common; the
    // extra numbers mean nothing to a triangle mesh.
    if (count != 3 && count != 4 && count != 6)
      return fail(keyword, "a vertex is v x y z, optionally followed by w or by r g b; this one has " +
                               std::to_string(count) + " numbers");
    if (!take(budget_.vertices, keyword, Element::vertex)) return false;
    out_.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
    return true;
  }

  bool readNormal(const char* keyword) {
    float xyz[3];
    int count = 0;
    const char* last = nullptr;
    if (!readNumbers(xyz, 3, count, last)) return false;
    if (count < 3) return fail(last, "a normal needs 3 components (vn x y z), found " + std::to_string(count));
    if (count > 3)
      return fail(keyword, "a normal is vn x y z; this one has " + std::to_string(count) + " numbers");
    if (!take(budget_.normals, keyword, Element::normal)) return false;
    out_.normals.emplace_back(xyz[0], xyz[1], xyz[2]);
    return true;
  }

  enum class Kind { vertex, texture, normal };

  // One index of a corner at q (advanced past it), checked and made a reference.
  Read readIndex(const char*& q, Kind kind, std::int32_t& reference) {
    const char* const start = q;
    const bool negative = q < end_ && *q == '-';
    if (q < end_ && (*q == '-' || *q == '+')) ++q;
    const std::uint64_t limit = kind == Kind::normal ? limits_.normals : limits_.vertices;
    std::uint64_t value = 0;
    if (!mesh_numbers::readDigits(q, end_, limit, value)) return Read::malformed;
    if (value - 1 < limit && kind != Kind::texture && !resolution_) {  // the common case, kept short
      if (!negative) {
        reference = static_cast<std::int32_t>(value - 1);
      } else {
        const std::int64_t local = kind == Kind::normal ? std::int64_t(out_.normals.size())
                                                        : std::int64_t(out_.positions.size());
        reference = static_cast<std::int32_t>(-1 - (local - std::int64_t(value) + bias_));
      }
      return Read::index;
    }
    return readIndexSlowly(start, q, negative, value, limit, kind, reference);
  }

  // The rest of readIndex: errors, texture coordinates, and the checks against the counts.
  [[gnu::noinline]] Read readIndexSlowly(const char* start, const char* q, bool negative, std::uint64_t value,
                                         std::uint64_t limit, Kind kind, std::int32_t& reference) {
    const char* const what = kind == Kind::vertex   ? "vertex index"
                             : kind == Kind::normal ? "normal index"
                                                    : "texture coordinate index";
    const char* const one = kind == Kind::vertex ? "vertex" : kind == Kind::normal ? "normal" : "texture coordinate";
    const char* const many =
        kind == Kind::vertex ? "vertices" : kind == Kind::normal ? "normals" : "texture coordinates";
    const std::string text = quoted(std::string_view(start, static_cast<std::size_t>(q - start)));
    if (value > limit)
      return failed(start, std::string(what) + " " + text + " is out of range: a mesh may have at most " +
                             std::to_string(limit) + " " + many);
    if (value == 0)
      return failed(start, std::string(what) + " 0 is not allowed: OBJ counts from 1 (and back from -1 for the last " +
                             one + " so far)");
    if (kind == Kind::texture) return Read::index;  // texture coordinates are not used
    const std::uint64_t local = kind == Kind::normal ? out_.normals.size() : out_.positions.size();
    reference = negative ? static_cast<std::int32_t>(-1 - (std::int64_t(local) - std::int64_t(value) + bias_))
                         : static_cast<std::int32_t>(value - 1);
    if (!resolution_) return Read::index;
    // Checking every reference against the counts (the merge found a bad one in this chunk).
    const std::uint64_t before = kind == Kind::normal ? resolution_->normalsBefore : resolution_->verticesBefore;
    const std::uint64_t total = kind == Kind::normal ? resolution_->normalTotal : resolution_->vertexTotal;
    if (!negative && value > total)
      return failed(start, std::string(what) + " " + text + " is out of range: " +
                             (total == 0 ? std::string("the file has no ") + many
                                         : "the file has " + plural(total, one, many)));
    if (negative && value > before + local)
      return failed(start, std::string(what) + " " + text + " is out of range: " +
                             (before + local == 0 ? std::string("there are no ") + many + " before this line"
                                                  : "there " + std::string(before + local == 1 ? "is " : "are ") +
                                                        plural(before + local, one, many) + " before this line"));
    return Read::index;
  }

  // v, v/vt, v//vn or v/vt/vn.
  bool readCorner(Corner& corner) {
    const char* const start = p_;
    const char* q = p_;
    corner.normal = absent;
    std::int32_t unused = 0;
    Read read = readIndex(q, Kind::vertex, corner.vertex);
    if (read == Read::index && q < end_ && *q == '/') {
      ++q;
      if (q < end_ && *q == '/') {
        ++q;
        read = readIndex(q, Kind::normal, corner.normal);
      } else {
        read = readIndex(q, Kind::texture, unused);
        if (read == Read::index && q < end_ && *q == '/') {
          ++q;
          read = readIndex(q, Kind::normal, corner.normal);
        }
      }
    }
    if (read == Read::error) return false;
    if (read == Read::malformed || (q < end_ && !isBlank(*q) && !isLineEnd(*q))) {
      const char* const end = tokenEnd(start);
      return fail(start, "expected a face corner (v, v/vt, v//vn or v/vt/vn, in whole numbers), found " +
                             quoted(std::string_view(start, static_cast<std::size_t>(end - start))));
    }
    p_ = q;
    return true;
  }

  bool readFace(const char* keyword) {
    std::uint64_t n = 0;
    Corner first{}, previous{};
    while (!atStatementEnd()) {
      Corner corner;
      if (!readCorner(corner)) return false;
      if (++n == 1) {
        first = corner;
      } else if (n >= 3) {
        if (!take(budget_.triangles, keyword, Element::triangle)) return false;
        MeshData::Triangle t;
        t.vertex[0] = static_cast<std::uint32_t>(first.vertex);
        t.vertex[1] = static_cast<std::uint32_t>(previous.vertex);
        t.vertex[2] = static_cast<std::uint32_t>(corner.vertex);
        t.normal[0] = first.normal;
        t.normal[1] = previous.normal;
        t.normal[2] = corner.normal;
        out_.triangles.push_back(t);
      }
      previous = corner;
    }
    if (n < 3) return fail(keyword, "a face needs at least 3 corners, this one has " + std::to_string(n));
    if (n == 4) out_.quads.push_back(static_cast<std::uint32_t>(out_.triangles.size() - 2));
    return true;
  }

  const MeshLimits& limits_;
  const char* const base_;
  const char* p_;
  const char* const end_;
  Budgets budget_;
  std::int64_t bias_;
  const Resolution* resolution_;
  ObjChunk& out_;
};

class Reader {
 public:
  Reader(const MeshText& text, const MeshChunking& chunking, const MeshLimits& limits)
      : file_(text),
        text_(text.text()),
        limits_(limits),
        bias_(static_cast<std::int64_t>(std::max(limits.vertices, limits.normals))),
        chunks_(splitText(text_, chunking, ChunkBoundary::afterLineEnd)),
        threads_(chunkThreads(chunking, chunks_.size())) {
    if (std::max(limits.vertices, limits.normals) > (std::size_t{1} << 29) || limits.triangles > (std::size_t{1} << 31))
      throw std::invalid_argument("readObjMesh: limits too large for the chunk references");
  }

  MeshData read() {
    std::vector<ObjChunk> parsed(chunks_.size());
    SharedLimit vertexLimit(limits_.vertices), normalLimit(limits_.normals), triangleLimit(limits_.triangles);
    forEachChunk(chunks_.size(), threads_, [&](std::size_t c) {
      parse(c, Budgets{{0, &vertexLimit}, {0, &normalLimit}, {0, &triangleLimit}}, nullptr, parsed[c]);
    });

    // In order, a chunk that failed, ran out of the shared limits or holds more than the
    // chunks before it leave is read again with what they leave of each limit: it then stops
    // at the first error in file order (the error reported), or reads to its end (it had
    // stopped while other chunks held elements they did not use).
    std::vector<std::uint64_t> verticesBefore(chunks_.size()), normalsBefore(chunks_.size()),
        trianglesBefore(chunks_.size());
    std::uint64_t vertices = 0, normals = 0, triangles = 0;
    for (std::size_t c = 0; c < chunks_.size(); ++c) {
      verticesBefore[c] = vertices;
      normalsBefore[c] = normals;
      trianglesBefore[c] = triangles;
      // (Counted exactly, the chunks before this one may leave it less than it took.)
      const bool beyondLimits = vertices + parsed[c].positions.size() > limits_.vertices ||
                                normals + parsed[c].normals.size() > limits_.normals ||
                                triangles + parsed[c].triangles.size() > limits_.triangles;
      if (!parsed[c].failure.message.empty() || parsed[c].outOfSharedBudget || beyondLimits) {
        parsed[c] = {};
        parse(c, exactBudgets(vertices, normals, triangles), nullptr, parsed[c]);
        if (!parsed[c].failure.message.empty()) failWith(parsed[c]);
      }
      vertices += parsed[c].positions.size();
      normals += parsed[c].normals.size();
      triangles += parsed[c].triangles.size();
    }

    // The chunks in order: one held in single vectors is moved, anything else is copied into
    // place (each chunk by its thread).
    MeshData mesh;
    const bool single = chunks_.size() == 1 && parsed[0].positions.oneVector() && parsed[0].normals.oneVector() &&
                        parsed[0].triangles.oneVector();
    if (single) {
      mesh.positions = parsed[0].positions.take();
      mesh.normals = parsed[0].normals.take();
      mesh.triangles = parsed[0].triangles.take();
    } else {
      reserveInHugePages(mesh.positions, vertices);
      reserveInHugePages(mesh.normals, normals);
      mesh.positions.resize(vertices);
      mesh.normals.resize(normals);
      forEachChunk(chunks_.size(), threads_, [&](std::size_t c) {
        parsed[c].positions.copyTo(mesh.positions.begin() + std::ptrdiff_t(verticesBefore[c]));
        parsed[c].normals.copyTo(mesh.normals.begin() + std::ptrdiff_t(normalsBefore[c]));
        parsed[c].positions = {};
        parsed[c].normals = {};
      });
      reserveInHugePages(mesh.triangles, triangles);
      mesh.triangles.resize(triangles);
    }

    // References made indices and checked; a chunk with a bad one is read again knowing the
    // counts, and stops at the first.
    std::vector<char> bad(chunks_.size(), 0);
    forEachChunk(chunks_.size(), threads_, [&](std::size_t c) {
      MeshData::Triangle* out = mesh.triangles.data() + trianglesBefore[c];
      if (single) {
        bad[c] = !resolveTriangles([out](std::size_t i) -> const MeshData::Triangle& { return out[i]; },
                                   mesh.triangles.size(), parsed[c].quads, verticesBefore[c], normalsBefore[c],
                                   mesh, out);
      } else {
        const BlockList<MeshData::Triangle>& in = parsed[c].triangles;
        bad[c] = !resolveTriangles([&in](std::size_t i) -> const MeshData::Triangle& { return in[i]; }, in.size(),
                                   parsed[c].quads, verticesBefore[c], normalsBefore[c], mesh, out);
      }
      parsed[c] = {};
    });
    for (std::size_t c = 0; c < chunks_.size(); ++c)
      if (bad[c]) {
        const Resolution resolution{verticesBefore[c], normalsBefore[c], vertices, normals};
        ObjChunk again;
        parse(c, exactBudgets(verticesBefore[c], normalsBefore[c], trianglesBefore[c]), &resolution, again);
        failWith(again);
      }
    return mesh;
  }

 private:
  void parse(std::size_t c, const Budgets& budgets, const Resolution* resolution, ObjChunk& out) const {
    ChunkParser(text_, chunks_[c], limits_, budgets, bias_, resolution, out).run();
  }

  // What the limits leave to a chunk after the counts before it.
  Budgets exactBudgets(std::uint64_t vertices, std::uint64_t normals, std::uint64_t triangles) const {
    return {{limits_.vertices - vertices, nullptr}, {limits_.normals - normals, nullptr},
            {limits_.triangles - triangles, nullptr}};
  }

  [[noreturn]] void failWith(const ObjChunk& again) const {
    if (again.failure.message.empty()) throw std::logic_error("readObjMesh: a chunk read again found no error");
    Diagnostic d;
    d.severity = Severity::error;
    d.location = file_.locate(again.failure.offset);
    d.message = again.failure.message;
    throw SourceError(std::move(d), file_.sourceFile());
  }

  // A reference made an index; false if it names no element.
  bool resolve(std::int32_t reference, std::uint64_t before, std::uint64_t total, std::int64_t& index) const {
    index = reference >= 0 ? reference : std::int64_t(before) + ((-1 - std::int64_t(reference)) - bias_);
    return index >= 0 && std::uint64_t(index) < total;
  }

  // A chunk's triangles (`count` of them, in(i) the i-th) with indices for references, into
  // `out` (which may be where in(i) reads: triangles i and i + 1 of a quad are both read before
  // either is written). A quad (two triangles of the fan 0 1 2, 0 2 3) is split along its shorter
  // diagonal, as tinyobjloader (the reader before this one) did: the two squared lengths in
  // float, and the diagonal from corner 1 to 3 when they are equal. A triangle is smooth when
  // all three corners have normals, else flat.
  template <class In>
  bool resolveTriangles(const In& in, std::size_t count, const std::vector<std::uint32_t>& quads,
                        std::uint64_t verticesBefore, std::uint64_t normalsBefore, const MeshData& mesh,
                        MeshData::Triangle* out) const {
    const std::uint64_t vertexTotal = mesh.positions.size(), normalTotal = mesh.normals.size();
    const auto indices = [&](const MeshData::Triangle& t, std::uint32_t (&vertex)[3], std::int32_t (&normal)[3]) {
      for (int k = 0; k < 3; ++k) {
        std::int64_t index = 0;
        if (!resolve(static_cast<std::int32_t>(t.vertex[k]), verticesBefore, vertexTotal, index)) return false;
        vertex[k] = static_cast<std::uint32_t>(index);
        if (t.normal[k] == absent) {
          normal[k] = -1;
        } else {
          if (!resolve(t.normal[k], normalsBefore, normalTotal, index)) return false;
          normal[k] = static_cast<std::int32_t>(index);
        }
      }
      return true;
    };
    const auto write = [](MeshData::Triangle& t, const std::uint32_t* vertex, const std::int32_t* normal,
                          int a, int b, int c) {
      t.vertex[0] = vertex[a];
      t.vertex[1] = vertex[b];
      t.vertex[2] = vertex[c];
      const bool smooth = normal[a] >= 0 && normal[b] >= 0 && normal[c] >= 0;
      t.normal[0] = smooth ? normal[a] : -1;
      t.normal[1] = smooth ? normal[b] : -1;
      t.normal[2] = smooth ? normal[c] : -1;
    };
    std::size_t nextQuad = 0;
    for (std::size_t i = 0; i < count; ++i) {
      std::uint32_t vertex[3];
      std::int32_t normal[3];
      if (!indices(in(i), vertex, normal)) return false;
      if (nextQuad < quads.size() && quads[nextQuad] == i) {
        ++nextQuad;
        std::uint32_t second[3];
        std::int32_t secondNormal[3];
        if (!indices(in(i + 1), second, secondNormal)) return false;
        const std::uint32_t v[4] = {vertex[0], vertex[1], vertex[2], second[2]};
        const std::int32_t n[4] = {normal[0], normal[1], normal[2], secondNormal[2]};
        const glm::vec3 &p0 = mesh.positions[v[0]], &p1 = mesh.positions[v[1]], &p2 = mesh.positions[v[2]],
                        &p3 = mesh.positions[v[3]];
        const float e02x = p2.x - p0.x, e02y = p2.y - p0.y, e02z = p2.z - p0.z;
        const float e13x = p3.x - p1.x, e13y = p3.y - p1.y, e13z = p3.z - p1.z;
        const float squared02 = e02x * e02x + e02y * e02y + e02z * e02z;
        const float squared13 = e13x * e13x + e13y * e13y + e13z * e13z;
        if (squared02 < squared13) {
          write(out[i], v, n, 0, 1, 2);
          write(out[i + 1], v, n, 0, 2, 3);
        } else {
          write(out[i], v, n, 0, 1, 3);
          write(out[i + 1], v, n, 1, 2, 3);
        }
        ++i;
        continue;
      }
      write(out[i], vertex, normal, 0, 1, 2);
    }
    return true;
  }

  const MeshText& file_;
  std::string_view text_;
  MeshLimits limits_;
  std::int64_t bias_;
  std::vector<TextChunk> chunks_;
  unsigned threads_;
};

}  // namespace

MeshData readObjMesh(const MeshText& text, const MeshChunking& chunking, const MeshLimits& limits) {
  return Reader(text, chunking, limits).read();
}

MeshData readObjMesh(std::shared_ptr<const SourceFile> file, const MeshChunking& chunking, const MeshLimits& limits) {
  if (!file) throw std::invalid_argument("readObjMesh: no file");
  return readObjMesh(MeshText(std::move(file)), chunking, limits);
}

MeshData readObjMesh(const std::filesystem::path& path) { return readObjMesh(MeshText::read(path, path.string())); }

}  // namespace hillray
