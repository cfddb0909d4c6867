#pragma once
// The state file an interrupted render leaves beside its image (OUT.hillray-state), from which
// `render --continue` finishes the same image: what the render depends on (to refuse a state
// that belongs to another scene or other options), which tiles are finished, and their pixels
// as linear colour in IEEE-754 binary64 (and alpha): as the renderer made them when the render
// kept its frame of doubles, so the finished image is quantised once, at the end, from exactly
// the numbers an uninterrupted render has; or, when it kept only its file's 8- or 16-bit
// samples (cli/render_job.cpp), each sample / 255 or / 65535, which quantises back to the
// same sample (the bit depth is one of the options a state must match); a finished tile's
// pixels outside --region are black then (the file never holds them).
//
// Layout (version 1): text lines, then the pixels, then a last line:
//   hillray-render-state 1
//   scene <bytes> <absolute path>
//   options <bytes> <key=value ...>
//   size <width> <height> <channels: 3, or 4 with alpha>
//   file <size> <hash, 16 hex digits> <bytes> <path>      one per file the scene read
//   tiles <count> <index> <index> ...                      frame tile indices (render/renderer.hpp)
//   pixels <bytes>
//   <per tile in that order, row by row: channels x 8 bytes per pixel, little-endian>
//   end
// Strings are preceded by their length in bytes, so paths may hold any character. The hash is
// 64-bit FNV-1a of the file's bytes: it tells an edited file from an unchanged one, it is not
// meant to withstand a forger.

#include "image/image.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hillray::cli {

struct FileFingerprint {
  std::string path;
  std::uint64_t size = 0;
  std::uint64_t hash = 0;

  bool operator==(const FileFingerprint&) const = default;
};

// What a render's image depends on, besides the program.
struct RenderIdentity {
  std::string scene;    // absolute path of the scene file
  std::string options;  // "key=value" words separated by spaces, in a fixed order
  int width = 0;
  int height = 0;
  bool alpha = false;
  std::vector<FileFingerprint> files;  // every file the scene read, the scene first
};

struct RenderState {
  RenderIdentity identity;
  std::vector<int> tiles;  // finished
  Image image;             // frame-sized; only the finished tiles' pixels are kept and restored
};

// OUT.hillray-state
std::filesystem::path stateFileFor(const std::filesystem::path& output);

// 64-bit FNV-1a.
std::uint64_t contentHash(std::string_view bytes);

// The file's size and hash; throws std::runtime_error if it cannot be read.
FileFingerprint fingerprint(const std::filesystem::path& file);

// What a file looks like from outside, from its inode (stat): which file it is, its size, and
// the times of its last change of contents and of inode (the second cannot be set back by
// hand). A render without --continue takes its files' stamps when it starts and makes their
// fingerprints (a pass over every byte) only if it writes a state file.
struct FileStamp {
  std::filesystem::path path;
  std::uint64_t device = 0, inode = 0, size = 0;
  std::int64_t modifiedSeconds = 0, modifiedNanoseconds = 0;
  std::int64_t changedSeconds = 0, changedNanoseconds = 0;

  bool operator==(const FileStamp&) const = default;
};

// Throws std::runtime_error if the file cannot be looked at.
FileStamp fileStamp(const std::filesystem::path& file);

// The fingerprints of the stamped files, in order, as `fingerprint` makes them. Throws
// std::runtime_error naming the first file whose stamp is no longer what it was (before or
// after its bytes are read): its fingerprint would not be that of what the render read.
std::vector<FileFingerprint> fingerprintsIfUnchanged(const std::vector<FileStamp>& stamps);

// Writes `state` atomically (platform/atomic_file.hpp); the tiles are those of frameTiles for
// the identity's size. Throws std::runtime_error if it cannot.
void writeRenderState(const std::filesystem::path& path, const RenderState& state);

// Reads a state file written by writeRenderState. The tiles' pixels go into a frame-sized
// image (alpha filled when the state has it). Throws std::runtime_error naming the file for a
// file that is not a state file, another version, a truncated one or one whose tiles are not
// tiles of the frame.
RenderState readRenderState(const std::filesystem::path& path);

// Why `stored` is not a state of the render `now` describes, as a message (empty: it is):
// the scene, a changed or added or missing file, an option that differs (naming it with both
// values), the size.
std::string identityMismatch(const RenderIdentity& stored, const RenderIdentity& now);

}  // namespace hillray::cli
