#include "interpreter/mesh_files/text_chunks.hpp"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <exception>
#include <mutex>
#include <thread>

namespace hillray {

namespace {

bool isWhitespace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// The first allowed boundary at or after `cut`.
std::size_t moveToBoundary(std::string_view text, std::size_t cut, ChunkBoundary boundary) {
  if (cut == 0 || cut >= text.size()) return std::min(cut, text.size());
  if (boundary == ChunkBoundary::afterLineEnd) {
    if (text[cut - 1] == '\n') return cut;
    const void* newline = std::memchr(text.data() + cut, '\n', text.size() - cut);
    return newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - text.data()) + 1 : text.size();
  }
  while (cut < text.size() && !isWhitespace(text[cut])) ++cut;
  return cut;
}

unsigned hardwareThreads() { return std::max(1u, std::thread::hardware_concurrency()); }

}  // namespace

std::vector<TextChunk> splitText(std::string_view text, const MeshChunking& chunking, ChunkBoundary boundary) {
  std::vector<std::size_t> cuts = chunking.cuts;
  if (cuts.empty()) {
    const std::size_t threads = chunking.threads > 0 ? chunking.threads : hardwareThreads();
    const std::size_t count =
        std::max<std::size_t>(1, std::min(threads, text.size() / MeshChunking::minimumChunkBytes));
    for (std::size_t i = 1; i < count; ++i) cuts.push_back(text.size() / count * i);
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<TextChunk> chunks;
  std::size_t begin = 0;
  for (const std::size_t cut : cuts) {
    const std::size_t end = moveToBoundary(text, cut, boundary);
    if (end <= begin) continue;
    chunks.push_back({begin, end});
    begin = end;
  }
  if (begin < text.size() || chunks.empty()) chunks.push_back({begin, text.size()});
  return chunks;
}

unsigned chunkThreads(const MeshChunking& chunking, std::size_t chunks) {
  const std::size_t threads = chunking.threads > 0 ? chunking.threads : hardwareThreads();
  return static_cast<unsigned>(std::max<std::size_t>(1, std::min(threads, chunks)));
}

void forEachChunk(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& work) {
  if (count == 0) return;
  if (threads <= 1 || count == 1) {
    for (std::size_t i = 0; i < count; ++i) work(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr firstError;
  std::mutex errorMutex;
  const auto run = [&] {
    for (std::size_t i; !failed.load(std::memory_order_relaxed) && (i = next.fetch_add(1)) < count;) {
      try {
        work(i);
      } catch (...) {
        std::lock_guard lock(errorMutex);
        if (!firstError) firstError = std::current_exception();
        failed = true;
      }
    }
  };
  {
    std::vector<std::jthread> helpers;
    helpers.reserve(threads - 1);
    for (unsigned t = 1; t < threads; ++t) helpers.emplace_back(run);
    run();
  }  // joins
  if (firstError) std::rethrow_exception(firstError);
}

SourceLocation locateOffset(const SourceFile& file, std::size_t offset) {
  const std::string_view text = file.text;
  offset = std::min(offset, text.size());
  std::uint32_t line = 1;
  std::size_t lineStart = 0;
  for (const char* p = text.data(); ;) {
    const void* newline = std::memchr(p, '\n', static_cast<std::size_t>(text.data() + offset - p));
    if (!newline) break;
    ++line;
    p = static_cast<const char*>(newline) + 1;
    lineStart = static_cast<std::size_t>(p - text.data());
  }
  SourceLocation where;
  where.file = &file;
  where.line = line;
  where.column = static_cast<std::uint32_t>(offset - lineStart + 1);
  return where;
}

}  // namespace hillray
