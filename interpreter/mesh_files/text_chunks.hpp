#pragma once
// Splitting a mesh file's text into chunks that are parsed on all cores, and what the readers
// share around that: running one function per chunk on several threads, and turning a byte
// offset into the line:column of a diagnostic.
//
// A chunk boundary is a byte offset moved forward to a place where the format lets a chunk
// start: for OBJ just after a line end, for Hill's format at a whitespace byte (no token
// spans two chunks). The readers parse every chunk on its own, then merge the chunks in order
// and fix up what a chunk cannot know alone (how many elements the chunks before it hold).
// Results and errors do not depend on where the boundaries fall: the tests cut files at
// awkward places and compare with a single chunk.
//
// A chunk does not count lines: an error keeps its byte offset, and the line is counted (from
// the start of the file, once) only when the error is reported.

#include "grammar/source.hpp"

#include <cstddef>
#include <functional>
#include <string_view>
#include <vector>

namespace hillray {

// How a reader splits its text. Empty `cuts`: one chunk per thread, of about equal size (a
// single chunk for files below minimumChunkBytes each). `cuts` given (the tests): exactly
// there, each moved forward to the next allowed boundary. `threads` 0: one per hardware
// thread, as the renderer counts them.
struct MeshChunking {
  std::vector<std::size_t> cuts;
  unsigned threads = 0;

  static constexpr std::size_t minimumChunkBytes = std::size_t{1} << 20;
};

struct TextChunk {
  std::size_t begin = 0, end = 0;  // [begin, end) in the text
};

enum class ChunkBoundary {
  afterLineEnd,  // a chunk starts at the start of a line (after '\n')
  atWhitespace,  // a chunk starts at a space, tab, CR, LF, FF or VT
};

// The chunks, in order, covering the text without gaps or overlaps; never empty (an empty
// text is one empty chunk); chunks that the moves made empty are left out.
std::vector<TextChunk> splitText(std::string_view text, const MeshChunking& chunking, ChunkBoundary boundary);

// Threads to use for `chunks` chunks under `chunking`.
unsigned chunkThreads(const MeshChunking& chunking, std::size_t chunks);

// Calls work(i) for every i in [0, count), on up to `threads` threads (the calling thread is
// one of them). An exception thrown by a call is rethrown here, after all threads stop (the
// first one thrown, if several are).
void forEachChunk(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& work);

// The line and column (1-based, in bytes) of `offset` in `file`'s text.
SourceLocation locateOffset(const SourceFile& file, std::size_t offset);

}  // namespace hillray
