#include "cli/render_state.hpp"

#include "platform/atomic_file.hpp"
#include "render/renderer.hpp"

#include <sys/stat.h>

#include <bit>
#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace hillray::cli {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view magic = "hillray-render-state";
constexpr int version = 1;

std::string lengthPrefixed(std::string_view text) { return std::to_string(text.size()) + " " + std::string(text); }

void appendDouble(std::string& out, double value) {
  const auto bits = std::bit_cast<std::uint64_t>(value);
  for (int byte = 0; byte < 8; ++byte) out += static_cast<char>((bits >> (8 * byte)) & 0xffu);
}

double doubleAt(std::string_view bytes, size_t offset) {
  std::uint64_t bits = 0;
  for (int byte = 0; byte < 8; ++byte) {
    bits |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[offset + byte])) << (8 * byte);
  }
  return std::bit_cast<double>(bits);
}

int channelsOf(const RenderIdentity& identity) { return identity.alpha ? 4 : 3; }

size_t tilePixels(const Tile& tile) {
  return static_cast<size_t>(tile.x1 - tile.x0) * static_cast<size_t>(tile.y1 - tile.y0);
}

// Reads the text part of a state file, field by field; every failure names the file.
class Reader {
 public:
  Reader(std::string text, fs::path path) : text_(std::move(text)), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("'" + path_.string() + "' is not a hillray render state file that can be read (" + why +
                             "); render without --continue to start again");
  }

  void expectWord(std::string_view word) {
    if (text_.compare(position_, word.size(), word) != 0) fail("expected `" + std::string(word) + "`");
    position_ += word.size();
    expectSpaceOrEnd();
  }

  std::uint64_t number() {
    size_t end = position_;
    while (end < text_.size() && text_[end] >= '0' && text_[end] <= '9') ++end;
    if (end == position_ || end - position_ > 19) fail("expected a number");
    const std::uint64_t value = std::stoull(text_.substr(position_, end - position_));
    position_ = end;
    expectSpaceOrEnd();
    return value;
  }

  std::uint64_t hex() {
    if (position_ + 16 > text_.size()) fail("expected a hash");
    std::uint64_t value = 0;
    for (int i = 0; i < 16; ++i) {
      const char c = text_[position_ + i];
      const int digit = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
      if (digit < 0) fail("expected a hash");
      value = value << 4 | static_cast<std::uint64_t>(digit);
    }
    position_ += 16;
    expectSpaceOrEnd();
    return value;
  }

  std::string string() {
    const std::uint64_t length = number();
    if (length > text_.size() - position_) fail("a string runs past the end");
    std::string value = text_.substr(position_, length);
    position_ += length;
    expectSpaceOrEnd();
    return value;
  }

  bool atWord(std::string_view word) const { return text_.compare(position_, word.size(), word) == 0; }

  std::string_view bytes(size_t count) {
    if (count > text_.size() - position_) fail("the pixels are cut short");
    const std::string_view view = std::string_view(text_).substr(position_, count);
    position_ += count;
    return view;
  }

  void expectEnd() {
    if (text_.compare(position_, std::string::npos, "end\n") != 0) fail("it does not end with `end`");
  }

 private:
  void expectSpaceOrEnd() {
    if (position_ < text_.size() && (text_[position_] == ' ' || text_[position_] == '\n')) ++position_;
  }

  std::string text_;
  fs::path path_;
  size_t position_ = 0;
};

std::map<std::string, std::string> optionWords(std::string_view text) {
  std::map<std::string, std::string> words;
  std::istringstream in{std::string(text)};
  std::string word;
  while (in >> word) {
    const size_t equals = word.find('=');
    words[word.substr(0, equals)] = equals == std::string::npos ? "" : word.substr(equals + 1);
  }
  return words;
}

}  // namespace

fs::path stateFileFor(const fs::path& output) {
  fs::path state = output;
  state += ".hillray-state";
  return state;
}

namespace {

constexpr std::uint64_t fnvOffsetBasis = 0xcbf29ce484222325ull;
constexpr std::uint64_t fnvPrime = 0x100000001b3ull;

std::uint64_t hashOnward(std::uint64_t hash, std::string_view bytes) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= fnvPrime;
  }
  return hash;
}

}  // namespace

