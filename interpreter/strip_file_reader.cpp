#include "interpreter/strip_file_reader.hpp"

#include "interpreter/mesh_files/mesh_numbers.hpp"
#include "platform/regular_file.hpp"
#include "render/shapes/extrusion.hpp"

#include <glm/vec2.hpp>

#include <algorithm>
#include <charconv>
#include <new>
#include <system_error>
#include <string>
#include <string_view>
#include <utility>

namespace hillray {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

[[noreturn]] void failAt(const SourceLocation& where, std::string message) {
  throw SourceError(Diagnostic{Severity::error, where, std::move(message), {}});
}

class StripFileReader {
 public:
  explicit StripFileReader(std::shared_ptr<const SourceFile> file)
      : file_(std::move(file)), text_(file_->text) {}

  std::shared_ptr<const TriangleMesh> read(std::vector<Diagnostic>& warnings) {
    const std::size_t count = readCount();
    // Every coordinate takes at least one byte and a separator: no more is reserved than the
    // file can hold, so a count that lies costs nothing before the file's end says so.
    const std::size_t possible = std::min(count, (text_.size() + 1) / 4);
    std::vector<glm::vec2> points;
    std::vector<std::size_t> offsets;  // of each point's x
    points.reserve(possible);
    offsets.reserve(possible);
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t at = nextTokenStart();
      const float x = readCoordinate(i, "x");
      const float y = readCoordinate(i, "y");
      points.emplace_back(x, y);
      offsets.push_back(at);
    }
    if (const std::size_t rest = nextTokenStart(); rest < text_.size()) {
      Diagnostic d;
      d.severity = Severity::warning;
      d.location = locate(rest);
      d.message = "text after the last point is ignored (the count says " + std::to_string(count) +
                  " points; the course code's reader stops there too)";
      warnings.push_back(std::move(d));
    }
    try {
      return makeExtrusion(points);
    } catch (const ExtrusionError& error) {
      Diagnostic d;
      d.severity = Severity::error;
      d.location = locate(error.points().empty() ? countOffset_ : offsets[error.points()[0]]);
      d.message = std::string("these points make no solid: ") + error.what();
      for (std::size_t k = 1; k < error.points().size(); ++k) {
        const std::size_t index = error.points()[k];
        const SourceLocation where = locate(offsets[index]);
        d.notes.push_back("note: point " + std::to_string(index + 1) + " is at line " +
                          std::to_string(where.line) + ", column " + std::to_string(where.column));
      }
      throw SourceError(std::move(d), file_);
    }
  }

 private:
  // The line and column of a byte offset (the text is small: counted from the start).
  SourceLocation locate(std::size_t offset) const {
    SourceLocation location{file_.get(), 1, 1};
    for (std::size_t i = 0; i < offset && i < text_.size(); ++i) {
      if (text_[i] == '\n') {
        ++location.line;
        location.column = 1;
      } else {
        ++location.column;
      }
    }
    return location;
  }

  // The start of the next token (or the end of the text), skipping white space.
  std::size_t nextTokenStart() {
    while (position_ < text_.size() && isSpace(text_[position_])) ++position_;
    return position_;
  }

  // The next token, or an error at the end of the file naming what was expected.
  std::string_view nextToken(const std::string& expected) {
    const std::size_t start = nextTokenStart();
    if (start >= text_.size()) {
      std::size_t end = text_.size();
      while (end > 0 && isSpace(text_[end - 1])) --end;
      fail(end, "expected " + expected + ", the file ends");
    }
    while (position_ < text_.size() && !isSpace(text_[position_])) ++position_;
    return text_.substr(start, position_ - start);
  }

  std::size_t readCount() {
    const std::string_view token = nextToken("the number of points");
    countOffset_ = position_ - token.size();
    std::uint64_t value = 0;
    const char* p = token.data();
    const bool digits = mesh_numbers::readDigits(p, token.data() + token.size(), maxStripPoints, value);
    if (!digits || p != token.data() + token.size()) {
      fail(countOffset_, "expected the number of points (a whole number), found " + mesh_numbers::quoted(token));
    }
    if (value > maxStripPoints) {
      fail(countOffset_, "the count " + mesh_numbers::quoted(token) + " is above the limit of " +
                             std::to_string(maxStripPoints) + " points");
    }
    return static_cast<std::size_t>(value);
  }

  float readCoordinate(std::size_t point, const char* axis) {
    const std::string what = std::string(axis) + " of point " + std::to_string(point + 1);
    const std::string_view token = nextToken("the " + what);
    float value = 0.0f;
    const mesh_numbers::Parsed parsed = mesh_numbers::parseCoordinate(token, value);
    if (parsed != mesh_numbers::Parsed::number) {
      fail(position_ - token.size(), mesh_numbers::coordinateError(token, parsed) + " (the " + what + ")");
    }
    return value;
  }

  [[noreturn]] void fail(std::size_t offset, std::string message) const {
    Diagnostic d;
    d.severity = Severity::error;
    d.location = locate(offset);
    d.message = std::move(message);
    throw SourceError(std::move(d), file_);
  }

  std::shared_ptr<const SourceFile> file_;
  std::string_view text_;
  std::size_t position_ = 0;
  std::size_t countOffset_ = 0;
};

}  // namespace

ExtrusionFile readExtrusion(std::shared_ptr<const SourceFile> file) {
  ExtrusionFile result;
  result.shape = StripFileReader(file).read(result.warnings);
  result.file = std::move(file);
  return result;
}

ExtrusionFile readExtrusionFile(const std::filesystem::path& path, const SourceLocation& where) {
  const std::string shown = path.string();
  // Refuses a FIFO, a device or a directory by kind, without blocking (platform/regular_file.hpp).
  std::string text;
  try {
    const platform::RegularFile file(path);
    if (file.size() > maxStripFileBytes) {
      failAt(where, "extrude file '" + shown + "' is " + std::to_string(file.size()) +
                        " bytes; hillray reads point files of at most " + std::to_string(maxStripFileBytes) +
                        " bytes");
    }
    text = file.readAll(maxStripFileBytes);
  } catch (const platform::FileReadError& error) {
    failAt(where, "cannot read the extrude file '" + shown + "': " + error.what());
  }
  auto file = std::make_shared<SourceFile>();
  file->name = shown;
  file->text = std::move(text);
  return readExtrusion(std::move(file));
}

}  // namespace hillray
