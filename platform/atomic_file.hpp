#pragma once
// Writing a file so that it is never seen half-written: the content goes to a temporary file
// beside the target, which is then renamed onto the target (rename replaces a file atomically
// within one file system). If anything fails, the temporary file is removed and the target is
// untouched: a failed write (disk full, a bad format, an error in the writer) or an
// interrupted one (the process killed) leaves the old file or the new one, never a part.
//
// The file is not flushed to the disk (fsync) before the rename: that would guard against a
// crash of the machine as well, at about 13 ms per file on the build machine's ext4, more
// than a small render takes. (On ext4, Debian's default, with its default auto_da_alloc, a
// file renamed over an existing one is written out before the rename is committed anyway.)
//
// The temporary file is hidden, in the target's directory (so the rename never crosses file
// systems) and ends in the target's own extension, so that a writer that chooses a format
// by the name (OpenImageIO) sees the target's: `dir/out.png` -> `dir/.out.png.tmp-<pid>-<n>.png`.
//
// What is at the path decides how it is written:
// - a regular file, or nothing: as above;
// - a symbolic link (to a link, ...): the file it finally points to is written as above, in
//   that file's directory; the link itself stays (a link to nothing makes the file it names);
// - a device or a FIFO (/dev/null, /dev/stdout as a pipe): written through, never replaced:
//   the temporary file is made in the system's temporary directory and copied into it; a
//   FIFO (or socket) nobody reads is an error at once, not a wait;
// - a directory: an error ("it is a directory").
// SIGINT and SIGTERM wait while the file is written (platform/interrupt.hpp): one arriving
// meanwhile is raised again when the write is over, so a killed command leaves the old file
// or the new one, and never a temporary file. (SIGKILL cannot be waited for.)

#include <filesystem>
#include <functional>
#include <string_view>

namespace hillray::platform {

// Calls `write(temporary)`, which must create and write the whole file at `temporary`, then
// renames it onto `path`. Exceptions from `write` propagate as they are; a failed rename
// throws std::runtime_error whose message does not name `path` (callers say what they were
// writing): "cannot rename temporary file 'T' onto it: why".
void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path& temporary)>& write);

// Writes `text` as it is (no newline conversion). Throws std::runtime_error
// "cannot write 'PATH': why".
void writeTextFileAtomically(const std::filesystem::path& path, std::string_view text);

}  // namespace hillray::platform