std::uint64_t contentHash(std::string_view bytes) { return hashOnward(fnvOffsetBasis, bytes); }

FileFingerprint fingerprint(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + file.string() + "'");
  // In pieces: a mesh file may be large.
  std::vector<char> buffer(1 << 16);
  std::uint64_t hash = fnvOffsetBasis;
  std::uint64_t size = 0;
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto got = static_cast<size_t>(in.gcount());
    hash = hashOnward(hash, std::string_view(buffer.data(), got));
    size += got;
  }
  if (in.bad()) throw std::runtime_error("cannot read '" + file.string() + "'");
  std::error_code error;
  const fs::path absolute = fs::absolute(file, error);
  return FileFingerprint{(error ? file : absolute).lexically_normal().string(), size, hash};
}

FileStamp fileStamp(const fs::path& file) {
  struct stat status {};
  if (::stat(file.c_str(), &status) != 0) {
    throw std::runtime_error("cannot look at '" + file.string() + "': " + std::strerror(errno));
  }
  FileStamp stamp;
  stamp.path = file;
  stamp.device = static_cast<std::uint64_t>(status.st_dev);
  stamp.inode = static_cast<std::uint64_t>(status.st_ino);
  stamp.size = static_cast<std::uint64_t>(status.st_size);
  stamp.modifiedSeconds = status.st_mtim.tv_sec;
  stamp.modifiedNanoseconds = status.st_mtim.tv_nsec;
  stamp.changedSeconds = status.st_ctim.tv_sec;
  stamp.changedNanoseconds = status.st_ctim.tv_nsec;
  return stamp;
}

std::vector<FileFingerprint> fingerprintsIfUnchanged(const std::vector<FileStamp>& stamps) {
  std::vector<FileFingerprint> fingerprints;
  for (const FileStamp& stamp : stamps) {
    const auto changed = [&] {
      return std::runtime_error("'" + stamp.path.string() +
                                "' changed while the image was rendered: its state cannot be kept");
    };
    if (fileStamp(stamp.path) != stamp) throw changed();
    fingerprints.push_back(fingerprint(stamp.path));
    if (fileStamp(stamp.path) != stamp) throw changed();
  }
  return fingerprints;
}

void writeRenderState(const fs::path& path, const RenderState& state) {
  const RenderIdentity& id = state.identity;
  const std::vector<Tile> tiles = frameTiles(id.width, id.height);
  const int channels = channelsOf(id);
  std::string out;
  out += std::string(magic) + " " + std::to_string(version) + "\n";
  out += "scene " + lengthPrefixed(id.scene) + "\n";
  out += "options " + lengthPrefixed(id.options) + "\n";
  out += "size " + std::to_string(id.width) + " " + std::to_string(id.height) + " " + std::to_string(channels) + "\n";
  for (const FileFingerprint& file : id.files) {
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016" PRIx64, file.hash);
    out += "file " + std::to_string(file.size) + " " + hash + " " + lengthPrefixed(file.path) + "\n";
  }
  out += "tiles " + std::to_string(state.tiles.size());
  size_t pixels = 0;
  for (const int index : state.tiles) {
    if (index < 0 || static_cast<size_t>(index) >= tiles.size()) throw std::logic_error("a state's tile is not in the frame");
    out += " " + std::to_string(index);
    pixels += tilePixels(tiles[static_cast<size_t>(index)]);
  }
  out += "\n";
  out += "pixels " + std::to_string(pixels * static_cast<size_t>(channels) * 8) + "\n";
  out.reserve(out.size() + pixels * static_cast<size_t>(channels) * 8 + 4);
  for (const int index : state.tiles) {
    const Tile& tile = tiles[static_cast<size_t>(index)];
    for (int y = tile.y0; y < tile.y1; ++y) {
      for (int x = tile.x0; x < tile.x1; ++x) {
        const Color& colour = state.image.at(x, y);
        appendDouble(out, colour.r);
        appendDouble(out, colour.g);
        appendDouble(out, colour.b);
        if (id.alpha) appendDouble(out, state.image.alpha[static_cast<size_t>(y) * id.width + x]);
      }
    }
  }
  out += "end\n";
  platform::writeTextFileAtomically(path, out);
}

