#include "interpreter/file_search.hpp"

#include "grammar/curly_quotes.hpp"
#include "grammar/diagnostic.hpp"
#include "platform/regular_file.hpp"

#include <cstdlib>
#include <optional>
#include <system_error>

namespace hillray {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const SourceLocation& where, std::string message, std::vector<std::string> notes = {}) {
  throw SourceError(Diagnostic{Severity::error, where, std::move(message), std::move(notes)});
}

std::string statementOf(const FileRole& role) { return "`" + std::string(role.statement) + "`"; }

// "`NAME` is PATH[, which resolves to RESOLVED]", when the message's quote of the name does not
// say it all (a relative name, a link, a name cut at 40 bytes).
std::optional<std::string> pathNote(const std::string& name, const fs::path& candidate, const fs::path& resolved) {
  if (fs::path(name) == resolved && quotedText(name) == "`" + name + "`") return std::nullopt;
  return "note: " + quotedText(name) + " is " + candidate.string() +
         (resolved != candidate ? ", which resolves to " + resolved.string() : std::string());
}

// Outside the allowed directories: said without opening the file or looking whether it exists.
[[noreturn]] void refuseOutside(const std::string& name, const fs::path& candidate, const fs::path& resolved,
                                const ReadPolicy& policy, const SourceLocation& where, const FileRole& role) {
  std::vector<std::string> notes;
  if (auto note = pathNote(name, candidate, resolved)) notes.push_back(std::move(*note));
  std::string allowed;
  for (const fs::path& directory : policy.directories()) allowed += (allowed.empty() ? "" : ", ") + directory.string();
  notes.push_back("note: a scene reads only files under its own directory, the -I and HILLRAY_PATH directories, "
                  "the current directory and --allow-read directories" +
                  (allowed.empty() ? std::string(" (none exists)") : ": " + allowed));
  notes.push_back("note: to allow it, add --allow-read DIR (or --io unrestricted, for a scene you trust)");
  fail(where,
       statementOf(role) + " may not read " + quotedText(name) +
           ": it lies outside the directories a scene may read",
       std::move(notes));
}

// Not a regular file: a FIFO would block, a device never end, a directory is no file to read.
[[noreturn]] void refuseKind(const std::string& name, const fs::path& candidate, fs::file_type type,
                             const SourceLocation& where, const FileRole& role) {
  std::vector<std::string> notes;
  if (auto note = pathNote(name, candidate, resolvedPath(candidate))) notes.push_back(std::move(*note));
  notes.push_back("note: hillray reads only regular files (a FIFO or a device could block or never end)");
  fail(where,
       statementOf(role) + " may not read " + quotedText(name) + ": it is " +
           std::string(platform::fileKindName(type)) + ", not a regular file",
       std::move(notes));
}

}  // namespace

std::vector<fs::path> searchPath(const std::vector<fs::path>& includeDirectories) {
  std::vector<fs::path> directories = includeDirectories;
  if (const char* environment = std::getenv("HILLRAY_PATH")) {
    std::string entries = environment;
    size_t start = 0;
    while (start <= entries.size()) {
      const size_t end = std::min(entries.find(':', start), entries.size());
      if (end > start) directories.emplace_back(entries.substr(start, end - start));
      start = end + 1;
    }
  }
  return directories;
}

fs::path findFile(const std::string& name, const fs::path& firstDirectory, const FileSearch& search,
                  const SourceLocation& where, const FileRole& role) {
  const std::string what(role.what);
  if (name.empty() || name.size() > maxFileNameBytes) {
    fail(where, what + " name is " + (name.empty() ? "empty" : "longer than " + std::to_string(maxFileNameBytes) + " bytes"));
  }
  if (name.find('\0') != std::string::npos) fail(where, what + " name contains a NUL byte");
  const fs::path written(name);
  std::vector<fs::path> candidates;
  if (written.is_absolute()) {
    candidates.push_back(written);
  } else {
    candidates.push_back(firstDirectory / written);
    for (const fs::path& directory : search.directories) candidates.push_back(directory / written);
  }
  std::optional<std::pair<fs::path, fs::file_type>> notRegular;  // the first place that is no regular file
  for (const fs::path& candidate : candidates) {
    if (!search.policy.isUnrestricted()) {
      const fs::path resolved = resolvedPath(candidate);
      if (!search.policy.mayRead(resolved)) refuseOutside(name, candidate, resolved, search.policy, where, role);
    }
    std::error_code error;
    const fs::file_type type = fs::status(candidate, error).type();
    if (type == fs::file_type::regular) return candidate;
    if (!error && type != fs::file_type::not_found && !notRegular) notRegular.emplace(candidate, type);
  }
  if (notRegular) refuseKind(name, notRegular->first, notRegular->second, where, role);
  // The name as messages show it (printable ASCII, \xNN for other bytes); whole in the notes.
  const auto printable = [](const std::string& text) {
    std::string shown;
    for (const char c : text) {
      const auto byte = static_cast<unsigned char>(c);
      if (byte >= 0x20 && byte < 0x7f) {
        shown += c;
      } else {
        static constexpr char hex[] = "0123456789ABCDEF";
        shown += {'\\', 'x', hex[byte >> 4], hex[byte & 15]};
      }
    }
    return shown;
  };
  std::vector<std::string> notes;
  for (const fs::path& candidate : candidates) notes.push_back("note: looked for " + printable(candidate.string()));
  if (!written.is_absolute()) {
    notes.push_back("note: add directories to search with -I DIR or HILLRAY_PATH=DIR1:DIR2");
  }
  if (auto note = curlyQuoteNote(name)) notes.push_back(std::move(*note));
  fail(where, what + " " + quotedText(name) + " not found", std::move(notes));
}

}  // namespace hillray
