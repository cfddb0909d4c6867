#pragma once
// The bytes of a mesh file, as the readers parse them, and the SourceFile their diagnostics
// point into.
//
// A file is read whole (the readers need its text for located errors), after checking what it
// is: a regular file (a FIFO or a device would block or never end) of at most
// limits::maxMeshFileBytes (mesh_limits.hpp), checked with fstat before anything is read or
// allocated. The bytes go into memory that is neither zeroed first nor copied afterwards, read
// by several threads at once: on a 76 MB file, zeroing and faulting in a std::string cost as
// much as parsing. The SourceFile (which holds its text as a std::string) is made from the
// bytes only when a diagnostic needs one.
//
// Errors throw SourceError at `where` (the `mesh` statement) when given, else unlocated; the
// message names the file as `shownName`.

#include "grammar/diagnostic.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace hillray {

class MeshText {
 public:
  // Text already in a SourceFile (the tests, and text that is not a file).
  explicit MeshText(std::shared_ptr<const SourceFile> file);

  static MeshText read(const std::filesystem::path& path, const std::string& shownName,
                       const SourceLocation* where = nullptr);

  std::string_view text() const { return text_; }
  const std::string& name() const { return name_; }

  // The SourceFile of this text, made (a copy of the bytes) the first time it is asked for.
  // Not thread-safe: the readers ask for it only on the calling thread.
  const std::shared_ptr<const SourceFile>& sourceFile() const;

  // The line and column of `offset` in sourceFile() (text_chunks.hpp: locateOffset).
  SourceLocation locate(std::size_t offset) const;

 private:
  struct Bytes;
  MeshText(std::string name, std::shared_ptr<const Bytes> bytes);

  std::string name_;
  std::shared_ptr<const Bytes> bytes_;  // when read from a file
  std::string_view text_;
  mutable std::shared_ptr<const SourceFile> file_;
};

}  // namespace hillray