RenderState readRenderState(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path.string() + "'");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  Reader reader(std::move(bytes).str(), path);

  RenderState state;
  RenderIdentity& id = state.identity;
  reader.expectWord(magic);
  if (reader.number() != version) reader.fail("another version");
  reader.expectWord("scene");
  id.scene = reader.string();
  reader.expectWord("options");
  id.options = reader.string();
  reader.expectWord("size");
  const std::uint64_t width = reader.number(), height = reader.number(), channels = reader.number();
  if (width == 0 || height == 0 || width > 65536 || height > 65536 || (channels != 3 && channels != 4)) {
    reader.fail("a bad size");
  }
  id.width = static_cast<int>(width);
  id.height = static_cast<int>(height);
  id.alpha = channels == 4;
  while (reader.atWord("file ")) {
    reader.expectWord("file");
    FileFingerprint file;
    file.size = reader.number();
    file.hash = reader.hex();
    file.path = reader.string();
    id.files.push_back(std::move(file));
  }
  const std::vector<Tile> tiles = frameTiles(id.width, id.height);
  reader.expectWord("tiles");
  const std::uint64_t count = reader.number();
  if (count > tiles.size()) reader.fail("more tiles than the frame has");
  std::set<int> seen;
  size_t pixels = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::uint64_t index = reader.number();
    if (index >= tiles.size() || !seen.insert(static_cast<int>(index)).second) reader.fail("a tile not in the frame");
    state.tiles.push_back(static_cast<int>(index));
    pixels += tilePixels(tiles[index]);
  }
  reader.expectWord("pixels");
  const size_t byteCount = pixels * channels * 8;
  if (reader.number() != byteCount) reader.fail("the pixel count does not match the tiles");
  const std::string_view data = reader.bytes(byteCount);
  reader.expectEnd();

  state.image = Image(id.width, id.height);
  if (id.alpha) state.image.alpha.assign(state.image.pixels.size(), 0.0);
  size_t offset = 0;
  for (const int index : state.tiles) {
    const Tile& tile = tiles[static_cast<size_t>(index)];
    for (int y = tile.y0; y < tile.y1; ++y) {
      for (int x = tile.x0; x < tile.x1; ++x) {
        Color& colour = state.image.at(x, y);
        colour.r = doubleAt(data, offset);
        colour.g = doubleAt(data, offset + 8);
        colour.b = doubleAt(data, offset + 16);
        offset += 24;
        if (id.alpha) {
          state.image.alpha[static_cast<size_t>(y) * id.width + x] = doubleAt(data, offset);
          offset += 8;
        }
      }
    }
  }
  return state;
}

std::string identityMismatch(const RenderIdentity& stored, const RenderIdentity& now) {
  if (stored.scene != now.scene) {
    return "it was made for the scene '" + stored.scene + "', not '" + now.scene + "'";
  }
  if (stored.options != now.options) {
    const auto before = optionWords(stored.options);
    const auto after = optionWords(now.options);
    std::string differences;
    std::set<std::string> keys;
    for (const auto& [key, value] : before) keys.insert(key);
    for (const auto& [key, value] : after) keys.insert(key);
    for (const std::string& key : keys) {
      const auto was = before.find(key);
      const auto is = after.find(key);
      const std::string wasText = was == before.end() ? "(not set)" : was->second;
      const std::string isText = is == after.end() ? "(not set)" : is->second;
      if (wasText == isText) continue;
      if (!differences.empty()) differences += ", ";
      differences += key + " was " + wasText + ", now " + isText;
    }
    return "the render options differ (" + differences + ")";
  }
  if (stored.width != now.width || stored.height != now.height || stored.alpha != now.alpha) {
    return "the image size or channels differ";
  }
  for (const FileFingerprint& file : stored.files) {
    bool found = false;
    for (const FileFingerprint& current : now.files) {
      if (current.path != file.path) continue;
      found = true;
      if (current.size != file.size || current.hash != file.hash) return "'" + file.path + "' has changed since";
    }
    if (!found) return "the scene no longer reads '" + file.path + "'";
  }
  for (const FileFingerprint& current : now.files) {
    bool found = false;
    for (const FileFingerprint& file : stored.files) found = found || file.path == current.path;
    if (!found) return "the scene now reads '" + current.path + "' as well";
  }
  return {};
}

}  // namespace hillray::cli
